// `sphfrac converge SCENE --spacings a,b,... | --counts n1,n2,... [--seeds s1,...] [-o DIR] [--set k=v]`:
// run a scene at several resolutions and write the convergence study. Parsing only; the work is in
// study/ and analysis/convergence.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "analysis/io/input_error.hpp"
#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "sim/io/output_error.hpp"
#include "sim/scene/scene.hpp"
#include "study/converge.hpp"

namespace cli {
namespace {

struct ConvergeArgs {
  study::ConvergeOptions options;
  std::vector<std::string> exact;
  bool quiet = false;
};

std::string quoted(const std::string& a) {
  return a.find_first_of(" \"'$*?()[]{};&|<>") == std::string::npos ? a : "'" + a + "'";
}

// The command that regenerates the study, from the parsed options (for the report).
std::string command_line(const ConvergeArgs& a) {
  const auto& o = a.options;
  std::string s = "sphfrac converge " + quoted(o.scene);
  const auto join = [](const auto& v) {
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "" : ",") + fmt::format("{}", x);
    return out;
  };
  if (!o.spacings.empty()) s += " --spacings " + join(o.spacings);
  if (!o.counts.empty()) s += " --counts " + join(o.counts);
  if (!o.seeds.empty()) s += " --seeds " + join(o.seeds);
  s += " -o " + quoted(o.out.string());
  for (const auto& v : o.overrides) s += " --set " + quoted(v);
  for (const auto& v : a.exact) s += " --exact " + quoted(v);
  const analysis::AnalysisOptions defaults;
  if (o.analysis.link.damage_threshold != defaults.link.damage_threshold)
    s += fmt::format(" --damage-threshold {}", o.analysis.link.damage_threshold);
  if (o.analysis.min_fragment_particles != defaults.min_fragment_particles)
    s += fmt::format(" --min-particles {}", o.analysis.min_fragment_particles);
  return s;
}

ExitCode run(ConvergeArgs& a) {
  auto& o = a.options;
  try {
    for (const auto& e : a.exact) {
      const auto eq = e.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--exact wants key=value, got " + e);
      std::size_t used = 0;
      const std::string v = e.substr(eq + 1);
      const double x = std::stod(v, &used);
      if (used != v.size()) throw std::invalid_argument("--exact " + e + ": the value is not a number");
      o.exact[e.substr(0, eq)] = x;
    }
  } catch (const std::logic_error& e) {
    std::cerr << "sphfrac converge: bad option: " << e.what() << "\n";
    return 2;
  }
  o.command = command_line(a);
  if (!a.quiet) o.log = [](const std::string& line) { std::cerr << "sphfrac converge: " << line << "\n"; };
  try {
    const auto r = study::run_convergence(o);
    std::cout << fmt::format(
        "sphfrac converge: {} resolutions, {} runs made, {} reused, {} stopped; wrote {}\n",
        r.study.levels.size(), r.runs_made, r.runs_reused, r.runs_failed, r.report.string());
    return r.runs_failed > 0 ? 1 : 0;
  } catch (...) {
    return run_error_exit("sphfrac converge");
  }
}

}  // namespace

void register_converge(CLI::App& app, ExitCode& code) {
  auto args = std::make_shared<ConvergeArgs>();
  auto& o = args->options;
  auto* cmd = app.add_subcommand(
      "converge", "Run a scene at several resolutions: error against spacing and wall time, observed order");
  cmd->add_option("scene", o.scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  auto* sp = cmd->add_option("--spacings", o.spacings, "particle spacings (m), comma separated")
                 ->delimiter(',')
                 ->check(CLI::PositiveNumber);
  auto* ct = cmd->add_option("--counts", o.counts,
                             "particle counts in the first body (target_count), comma separated")
                 ->delimiter(',')
                 ->check(CLI::PositiveNumber);
  sp->excludes(ct);
  cmd->add_option("--seeds", o.seeds,
                  "seeds per resolution (weibull flaw mode ensembles); default: the scene's")
      ->delimiter(',');
  cmd->add_option("-o,--out,--output", o.out, "output directory (runs go to DIR/runs)")
      ->capture_default_str();
  cmd->add_option("--set", o.overrides, "override a scene key in every run: key=value (repeatable)");
  cmd->add_option("--exact", args->exact,
                  "exact answer of a quantity: key=value (repeatable), e.g. restitution_mean_speed=1");
  cmd->add_flag("--reuse", o.reuse, "keep runs already in DIR/runs made from the same resolved scene");
  cmd->add_option("--damage-threshold", o.analysis.link.damage_threshold, "debris at or above this damage")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--min-particles", o.analysis.min_fragment_particles, "particles a counted fragment needs")
      ->capture_default_str();
  cmd->add_flag(
      "--no-plots", [&o](std::int64_t) { o.plots = false; }, "skip the PNG plots");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress lines");
  cmd->callback([args, &code] { code = run(*args); });
}

}  // namespace cli
