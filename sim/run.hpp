#pragma once
// Run a scene to its end time: the solver, the frame schedule and the output file.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sim::parallel {
class Communicator;
}

namespace sim {

struct RunProgress {
  double time = 0, end = 0;
  std::int64_t steps = 0;
  double wall_seconds = 0;
};

struct RunOptions {
  std::function<void(const RunProgress&)> on_progress;  ///< called about every progress_interval
  double progress_interval = 0.5;                       ///< wall seconds
  /// On a health stop (SolverError) the last good state is written as the final frame; then the
  /// error is rethrown (default), or with this set the summary is returned with `stopped` filled.
  bool return_on_stop = false;
  /// Polled after every step; true ends the run at the current time with a last time-series row
  /// and frame written and the file closed, so the output is complete up to there (SIGINT/SIGTERM).
  std::function<bool()> stop_requested;
  /// Restart data (RUN.restart.h5, see sim/io/restart_file.hpp) is written at the start, then
  /// whenever this many wall seconds have passed since the last (0: after every step; < 0: neither),
  /// and always when stop_requested ends the run. A run that completes removes it.
  double checkpoint_every =
      -1;  ///< off for library callers (studies, tests); `sphfrac run` passes --checkpoint-every (300)
  /// OpenMP threads of every step; 0: measured step by step between 1 and the OpenMP maximum
  /// (sim/core/thread_tuner.hpp). The result is the same either way.
  int threads = 0;
  /// What ended the run when stop_requested said so, for the end record (e.g. "SIGTERM").
  std::function<std::string()> stop_reason;
  /// A new run into an output that holds an unfinished run's restart data is refused (it would
  /// throw that work away) unless this is set.
  bool overwrite_unfinished = false;
  /// One-line notes for the user, told when they happen (a replaced earlier run, a lock taken
  /// over from a process that no longer runs).
  std::function<void(const std::string&)> on_note;
  /// The processes the run is spread over (started by mpirun; null or one process: this one does
  /// everything). Every process runs the loop; process 0 alone writes the files, locks the output
  /// and reports.
  const parallel::Communicator* processes = nullptr;
};

/// Why a run stopped early: the SolverError's fields (see sim/solver.hpp).
struct RunStop {
  std::string check, quantity, message;
  std::int64_t particle = -1;
  double time = 0;
  std::int64_t step = 0;
};

struct RunSummary {
  /// The steps this run made itself (throughput counts these, not a resumed run's earlier ones).
  std::int64_t steps_made() const { return steps - steps_at_start; }
  std::filesystem::path h5, xdmf;
  std::size_t particles = 0;
  std::int64_t steps = 0;  ///< the solver's step count at the end (a resumed run's include the earlier ones)
  std::int64_t steps_at_start = 0;  ///< the count this run started from (0, or the restart data's)
  int frames = 0;
  double wall_seconds = 0;
  double health_seconds = 0;  ///< of step_seconds: the solver's health checks and last-good copy
  // wall_seconds split by what the run loop does (the small rest: the loop's own bookkeeping)
  double setup_seconds = 0;           ///< scene to solver, output file created
  double step_seconds = 0;            ///< inside Solver::step (the solver's parts: time_by_part)
  double frame_seconds = 0;           ///< writing frames (including the first and the last) and closing
  double row_seconds = 0;             ///< diagnostics and time-series rows
  double checkpoint_seconds = 0;      ///< writing restart data
  std::int64_t parallel_steps = 0;    ///< steps that ran on more than one thread
  int processes = 1;                  ///< MPI processes the run was spread over
  double ghost_fraction = 0;          ///< ghosts held at the end, over all processes, per particle
  std::int64_t ghost_selections = 0;  ///< times the ghosts were chosen (MpiHalo)
  std::int64_t recuts = 0;            ///< times the domains were cut again (RebalanceRule)
  std::int64_t migrated = 0;          ///< particles that changed process at those cuts
  double physical_time = 0;
  double end_time = 0, spacing = 0;  ///< the scene's, for messages
  double initial_energy = 0, final_energy = 0, contact_work = 0;
  double energy_drift = 0;  ///< (E_end - E_0 - W_contact) / E_0: what the solver did not conserve
  double min_dt = 0;
  std::string min_dt_limiter;
  std::map<std::string, std::int64_t> limiter_steps;         ///< steps each criterion set dt
  double max_penetration = 0;                                ///< largest plate overlap (m)
  std::optional<double> first_contact;                       ///< time of first plate contact (s)
  std::vector<std::pair<std::string, double>> time_by_part;  ///< solver wall time by part of the step (s)
  std::optional<RunStop> stopped;                            ///< set when a health check stopped the run
  bool interrupted = false;                                  ///< ended early by RunOptions::stop_requested
  std::optional<double> resumed_from;                        ///< physical time of the checkpoint resumed from
};

/// Runs `scene` into its output (docs/file-format.md). Holds the output's lock (RUN.lock) while it
/// runs: a second run of the same output throws io::OutputError naming the holder, before any
/// work. Also throws io::OutputError for an output that holds an unfinished run's restart data
/// (see RunOptions::overwrite_unfinished) and SceneError for an output.name that is not a file stem.
RunSummary run_scene(const Scene& scene, const RunOptions& options = {});

/// Continues the run whose output is `run_h5` from its restart data (RUN.restart.h5): the frame
/// files written after the checkpoint are removed and the run goes on to its end; the final state
/// is the one the uninterrupted run reaches, bit for bit. Throws io::RestartError (also for a
/// missing run file) or io::OutputError (the run's lock is held).
RunSummary resume_run(const std::filesystem::path& run_h5, const RunOptions& options = {});

/// Version string stored in outputs: "sphfrac <version> (<git commit>)".
std::string version_string();

}  // namespace sim
