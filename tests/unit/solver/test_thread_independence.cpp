// Results do not depend on the thread count: the paper disc with all its physics (damage, plate,
// artificial stress and viscosity) at 5,000 particles, above the size where loops go parallel
// (kMinParallelParticles), gives the same state bit for bit on 1 and 2 threads. Every sweep is a
// gather over a particle's own neighbours and every sum over particles is serial.
#include <gtest/gtest.h>
#include <omp.h>

#include <string>

#include "sim/build.hpp"
#include "sim/scene/scene_toml.hpp"

namespace {

sim::Particles<2> paper_disc_after(int threads, int steps) {
  omp_set_num_threads(threads);
  const auto scene = sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml",
                                     {"target_count=5000", "output.dir=\"/tmp\""});
  auto solver = sim::build_solver<2>(scene);
  solver->set_threads(threads);  // not the tuner's choice: this compares the two counts
  for (int k = 0; k < steps; ++k) solver->step();
  return solver->particles();
}

TEST(ThreadIndependence, PaperDiscIdenticalOnOneAndTwoThreads) {
  ASSERT_GT(5000u, sim::kMinParallelParticles);
  const auto one = paper_disc_after(1, 40), two = paper_disc_after(2, 40);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(one.size(), two.size());
  ASSERT_GT(one.size(), sim::kMinParallelParticles);
  double max_damage = 0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one.x[i], two.x[i]) << "particle " << i;
    ASSERT_EQ(one.v[i], two.v[i]) << "particle " << i;
    ASSERT_EQ(one.S[i], two.S[i]) << "particle " << i;
    ASSERT_EQ(one.damage[i], two.damage[i]) << "particle " << i;
    max_damage = std::max(max_damage, one.damage[i]);
  }
  EXPECT_GT(max_damage, 0.0);  // the comparison covered damage growth, not just free flight
}

}  // namespace
