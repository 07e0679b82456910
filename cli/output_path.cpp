#include "cli/output_path.hpp"

#include <unistd.h>

#include <fstream>

namespace cli {

namespace fs = std::filesystem;

fs::path beside(const std::string& input, const std::string& suffix) {
  const fs::path in(input);
  return in.parent_path() / (in.stem().string() + suffix);
}

std::string prepare_output_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create the folder: " + ec.message();
  if (!fs::is_directory(dir, ec)) return "exists but is not a folder";
  // Permission bits do not tell the whole story (read-only mounts, ACLs, root): write a probe file.
  const fs::path probe = dir / (".sphfrac-write-probe-" + std::to_string(::getpid()));
  bool ok = false;
  {
    std::ofstream f(probe);
    ok = static_cast<bool>(f << "probe\n" << std::flush);
  }
  fs::remove(probe, ec);
  return ok ? std::string() : "the folder is not writable (cannot create a file in it)";
}

}  // namespace cli
