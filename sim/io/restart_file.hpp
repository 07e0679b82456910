#pragma once
// Restart data RUN.restart.h5: the resolved scene and a /restart group with the solver's full
// state and whatever the run loop needs (its counters, the frames written, the time-series rows
// not yet in a frame file). The frames themselves stay in RUN.frames/: each is complete once
// written, and a resume removes those written after the checkpoint. Written through
// RUN.restart.h5.tmp, fsync and a rename (sim/io/h5_file_writer.hpp), so a kill or a power loss
// at any moment leaves the previous restart data or the new one; every array carries a Fletcher32
// checksum and every attribute HDF5's metadata checksum, so damaged data is refused, not loaded.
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

/// Writes `state` and the scene (its resolved text and the path it came from); atomic by rename.
/// Throws OutputError.
void write_restart(const std::filesystem::path& run_h5, const RestartState& state,
                   const std::string& scene_toml, const std::string& scene_file);

/// The state of RUN.restart.h5, plus strings "scene_toml" and "scene_file". Throws RestartError
/// (a checksum failure says "checksum mismatch" and names the dataset or attribute).
RestartState read_restart(const std::filesystem::path& run_h5);

}  // namespace sim::io
