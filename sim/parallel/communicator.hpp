#pragma once
// The processes of one run and the few collective operations the domain decomposition needs
// (issue 15). With communicator.cpp and partition.cpp the only code that sees mpi.h: the rest of
// sphfrac talks to ranks through these functions and byte buffers.
//
// Started without mpirun, a process is one rank and never calls MPI: every operation below is then
// the trivial one-rank answer.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sim::parallel {

// MPI for the lifetime of the process: created once, first thing in main, destroyed last.
// Initialises MPI only when the process was started by mpirun/mpiexec (OpenMPI sets
// OMPI_COMM_WORLD_SIZE), so a plain `sphfrac run` stays exactly what it was.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // True between a session's MPI_Init_thread and its MPI_Finalize.
  static bool active();
  // Whether this process was started by mpirun/mpiexec (what the session's constructor decides on).
  static bool launched_by_mpirun();
};

// All processes of the run (MPI_COMM_WORLD), or this one process alone when MPI is not active.
// MPI errors come back as std::runtime_error naming the call, not as MPI's default abort.
class Communicator {
 public:
  Communicator();

  int rank() const { return rank_; }
  int size() const { return size_; }

  double min(double value) const;
  double max(double value) const;
  std::int64_t sum(std::int64_t value) const;
  void barrier() const;

  // Sends send_to_rank[r] to rank r (size() buffers, each of any length, empty included);
  // returns received[r], what rank r sent to this one.
  std::vector<std::vector<std::byte>> exchange(const std::vector<std::vector<std::byte>>& send_to_rank) const;
  // Every rank's buffer, indexed by rank, on every rank.
  std::vector<std::vector<std::byte>> allgather(const std::vector<std::byte>& mine) const;
  // The buffers of all ranks concatenated in rank order at rank 0; empty on the other ranks.
  std::vector<std::byte> gather_to_root(const std::vector<std::byte>& mine) const;

  // Prints "rank R: message" to stderr and ends every process of the run with the code.
  [[noreturn]] void abort(int code, const std::string& message) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace sim::parallel
