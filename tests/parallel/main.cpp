// The parallel module's tests run as one program on every rank: under mpirun (ranks talk through
// MPI) and without it (the one-rank fallback). The session must exist before any test.
#include <gtest/gtest.h>

#include "sim/parallel/communicator.hpp"

int main(int argc, char** argv) {
  sim::parallel::MpiSession session;
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
