#pragma once
// Restart data: a complete copy of the run file as it was at the checkpoint, plus a /restart group
// with the solver's full state. Written to RUN.restart.h5.tmp and renamed, so a kill at any moment
// (even during a write) leaves either the previous restart file or the new one, both complete;
// and because it holds the frames and time series up to the checkpoint, a run file damaged by the
// kill is simply replaced from it on resume.
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sim::io {

/// Named values, flattened: the solver, its terms and the run loop each add their own keys.
struct RestartState {
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, double> scalars;
  std::map<std::string, std::string> strings;
};

/// A restart file that is missing, unreadable or inconsistent with the scene it came from.
class RestartError : public std::runtime_error {
 public:
  RestartError(const std::filesystem::path& path, const std::string& reason)
      : std::runtime_error("cannot resume from '" + path.string() + "': " + reason) {}
};

/// RUN.h5 -> RUN.restart.h5.
std::filesystem::path restart_path(const std::filesystem::path& run_h5);

/// Copies the (flushed) run file and adds `state` to the copy; atomic by rename. Throws OutputError.
void write_restart(const std::filesystem::path& run_h5, const RestartState& state);

/// The state of RUN.restart.h5, plus strings "scene_toml" and "scene_file" from the run metadata.
/// Throws RestartError.
RestartState read_restart(const std::filesystem::path& run_h5);

/// Replaces RUN.h5 by the restart file's copy of it (without the /restart group), by rename.
void restore_run_file(const std::filesystem::path& run_h5);

}  // namespace sim::io
