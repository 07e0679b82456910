#pragma once
// One writer per output: a run holds an advisory lock (flock) on RUN.lock for as long as it writes
// the files of RUN.h5. The lock file names the holder ("pid 1234 on host node7"), so a second run
// can say who holds it. The kernel releases a flock when its process ends, however it ends, so a
// lock file left by a killed run is simply taken over (with a note). flock is per host: on a
// network file system whose flock is not shared between hosts, two hosts are not kept apart.
#include <filesystem>
#include <functional>
#include <string>

namespace sim::io {

class RunLock {
 public:
  /// Takes the lock of `run_h5` (RUN.lock, created if needed) or throws OutputError naming the
  /// holder. `note` hears about a lock taken over from a process that no longer runs.
  static RunLock acquire(const std::filesystem::path& run_h5,
                         const std::function<void(const std::string&)>& note = {});
  RunLock(RunLock&& o) noexcept;
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  ~RunLock();  ///< removes RUN.lock and releases the lock

  const std::filesystem::path& path() const { return path_; }

 private:
  RunLock(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::filesystem::path path_;
  int fd_ = -1;
};

/// "pid 1234 on host node7": what a lock file says about its holder.
std::string this_process_description();

}  // namespace sim::io
