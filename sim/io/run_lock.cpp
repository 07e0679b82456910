#include "sim/io/run_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "sim/io/output_error.hpp"
#include "sim/io/run_layout.hpp"

namespace sim::io {
namespace {

std::string read_all(int fd) {
  std::string text;
  char buf[256];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0 && text.size() < 4096;) text.append(buf, n);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

}  // namespace

std::string this_process_description() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "unknown");
  return fmt::format("pid {} on host {}", ::getpid(), host);
}

RunLock RunLock::acquire(const std::filesystem::path& run_h5,
                         const std::function<void(const std::string&)>& note) {
  const std::filesystem::path path = lock_path(run_h5);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw OutputError(path, std::string("cannot create the run's lock file: ") + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = read_all(fd);
      ::close(fd);
      if (err == EWOULDBLOCK)
        throw OutputError(path,
                          fmt::format("another run is writing this output ({}); wait for it to end, stop it, "
                                      "or choose another output folder or output.name",
                                      holder.empty() ? "holder unknown" : "sphfrac run, " + holder));
      throw OutputError(path, std::string("cannot lock: ") + std::strerror(err));
    }
    // The holder before us may have removed the file between our open and our flock: then we hold
    // a lock on a file no longer under that name, and must start again with the new one.
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) != 0 || ::stat(path.c_str(), &named) != 0 || held.st_ino != named.st_ino ||
        held.st_dev != named.st_dev) {
      ::close(fd);
      continue;
    }
    const std::string previous = read_all(fd);
    if (!previous.empty() && note)
      note(fmt::format("took over the lock {} left by a run that no longer runs ({})", path.string(),
                       previous));
    const std::string me = this_process_description() + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
      const int err = errno;
      ::close(fd);
      throw OutputError(path, std::string("cannot write the run's lock file: ") + std::strerror(err));
    }
    return RunLock(path, fd);
  }
  throw OutputError(path, "the lock file keeps being replaced by other runs");
}

RunLock::RunLock(RunLock&& o) noexcept : path_(std::move(o.path_)), fd_(std::exchange(o.fd_, -1)) {}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  // Unlink while still holding the lock: a run that opened the old file finds, after its flock,
  // that the name no longer points to it, and starts again (see acquire()).
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace sim::io
