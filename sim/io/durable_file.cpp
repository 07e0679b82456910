#include "sim/io/durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "sim/io/output_error.hpp"

namespace sim::io {
namespace fs = std::filesystem;

namespace {

void fsync_path(const fs::path& path, int flags, const char* what) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw OutputError(path, std::string("open for fsync (") + what + "): " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // A folder on a file system that cannot sync folders (EINVAL) is not an error: nothing to do.
  if (rc != 0 && !(err == EINVAL && (flags & O_DIRECTORY)))
    throw OutputError(path, std::string("fsync (") + what + "): " + std::strerror(err));
}

fs::path folder_of(const fs::path& p) { return p.parent_path().empty() ? fs::path(".") : p.parent_path(); }

}  // namespace

fs::path temp_path_for(const fs::path& final_path) { return fs::path(final_path) += ".tmp"; }

void fsync_file(const fs::path& path) { fsync_path(path, O_RDONLY, "file"); }

void fsync_dir(const fs::path& dir) { fsync_path(dir, O_RDONLY | O_DIRECTORY, "folder"); }

void commit_file(const fs::path& tmp, const fs::path& final_path) {
  fsync_file(tmp);
  std::error_code ec;
  fs::rename(tmp, final_path, ec);  // atomic on POSIX: the old file or the new one, never half
  if (ec)
    throw OutputError(final_path, "rename from " + tmp.filename().string() + " failed: " + ec.message());
  fsync_dir(folder_of(final_path));
}

void write_text_durably(const fs::path& final_path, const std::string& text) {
  const fs::path tmp = temp_path_for(final_path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(tmp, std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw OutputError(tmp, std::string("write failed: ") + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    throw OutputError(tmp, std::string("fsync: ") + std::strerror(err));
  }
  ::close(fd);
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec)
    throw OutputError(final_path, "rename from " + tmp.filename().string() + " failed: " + ec.message());
  fsync_dir(folder_of(final_path));
}

void remove_durably(const fs::path& path) {
  std::error_code ec;
  if (fs::remove(path, ec)) fsync_dir(folder_of(path));
}

}  // namespace sim::io
