#include "sim/parallel/communicator.hpp"

#include <mpi.h>

#include <climits>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace sim::parallel {
namespace {

// MPI itself is process-wide state; this flag only mirrors it, so that no MPI call is made
// before MPI_Init_thread or after MPI_Finalize.
bool g_active = false;

void check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string(call) + " failed: " + std::string(text, length));
}

// MPI counts and displacements are int: a buffer (or a rank's total) of 2 GiB or more is refused
// rather than truncated.
int to_count(std::size_t bytes, const char* what) {
  if (bytes > static_cast<std::size_t>(INT_MAX))
    throw std::length_error(std::string(what) + ": more than INT_MAX bytes in one MPI message");
  return static_cast<int>(bytes);
}

std::vector<int> displacements(const std::vector<int>& counts, const char* what) {
  std::vector<int> displs(counts.size());
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    displs[r] = to_count(total, what);
    total += static_cast<std::size_t>(counts[r]);
  }
  to_count(total, what);
  return displs;
}

std::vector<std::vector<std::byte>> split(const std::vector<std::byte>& all, const std::vector<int>& counts,
                                          const std::vector<int>& displs) {
  std::vector<std::vector<std::byte>> parts(counts.size());
  for (std::size_t r = 0; r < counts.size(); ++r)
    parts[r].assign(all.begin() + displs[r], all.begin() + displs[r] + counts[r]);
  return parts;
}

}  // namespace

// Why not always initialise: measured here (OpenMPI 4.1.4, Debian 12, 2 loaded cores), a singleton
// MPI_Init_thread without mpirun works but takes 0.6-0.9 s (it starts an orted daemon) and
// MPI_Finalize another 0.06 s, on every `sphfrac run` and every test that runs the CLI; under
// mpirun the same init takes 0.35-0.45 s per rank.
bool MpiSession::launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr; }

MpiSession::MpiSession() {
  if (g_active) throw std::logic_error("MpiSession: only one per process");
  if (!launched_by_mpirun()) return;
  // FUNNELED: OpenMP threads compute, only the main thread calls MPI.
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  g_active = true;
  try {
    if (provided < MPI_THREAD_FUNNELED)
      throw std::runtime_error("MPI_Init_thread: this MPI does not provide MPI_THREAD_FUNNELED");
    // Errors as return codes (check() turns them into exceptions) instead of MPI's immediate abort.
    check(MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN), "MPI_Comm_set_errhandler");
  } catch (...) {
    g_active = false;  // no destructor runs for a constructor that throws
    MPI_Finalize();
    throw;
  }
}

MpiSession::~MpiSession() {
  if (!g_active) return;
  g_active = false;
  MPI_Finalize();
}

bool MpiSession::active() { return g_active; }

Communicator::Communicator() {
  if (!g_active) return;
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

double Communicator::min(double value) const {
  if (!g_active) return value;
  double result = 0;
  check(MPI_Allreduce(&value, &result, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce(MIN)");
  return result;
}

double Communicator::max(double value) const {
  if (!g_active) return value;
  double result = 0;
  check(MPI_Allreduce(&value, &result, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce(MAX)");
  return result;
}

std::int64_t Communicator::sum(std::int64_t value) const {
  if (!g_active) return value;
  std::int64_t result = 0;
  check(MPI_Allreduce(&value, &result, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce(SUM)");
  return result;
}

void Communicator::barrier() const {
  if (g_active) check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
}

std::vector<std::vector<std::byte>> Communicator::exchange(
    const std::vector<std::vector<std::byte>>& send_to_rank) const {
  if (send_to_rank.size() != static_cast<std::size_t>(size_))
    throw std::invalid_argument("Communicator::exchange: one buffer per rank expected");
  if (!g_active) return send_to_rank;
  std::vector<int> send_counts(size_), recv_counts(size_);
  for (int r = 0; r < size_; ++r) send_counts[r] = to_count(send_to_rank[r].size(), "exchange");
  check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, MPI_COMM_WORLD),
        "MPI_Alltoall");
  const std::vector<int> send_displs = displacements(send_counts, "exchange");
  const std::vector<int> recv_displs = displacements(recv_counts, "exchange");
  std::vector<std::byte> sent;
  sent.reserve(static_cast<std::size_t>(send_displs.back()) + send_counts.back());
  for (const auto& buffer : send_to_rank) sent.insert(sent.end(), buffer.begin(), buffer.end());
  std::vector<std::byte> received(static_cast<std::size_t>(recv_displs.back()) + recv_counts.back());
  check(MPI_Alltoallv(sent.data(), send_counts.data(), send_displs.data(), MPI_BYTE, received.data(),
                      recv_counts.data(), recv_displs.data(), MPI_BYTE, MPI_COMM_WORLD),
        "MPI_Alltoallv");
  return split(received, recv_counts, recv_displs);
}

std::vector<std::vector<std::byte>> Communicator::allgather(const std::vector<std::byte>& mine) const {
  if (!g_active) return {mine};
  int count = to_count(mine.size(), "allgather");
  std::vector<int> counts(size_);
  check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
  const std::vector<int> displs = displacements(counts, "allgather");
  std::vector<std::byte> all(static_cast<std::size_t>(displs.back()) + counts.back());
  check(MPI_Allgatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE,
                       MPI_COMM_WORLD),
        "MPI_Allgatherv");
  return split(all, counts, displs);
}

std::vector<std::byte> Communicator::gather_to_root(const std::vector<std::byte>& mine) const {
  if (!g_active) return mine;
  int count = to_count(mine.size(), "gather_to_root");
  std::vector<int> counts(rank_ == 0 ? size_ : 0);
  check(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  std::vector<int> displs;
  std::vector<std::byte> all;
  if (rank_ == 0) {
    displs = displacements(counts, "gather_to_root");
    all.resize(static_cast<std::size_t>(displs.back()) + counts.back());
  }
  check(MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, 0,
                    MPI_COMM_WORLD),
        "MPI_Gatherv");
  return all;
}

void Communicator::abort(int code, const std::string& message) const {
  std::cerr << "rank " << rank_ << ": " << message << std::endl;
  if (g_active) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);  // one rank (or MPI_Abort returned, which it should not)
}

}  // namespace sim::parallel
