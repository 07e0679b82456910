#pragma once
// Readers for particle snapshots: sphfrac run files (HDF5), CSV tables and LAMMPS text dumps.
// The format is detected from the content, then the extension (docs/file-format.md). Every reader
// validates what it returns and throws InputError (file, line or dataset, reason) on bad input.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/io/input_error.hpp"
#include "analysis/io/particle_set.hpp"

namespace analysis {

struct ReadOptions {
  std::optional<double> time;       ///< pick the snapshot nearest this time (s; sphfrac: time since contact)
  std::optional<int> frame;         ///< or this snapshot index (negative counts from the end); default: last
  std::map<int, double> type_mass;  ///< LAMMPS: mass per atom type when there is no mass column
  std::optional<double> mass;       ///< LAMMPS/CSV: every particle's mass when there is no mass column
  std::optional<std::string> damage_column;  ///< LAMMPS/CSV: column holding damage (default damage, c_damage)
  /// LAMMPS/CSV: column holding the mass (default mass). LAMMPS atom_style peri stores the density
  /// in "mass", so a peridynamic dump carries the mass as a variable, e.g. v_mass.
  std::optional<std::string> mass_column;
  std::optional<int> dim;  ///< LAMMPS/CSV: force 2 or 3 (default: 2 if all z are equal)
};

enum class InputFormat { kSphfracHdf5, kCsv, kLammpsDump };

/// Content first (HDF5 signature, a leading "ITEM:" line), then the extension. Throws InputError.
InputFormat detect_format(const std::string& path);

/// One snapshot from any supported format.
ParticleSet read_particles(const std::string& path, const ReadOptions& opt = {});

/// The /timeseries group of a sphfrac run file, columns in the solver's order.
struct RunTimeSeries {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  std::vector<std::string> dt_limiter_names;  ///< code (index) -> name for the "dt_limiter" column
};
RunTimeSeries read_timeseries(const std::string& h5_path);

struct FrameMeta {
  std::string file;   ///< the file holding the frame: RUN.frames/000003.h5 (format 1: the run file)
  std::string group;  ///< its group in that file: "" (the root), format 1 "/frames/000003"
  double time = 0.0;
  double time_since_contact = 0.0;
  std::int64_t step = 0;
};

/// Run metadata of a sphfrac run (the head file's attributes and /scene, one entry per frame file).
struct RunMeta {
  int dimension = 2;
  double spacing = 0.0;
  double smoothing_length = 0.0;
  std::string scene_toml;
  std::string scene_file;
  std::uint64_t seed = 0;
  std::string version;
  int format_version = 0;
  std::vector<FrameMeta> frames;
};
/// `frame_attributes` false: each frame's `file` only (time, step 0), without opening the frame
/// files (format 2: one open per frame, about 0.4 ms each).
RunMeta read_run_meta(const std::string& h5_path, bool frame_attributes = true);

/// How a run ended, from its end record RUN.end.h5 (docs/file-format.md).
struct RunEndRecord {
  int format_version = 0;  ///< of the run; format 1 has no end record; 0: a frame file read alone
  bool recorded = false;   ///< false: no end record (killed, still running, or format 1)
  std::string status;      ///< "completed", "stopped" (a health check), "interrupted" (a signal)
  std::string reason;      ///< the health check or the signal, e.g. "energy_growth", "SIGTERM"
  std::string message;
  double time = 0.0;  ///< physical time reached (s)
  std::int64_t step = 0;
  bool completed() const { return recorded && status == "completed"; }
  /// One line for reports: "completed at t = 0.25 ms (step 812)", "unfinished: no end record ...".
  std::string summary() const;
};
/// Throws InputError for a damaged end record; a run without one is not an error (recorded = false).
RunEndRecord read_run_end(const std::string& h5_path);

}  // namespace analysis
