// `sphfrac run SCENE [-o DIR] [--set key=value ...]`: run a scene, show progress, print a summary.
#include <fmt/format.h>
#include <omp.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "sim/io/output_error.hpp"
#include "sim/parallel/communicator.hpp"
#include "sim/run.hpp"
#include "sim/scene/plausibility.hpp"
#include "sim/scene/scene_toml.hpp"
#include "sim/solver.hpp"

namespace cli {
namespace {

// SIGINT / SIGTERM end the run cleanly at the next step (the output stays complete); the handler
// is one-shot, so a second signal terminates at once as usual.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

struct RunArgs {
  std::string scene;
  std::string resume;
  double checkpoint_every = 300;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  std::string summary_json;
  int threads = 0;
  std::optional<double> memory_limit;  ///< bytes; default: the memory available
  bool ignore_memory_estimate = false;
  bool overwrite = false;
};

void print_progress(const sim::RunProgress& p) {
  const double frac = p.end > 0 ? std::min(1.0, p.time / p.end) : 1.0;
  const double eta = frac > 0 ? p.wall_seconds * (1 - frac) / frac : 0;
  const int width = 30, fill = static_cast<int>(frac * width);
  std::fprintf(stderr, "\r[%s%s] %5.1f%%  t = %.4g ms  step %lld  ETA %.1f s   ",
               std::string(fill, '=').c_str(), std::string(width - fill, ' ').c_str(), 100 * frac,
               p.time * 1e3, static_cast<long long>(p.steps), eta);
  std::fflush(stderr);
}

// The summary as JSON, for scripts (scripts/performance.sh reads it with jq): counts and the wall
// time split by what the run did, in seconds.
void write_summary_json(const std::string& path, const sim::Scene& scene, const sim::RunSummary& s) {
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (const auto& [name, seconds] : s.time_by_part) parts.push_back({{"part", name}, {"seconds", seconds}});
  nlohmann::ordered_json limiters = nlohmann::ordered_json::object();
  for (const auto& [name, n] : s.limiter_steps) limiters[name] = n;
  const nlohmann::ordered_json j{
      {"scene", scene.source},
      {"version", sim::version_string()},
      {"particles", s.particles},
      {"steps", s.steps},
      {"steps_this_run", s.steps_made()},
      {"frames", s.frames},
      {"physical_time", s.physical_time},
      {"wall_seconds", s.wall_seconds},
      {"setup_seconds", s.setup_seconds},
      {"step_seconds", s.step_seconds},
      {"health_seconds", s.health_seconds},
      {"frame_seconds", s.frame_seconds},
      {"row_seconds", s.row_seconds},
      {"checkpoint_seconds", s.checkpoint_seconds},
      {"parallel_steps", s.parallel_steps},
      {"processes", s.processes},
      {"ghost_fraction", s.ghost_fraction},
      {"ghost_selections", s.ghost_selections},
      {"recuts", s.recuts},
      {"migrated", s.migrated},
      {"time_by_part", parts},
      {"limiter_steps", limiters},
      {"energy_dissipated", -s.energy_drift},  // (E_0 + W_contact - E_end) / E_0
      {"interrupted", s.interrupted},
      {"ended", s.stopped       ? "stopped"
                : s.interrupted ? "interrupted"
                                : "completed"},
  };
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw sim::io::OutputError(path, "the run summary could not be written");
}

// Empty when `path` can be written, else why not. Found before the run, so that a long run does
// not end without its summary; a file that did not exist is removed again.
std::string unwritable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool existed = fs::exists(path, ec);
  if (existed && fs::is_directory(path, ec)) return "is a directory";
  std::ofstream probe(path, std::ios::app);
  if (!probe) return std::string("cannot be written: ") + std::strerror(errno);
  probe.close();
  if (!existed) fs::remove(path, ec);
  return {};
}

// The run's size and the scene's plausibility, before any work: prints the particle count, the
// spacing (and the target_count it was solved for), memory and steps, and the warnings; false
// (exit 2) when the memory estimate exceeds the limit.
bool check_before_run(const sim::Scene& scene, const RunArgs& a) {
  const sim::RunEstimate e = sim::estimate_run(scene);
  std::cout << scene.source << ": " << sim::describe(e) << "\n";
  for (const auto& w : sim::plausibility_warnings(scene)) std::cerr << "sphfrac run: warning: " << w << "\n";
  for (const auto& n : sim::plausibility_notes(scene)) std::cerr << "sphfrac run: note: " << n << "\n";
  if (a.ignore_memory_estimate) return true;
  const std::optional<double> limit = a.memory_limit ? a.memory_limit : sim::available_memory_bytes();
  if (!limit) return true;
  const std::string why = sim::memory_refusal(
      scene, e, *limit,
      a.memory_limit ? "given by --memory-limit" : "this machine has available (MemAvailable)");
  if (why.empty()) return true;
  std::cerr << "sphfrac run: " << why << "\n";
  return false;
}

int run_command(const RunArgs& a) {
  // Under mpirun every process runs this; process 0 alone talks to the user (the others' errors
  // still reach stderr).
  const sim::parallel::Communicator world;
  std::streambuf* const stdout_buffer = std::cout.rdbuf();
  struct RestoreStdout {
    std::streambuf* buffer;
    ~RestoreStdout() { std::cout.rdbuf(buffer); }
  } restore{stdout_buffer};
  if (world.rank() != 0) std::cout.rdbuf(nullptr);
  if (a.scene.empty() == a.resume.empty()) {
    std::cerr << "sphfrac run: give either a SCENE or --resume RUN.h5\n";
    return 2;
  }
  sim::Scene scene;
  if (!a.resume.empty()) {
    scene.source = a.resume;
  } else
    try {
      auto overrides = a.overrides;
      if (!a.out_dir.empty()) overrides.push_back("output.dir=" + sim::toml_string(a.out_dir));
      scene = sim::load_scene(a.scene, overrides);
    } catch (const sim::SceneError& e) {
      std::cerr << "sphfrac run: bad scene: " << e.what() << "\n";
      return 2;
    }
  if (!a.summary_json.empty())
    if (const std::string why = unwritable(a.summary_json); !why.empty()) {
      std::cerr << "sphfrac run: --summary-json " << a.summary_json << ": " << why << "\n";
      return 2;
    }
  // The estimate and its refusal on process 0, the answer for all (the scene is the same on each).
  bool fits = true;
  if (a.resume.empty() && world.rank() == 0) fits = check_before_run(scene, a);
  if (world.min(fits ? 1.0 : 0.0) == 0) return 2;
  sim::RunOptions opt;
  opt.checkpoint_every = a.checkpoint_every;
  opt.threads = a.threads;
  install_stop_handlers();
  opt.stop_requested = [] { return g_stop_signal != 0; };
  opt.stop_reason = [] { return std::string(g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM"); };
  opt.overwrite_unfinished = a.overwrite;
  opt.on_note = [](const std::string& note) { std::cerr << "sphfrac run: note: " << note << "\n"; };
  if (world.size() > 1) opt.processes = &world;
  const bool tty = isatty(fileno(stderr)) && world.rank() == 0;
  if (tty && !a.quiet) opt.on_progress = print_progress;
  try {
    const sim::RunSummary s = a.resume.empty() ? sim::run_scene(scene, opt) : sim::resume_run(a.resume, opt);
    if (s.resumed_from)
      std::cout << fmt::format("{}: resumed from its restart data at t = {:.4g} ms\n", a.resume,
                               *s.resumed_from * 1e3);
    if (tty && !a.quiet) std::fprintf(stderr, "\n");
    std::cout << fmt::format(
        "{}: {} particles, {} steps{} to t = {:.4g} ms in {:.2f} s wall ({:.3g} particle-steps/s)\n"
        "  energy dissipated (E_0 + W_contact - E_end)/E_0 = {:+.3e} (viscosity, damage); min dt {:.3e} s "
        "({})\n",
        scene.source, s.particles, s.steps,
        s.steps_at_start ? fmt::format(" ({} of them in this run)", s.steps_made()) : std::string(),
        s.physical_time * 1e3, s.wall_seconds,
        s.particles * static_cast<double>(s.steps_made()) / std::max(s.wall_seconds, 1e-9), -s.energy_drift,
        s.min_dt, s.min_dt_limiter);
    std::string limiters;
    for (const auto& [name, n] : s.limiter_steps) limiters += fmt::format(" {} {},", name, n);
    if (!limiters.empty()) limiters.pop_back();
    std::cout << "  steps limited by:" << limiters << "\n";
    std::string parts;
    for (const auto& [name, seconds] : s.time_by_part)
      parts += fmt::format(" {} {:.0f} %,", name, 100 * seconds / std::max(s.wall_seconds, 1e-9));
    if (!parts.empty()) parts.pop_back();
    std::cout << "  wall time by part:" << parts << " (the rest: output and diagnostics)\n";
    const double per_step = s.step_seconds / std::max<double>(1, s.steps_made());
    const double per_frame = s.frame_seconds / std::max(1, s.frames);
    std::cout << fmt::format(
        "  wall time: start-up {:.3f} s, steps {:.3f} s ({:.3g} ms a step, health checks {:.0f} %), frames "
        "{:.3f} s ({:.3g} ms a frame = {:.2g} steps), time-series rows {:.3f} s, restart data {:.3f} s\n",
        s.setup_seconds, s.step_seconds, 1e3 * per_step,
        100 * s.health_seconds / std::max(s.step_seconds, 1e-9), s.frame_seconds, 1e3 * per_frame,
        per_frame / std::max(per_step, 1e-12), s.row_seconds, s.checkpoint_seconds);
    const int threads = a.threads > 0 ? a.threads : omp_get_max_threads();
    const std::string where =
        world.size() > 1 ? fmt::format(", in each of {} processes (process 0's figures)", world.size()) : "";
    if (threads == 1)
      std::cout << fmt::format("  threads: one{}\n", where);
    else
      std::cout << fmt::format(
          "  threads: {} of the steps on {} threads, the rest on one ({}){}\n",
          fmt::format("{:.0f} %", 100.0 * s.parallel_steps / std::max<double>(1, s.steps_made())), threads,
          a.threads > 0 ? "--threads" : "measured step by step: the faster count", where);
    if (s.processes > 1)
      std::cout << fmt::format(
          "  processes: {} (Zoltan RCB shares); ghosts at the end {:.0f} % of the particles, summed over "
          "the processes, chosen {} times; domains cut again {} times, {} particles migrated\n",
          s.processes, 100 * s.ghost_fraction, s.ghost_selections, s.recuts, s.migrated);
    if (s.first_contact)
      std::cout << fmt::format(
          "  first plate contact at t = {:.4g} ms; max penetration {:.3g} of the spacing\n",
          *s.first_contact * 1e3, s.max_penetration / s.spacing);
    std::cout << "  output: " << s.h5.string() << " (" << s.frames << " frames), " << s.xdmf.string() << "\n";
    if (!a.summary_json.empty() && world.rank() == 0) write_summary_json(a.summary_json, scene, s);
    if (s.interrupted) {
      const int sig = g_stop_signal;
      if (world.rank() == 0)
        std::cerr << fmt::format(
            "sphfrac run: stopped by {} at t = {:.4g} ms of {:.4g} ms; {} is complete up to there\n",
            sig == SIGINT ? "SIGINT" : "SIGTERM", s.physical_time * 1e3, s.end_time * 1e3, s.h5.string());
      return 128 + sig;
    }
  } catch (const sim::io::RestartError& e) {
    std::cerr << "\nsphfrac run: " << e.what() << "\n";
    return 2;
  } catch (const sim::io::OutputError& e) {
    std::cerr << "\nsphfrac run: output error: " << e.what() << "\n";
    return 2;
  } catch (const sim::SceneError& e) {
    std::cerr << "\nsphfrac run: bad scene: " << e.what() << "\n";
    return 2;
  } catch (const sim::SolverError& e) {
    // Spread over processes, each says what it found among its own particles.
    const std::string who =
        world.size() > 1 ? fmt::format(" (process {} of {})", world.rank(), world.size()) : "";
    std::cerr << "\nsphfrac run: stopped" << who << ": " << e.what()
              << (world.rank() == 0
                      ? "\n  the run file ends with the last state that passed the health checks\n"
                      : "\n");
    return 1;
  }
  return 0;
}

}  // namespace

void register_run(CLI::App& app, ExitCode& code) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run a scene (TOML) and write RUN.h5 + RUN.xdmf");
  cmd->add_option("scene", args->scene, "Scene file (TOML)")->check(CLI::ExistingFile);
  cmd->add_option("-o,--output,--out", args->out_dir, "Output folder (overrides output.dir)");
  cmd->add_option("--set", args->overrides, "Override a scene key: key=value (repeatable)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar");
  cmd->add_option(
         "--resume", args->resume,
         "Continue the run RUN.h5 from its restart data RUN.restart.h5 (same final state, bit for bit)")
      ->excludes("--set")
      ->excludes("--output");
  cmd->add_flag("--overwrite", args->overwrite,
                "Start the scene again even where an unfinished run left restart data (deletes it; "
                "without this flag such a run is refused: continue it with --resume)")
      ->excludes("--resume");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Write restart data at the start and every this many wall seconds (0: every step; "
                  "negative: only when stopped by SIGINT/SIGTERM)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "OpenMP threads of every step (default 0: each step measured between one thread and "
                  "OMP_NUM_THREADS or all cores, the faster kept; the result is the same either way)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--summary-json", args->summary_json,
                  "Also write the run's summary (counts, wall time by part, in seconds) to this JSON file");
  cmd->add_option("--memory-limit", args->memory_limit,
                  "Refuse a run whose memory estimate exceeds this size, e.g. 8GB (default: the memory "
                  "available, MemAvailable in /proc/meminfo)")
      ->transform(CLI::AsSizeValue(true));
  cmd->add_flag("--ignore-memory-estimate", args->ignore_memory_estimate,
                "Run even when the memory estimate exceeds the limit");
  cmd->callback([args, &code]() { code = run_command(*args); });
}

}  // namespace cli
