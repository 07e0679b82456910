#include "sim/run.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <set>
#include <stdexcept>

#include "sim/build.hpp"
#include "sim/build_id.hpp"  // generated at build time (sim/build_id.cmake): SPHFRAC_GIT_COMMIT
#include "sim/io/durable_file.hpp"
#include "sim/io/frame_builder.hpp"
#include "sim/io/restart_file.hpp"
#include "sim/io/run_layout.hpp"
#include "sim/io/run_lock.hpp"
#include "sim/io/run_writer.hpp"
#include "sim/parallel/communicator.hpp"
#include "sim/parallel/frame_file.hpp"
#include "sim/parallel/mpi_halo.hpp"
#include "sim/scene/scene_toml.hpp"
#include "sim/terms/plate_contact.hpp"

namespace sim {

std::string version_string() { return std::string("sphfrac 0.1.0 (") + SPHFRAC_GIT_COMMIT + ")"; }

namespace {

double value_of(const io::TimeSeriesRow& row, const std::string& key) {
  for (const auto& [k, v] : row)
    if (k == key) return v;
  return 0.0;
}

// One step; on a health stop roll back to the last good state and call `write_last(error)` (final
// frame, end record), then rethrow or, with RunOptions::return_on_stop, record the stop and return false.
template <int D, class WriteLast>
bool step_or_stop(Solver<D>& solver, StepInfo& last, RunSummary& s, const RunOptions& opt,
                  WriteLast&& write_last) {
  try {
    last = solver.step();
    return true;
  } catch (const SolverError& e) {
    try {  // the health stop is the error to report, whatever happens while saving the last state
      solver.restore_last_good();
      write_last(e);
    } catch (const std::exception& w) {
      spdlog::error("the last good state could not be written after the health stop: {}", w.what());
    }
    if (!opt.return_on_stop) throw;
    s.stopped = RunStop{e.check, e.quantity, e.what(), e.particle, e.time, e.step};
    return false;
  }
}

// The run loop's own counters in the restart data, checked (a damaged file must not make a count
// out of NaN or 1e300).
struct LoopState {
  int frames = 0;
  double last_frame_time = -1, min_dt = std::numeric_limits<double>::infinity();
  std::string min_dt_limiter;
  std::map<std::string, std::int64_t> limiter_steps;
};

// The time-series rows recorded after the last frame, kept in the restart data as
// run.rows.<column> with the column order in run.row_columns (names one a line).
constexpr const char* kRowPrefix = "run.rows.";

void save_rows(const io::PendingRows& rows, io::RestartState& st) {
  std::string names;
  for (std::size_t c = 0; c < rows.columns.size(); ++c) {
    names += rows.columns[c] + "\n";
    st.arrays[kRowPrefix + rows.columns[c]] = rows.values[c];
  }
  st.strings["run.row_columns"] = names;
}

io::PendingRows load_rows(const io::RestartState& r) {
  io::PendingRows rows;
  const std::string& names = r.strings.at("run.row_columns");
  for (std::size_t start = 0, end; (end = names.find('\n', start)) != std::string::npos; start = end + 1) {
    rows.columns.push_back(names.substr(start, end - start));
    rows.values.push_back(r.arrays.at(kRowPrefix + rows.columns.back()));
    if (rows.values.back().size() != rows.values.front().size())
      throw std::invalid_argument("run.rows columns differ in length");
  }
  return rows;
}

LoopState loop_state(const io::RestartState& r) {
  auto count = [](const std::string& key, double v) {
    if (!(v >= 0 && v <= 9.0e15) || v != std::floor(v))
      throw std::invalid_argument(fmt::format("{} = {} is not a count", key, v));
    return static_cast<std::int64_t>(v);
  };
  LoopState l;
  l.frames = static_cast<int>(count("run.frames", r.scalars.at("run.frames")));
  l.last_frame_time = r.scalars.at("run.last_frame_time");
  if (const auto it = r.scalars.find("run.min_dt"); it != r.scalars.end()) l.min_dt = it->second;
  l.min_dt_limiter = r.strings.at("run.min_dt_limiter");
  const std::string prefix = "run.limiter_steps.";
  for (const auto& [key, v] : r.scalars)
    if (key.rfind(prefix, 0) == 0) l.limiter_steps[key.substr(prefix.size())] = count(key, v);
  return l;
}

std::filesystem::path run_file_of(const Scene& scene) {
  const std::string stem =
      scene.output.name.empty() ? std::filesystem::path(scene.source).stem().string() : scene.output.name;
  // A file stem: anything else would put the run's files outside the output folder or into a
  // folder of its own name.
  const char* why = stem.empty()                                          ? "must not be empty"
                    : stem.find_first_of("/\\") != std::string::npos      ? "contains a path separator"
                    : stem == "." || stem.find("..") != std::string::npos ? "contains '..' or is '.'"
                    : stem.find('\0') != std::string::npos                ? "contains a NUL byte"
                                                                          : nullptr;
  if (why)
    throw SceneError(scene.source, "output.name", "\"" + stem + "\"",
                     std::string(why) +
                         ": it is the file stem of the run's files (RUN.h5, RUN.frames/, ...) "
                         "inside output.dir; put folders in output.dir or -o");
  return std::filesystem::path(scene.output.dir) / (stem + ".h5");
}

template <int D>
RunSummary run(const Scene& scene, const RunOptions& opt, const io::RestartState* resume) {
  using clock = std::chrono::steady_clock;
  const auto wall0 = clock::now();
  const auto seconds_since = [](clock::time_point t0) {
    return std::chrono::duration<double>(clock::now() - t0).count();
  };
  const std::filesystem::path h5 = run_file_of(scene);
  std::unique_ptr<Halo<D>> spread;
  if (opt.processes && opt.processes->size() > 1)
    spread = std::make_unique<parallel::MpiHalo<D>>(*opt.processes);
  const Processes* processes = spread.get();
  const bool writes = !processes || processes->root();  // process 0 writes the files
  auto solver = build_solver<D>(scene, std::move(spread));
  LoopState loop;
  io::PendingRows rows;
  if (resume) {
    const auto restart = io::restart_path(h5);
    if (const auto v = resume->strings.find("run.version");
        v == resume->strings.end() || v->second != version_string())
      throw io::RestartError(
          restart,
          fmt::format("it was written by {}, this is {}: resume with the build that "
                      "started the run (another build may have other physics)",
                      v == resume->strings.end() ? "an unknown build" : v->second, version_string()));
    try {
      solver->load_state(*resume);
      loop = loop_state(*resume);
      rows = load_rows(*resume);
    } catch (const std::exception& e) {
      throw io::RestartError(restart, std::string("does not fit the scene: ") + e.what());
    }
    if (solver->time() > scene.time.end)
      throw io::RestartError(
          restart, fmt::format("its time {} s is past the scene's end {} s", solver->time(), scene.time.end));
  }
  solver->set_threads(opt.threads);
  const auto* plate = dynamic_cast<const PlateContact<D>*>(solver->term("plate_contact"));
  // The solver's clocks already hold its set-up (the first neighbour search and forces): the
  // summary's split by part counts the steps only, set-up is setup_seconds.
  const auto parts_at_setup = solver->time_by_part();
  const double health_at_setup = solver->health_seconds();

  if (writes) std::filesystem::create_directories(scene.output.dir);
  io::RunInfo info{
      scene.toml_text,  scene.source,           D, scene.spacing, solver->setup().kernel.h, scene.seed,
      version_string(), solver->limiter_names()};
  // Only now, with the restart data checked: frames written after the checkpoint are removed.
  std::optional<io::RunWriter> writer;
  if (writes)
    writer.emplace(resume ? io::RunWriter::reopen(h5, static_cast<std::size_t>(loop.frames), std::move(rows))
                          : io::RunWriter(h5, info));
  const double setup_seconds = seconds_since(wall0);

  // Frame schedule: start, every `every`, end; `times` count from first contact when a plate is on.
  std::set<double> targets{scene.time.end};
  if (scene.output.every > 0)
    for (double t = scene.output.every; t < scene.time.end; t += scene.output.every) targets.insert(t);
  bool contact_times_added = false;
  auto add_contact_times = [&](double t0) {
    for (double t : scene.output.times)
      if (t0 + t <= scene.time.end) targets.insert(t0 + t);
    contact_times_added = true;
  };
  if (!plate) add_contact_times(0.0);
  auto contact_time = [&]() { return plate && plate->first_contact() ? *plate->first_contact() : 0.0; };

  RunSummary s;
  s.steps_at_start = solver->steps();  // a resumed run's earlier steps (0 for a new run)
  s.setup_seconds = setup_seconds;
  s.particles =
      static_cast<std::size_t>(processes ? processes->sum(static_cast<double>(solver->particles().owned()))
                                         : solver->particles().size());
  s.initial_energy = solver->initial_energy();
  s.min_dt = std::numeric_limits<double>::infinity();
  StepInfo last{0, "none"};
  // Output is timed on its own so that a frame's cost can be set against a step's (issue 6: a frame
  // costs less than a few steps).
  auto write_row = [&]() {
    const auto t0 = clock::now();
    auto row = solver->diagnostics(last);  // on every process: its sums are collective
    row.insert(row.begin() + 1, {"time_since_contact", solver->time() - contact_time()});
    if (writer) writer->append_timeseries(row);
    s.row_seconds += seconds_since(t0);
  };
  double last_frame_time = -1;
  // Spread over processes, each writes its block of the frame's rows into the file process 0 made.
  auto write_frame_together = [&](const io::FrameSource& mine) {
    const FrameBlock block = frame_block(*processes, mine, static_cast<std::int64_t>(s.particles));
    const std::string why = io::frame_problem(block.frame);
    if (processes->any(!why.empty()))  // refused by all, as a run alone refuses it: nothing written
      throw io::OutputError(h5, why.empty() ? "frame refused on another process" : "frame refused: " + why);
    const auto fill = [&](const std::filesystem::path& temporary) {
      parallel::write_frame_block(parallel::path_of_root(*opt.processes, temporary), block,
                                  static_cast<std::int64_t>(s.particles));
    };
    if (writer) {
      io::Frame shape{block.frame.time, block.frame.time_since_contact, block.frame.step, {}, {}};
      for (const auto& f : block.frame.fields) shape.fields.push_back({f.name, f.components, {}});
      writer->write_frame_shell(shape, s.particles, fill);
    } else {
      fill({});
    }
  };
  auto write_frame = [&]() {
    const auto t0 = clock::now();
    const io::FrameSource frame =
        io::frame_source<D>(*solver, scene.output.fields, solver->time() - contact_time());
    if (processes)
      write_frame_together(frame);
    else
      writer->write_frame(frame);
    ++s.frames;
    last_frame_time = solver->time();
    s.frame_seconds += seconds_since(t0);
  };
  // The end record: written last, so that its presence says the run's files are complete.
  auto finish_writer = [&](io::RunEnd end) {
    const auto t0 = clock::now();
    end.time = solver->time();
    end.step = solver->steps();
    if (writer) writer->finish(end);
    s.frame_seconds += seconds_since(t0);
  };
  // Restart data: the solver's state and this loop's own (frames written, step statistics). A
  // checkpoint that cannot be written (disk full) is reported and the run goes on: the previous
  // restart data stays valid, and the run's own output decides whether it can continue.
  auto last_checkpoint = clock::now();
  auto checkpoint = [&]() {
    last_checkpoint = clock::now();
    struct AddTime {  // on every way out, including the warning below
      double& to;
      clock::time_point t0 = clock::now();
      ~AddTime() { to += std::chrono::duration<double>(clock::now() - t0).count(); }
    } timed{s.checkpoint_seconds};
    try {
      io::RestartState st;
      solver->save_state(st);  // collective: gathered at process 0
      if (!writer) return;
      st.strings["run.version"] = version_string();
      st.scalars["run.frames"] = s.frames;
      st.scalars["run.last_frame_time"] = last_frame_time;
      if (std::isfinite(s.min_dt)) st.scalars["run.min_dt"] = s.min_dt;
      st.strings["run.min_dt_limiter"] = s.min_dt_limiter;
      for (const auto& [name, n] : s.limiter_steps)
        st.scalars["run.limiter_steps." + name] = static_cast<double>(n);
      save_rows(writer->pending_rows(), st);
      io::write_restart(h5, st, scene.toml_text, scene.source);
    } catch (const io::OutputError& e) {
      spdlog::warn("restart data not written ({}); the run goes on", e.what());
    }
  };
  if (resume) {
    s.resumed_from = solver->time();
    s.frames = loop.frames;
    last_frame_time = loop.last_frame_time;
    s.min_dt = loop.min_dt;
    s.min_dt_limiter = loop.min_dt_limiter;
    s.limiter_steps = loop.limiter_steps;
  } else {
    write_row();
    write_frame();
    if (opt.checkpoint_every >= 0) checkpoint();
  }
  auto last_report = clock::now();
  while (solver->time() < scene.time.end * (1 - 1e-12)) {
    if (!contact_times_added && plate && plate->first_contact()) add_contact_times(*plate->first_contact());
    const auto next = targets.upper_bound(solver->time() * (1 + 1e-12));
    solver->set_stop(next == targets.end() ? scene.time.end : *next);
    const auto step0 = clock::now();
    if (!step_or_stop(*solver, last, s, opt, [&](const SolverError& e) {
          s.step_seconds += seconds_since(step0);
          if (solver->time() > last_frame_time) write_frame();  // the last good state, never the bad one
          // Resuming would meet the same failure (the run is deterministic): no restart data.
          if (writes) io::remove_durably(io::restart_path(h5));
          finish_writer({"stopped", e.check, e.what()});
        }))
      break;
    s.step_seconds += seconds_since(step0);
    ++s.limiter_steps[last.limiter];
    if (last.criterion_dt <
        s.min_dt) {  // what the criteria allowed: a step clipped to a frame time says nothing
      s.min_dt = last.criterion_dt;
      s.min_dt_limiter = last.limiter;
    }
    const bool at_target = next != targets.end() && solver->time() >= *next * (1 - 1e-12);
    const bool row_due = solver->steps() % std::max(1, scene.output.timeseries_every) == 0 || at_target;
    if (row_due) write_row();
    if (at_target) write_frame();
    // Asked to stop (a signal reaches the processes at different steps: they stop together).
    bool stop = opt.stop_requested && opt.stop_requested();
    if (processes) stop = processes->any(stop);
    if (stop) {  // end with the state reached
      // Restart data first, so that the extra row and frame below (the state reached, for the
      // user) are not in it and a resumed run ends as the uninterrupted one, bit for bit.
      checkpoint();
      if (!row_due) write_row();
      if (!at_target) write_frame();
      finish_writer({"interrupted", opt.stop_reason ? opt.stop_reason() : "stop requested", ""});
      s.interrupted = true;
      break;
    }
    bool checkpoint_due =
        opt.checkpoint_every >= 0 &&
        std::chrono::duration<double>(clock::now() - last_checkpoint).count() >= opt.checkpoint_every;
    if (processes) checkpoint_due = processes->any(checkpoint_due);  // process clocks differ
    if (checkpoint_due) checkpoint();
    if (opt.on_progress && writes &&
        std::chrono::duration<double>(clock::now() - last_report).count() > opt.progress_interval) {
      last_report = clock::now();
      opt.on_progress({solver->time(), scene.time.end, solver->steps(),
                       std::chrono::duration<double>(clock::now() - wall0).count()});
    }
  }
  if (!s.stopped && !s.interrupted) {
    if (writes) io::remove_durably(io::restart_path(h5));  // complete: nothing to resume
    finish_writer({"completed", "", ""});
  }
  const auto final_row = solver->diagnostics(last);
  if (writer) {
    s.h5 = writer->h5_path();
    s.xdmf = writer->xdmf_path();
  }
  s.steps = solver->steps();
  s.physical_time = solver->time();
  s.end_time = scene.time.end;
  s.spacing = scene.spacing;
  s.final_energy = solver->energies().total();
  s.contact_work = value_of(final_row, "contact_work");
  s.energy_drift =
      s.initial_energy > 0 ? (s.final_energy - s.initial_energy - s.contact_work) / s.initial_energy : 0;
  s.max_penetration = plate ? plate->max_overlap() : 0.0;
  if (plate) s.first_contact = plate->first_contact();
  s.time_by_part = solver->time_by_part();
  for (std::size_t q = 0; q < s.time_by_part.size() && q < parts_at_setup.size(); ++q)
    s.time_by_part[q].second -= parts_at_setup[q].second;
  s.health_seconds = solver->health_seconds() - health_at_setup;
  s.parallel_steps = solver->thread_tuner().parallel_steps();
  if (processes) {
    s.processes = opt.processes->size();
    s.ghost_fraction = processes->sum(static_cast<double>(solver->particles().ghosts)) /
                       std::max<double>(1, static_cast<double>(s.particles));
    const HaloCounts counts = solver->halo()->counts();
    s.ghost_selections = counts.selections;
    s.recuts = counts.recuts;
    s.migrated = counts.migrated;
  }
  s.wall_seconds = std::chrono::duration<double>(clock::now() - wall0).count();
  return s;
}

}  // namespace

namespace {
/// Runs `checks` on process 0 only (they touch the output: lock, restart data) and ends every
/// process with its error when they fail, so that no process waits for one that gave up.
template <class Checks>
void on_process_0(const RunOptions& options, Checks&& checks) {
  const bool root = !options.processes || options.processes->rank() == 0;
  std::exception_ptr failed;
  if (root) try {
      checks();
    } catch (...) {
      failed = std::current_exception();
    }
  const bool everyone_ok = !options.processes || options.processes->min(failed ? 0.0 : 1.0) > 0;
  if (failed) std::rethrow_exception(failed);
  if (!everyone_ok) throw std::runtime_error("process 0 could not start the run (its error is above)");
}
}  // namespace

RunSummary run_scene(const Scene& scene, const RunOptions& options) {
  const std::filesystem::path h5 = run_file_of(scene);
  std::optional<io::RunLock> lock;
  on_process_0(options, [&] {
    std::filesystem::create_directories(scene.output.dir);
    lock.emplace(io::RunLock::acquire(h5, options.on_note));  // before any work
    const auto restart = io::restart_path(h5);
    if (std::filesystem::exists(restart)) {
      if (!options.overwrite_unfinished)
        throw io::OutputError(
            restart, fmt::format("it holds the restart data of an unfinished run; continue that run with "
                                 "`sphfrac run --resume {}`, or start again with --overwrite (which "
                                 "deletes it)",
                                 h5.string()));
      io::remove_durably(restart);
    }
    if (options.on_note && std::filesystem::exists(h5))
      options.on_note(
          fmt::format("replacing the earlier run in {} (its frames, time series and index)", h5.string()));
  });
  return scene.dimension == 3 ? run<3>(scene, options, nullptr) : run<2>(scene, options, nullptr);
}

RunSummary resume_run(const std::filesystem::path& run_h5, const RunOptions& options) {
  if (!std::filesystem::exists(run_h5))
    throw io::RestartError(run_h5,
                           "the run file is missing (no such file): give the RUN.h5 that `sphfrac run` "
                           "printed as its output");
  std::optional<io::RunLock> lock;
  on_process_0(options,
               [&] { lock.emplace(io::RunLock::acquire(run_h5, options.on_note)); });  // before any work
  const io::RestartState state = io::read_restart(run_h5);  // every process reads it
  Scene scene;
  try {
    // The resolved scene the run started with; the output stays where the run file is now.
    scene = parse_scene(state.strings.at("scene_toml"), state.strings.at("scene_file"));
  } catch (const SceneError& e) {
    throw io::RestartError(io::restart_path(run_h5), std::string("its scene no longer parses: ") + e.what());
  }
  scene.output.dir = run_h5.parent_path().empty() ? "." : run_h5.parent_path().string();
  scene.output.name = run_h5.stem().string();
  return scene.dimension == 3 ? run<3>(scene, options, &state) : run<2>(scene, options, &state);
}

}  // namespace sim
