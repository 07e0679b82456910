#include "study/converge.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "analysis/convergence/measure.hpp"
#include "analysis/convergence/writers.hpp"
#include "sim/io/output_error.hpp"
#include "sim/run.hpp"
#include "sim/scene/scene_toml.hpp"
#include "sim/solver.hpp"

namespace study {
namespace {

namespace fs = std::filesystem;
namespace conv = analysis::convergence;

struct PlannedRun {
  std::string name;
  sim::Scene scene;
  fs::path h5, record;  ///< the run file and its record (wall time, steps, resolved scene)
};

void check(const ConvergeOptions& o) {
  if (o.spacings.empty() == o.counts.empty())
    throw std::invalid_argument("give either --spacings or --counts (a list of at least two)");
  const std::size_t n = o.spacings.size() + o.counts.size();
  if (n < 2) throw std::invalid_argument("a convergence study needs at least two resolutions");
  for (double h : o.spacings)
    if (!(h > 0) || !std::isfinite(h))
      throw std::invalid_argument(fmt::format("spacing {} is not positive", h));
  for (long c : o.counts)
    if (c < 1) throw std::invalid_argument(fmt::format("particle count {} is not positive", c));
}

std::vector<PlannedRun> plan(const ConvergeOptions& o, const std::vector<std::uint64_t>& seeds) {
  const std::string stem = fs::path(o.scene).stem().string();
  const fs::path runs_dir = o.out / "runs";
  std::vector<PlannedRun> runs;
  const std::size_t n = std::max(o.spacings.size(), o.counts.size());
  for (std::size_t k = 0; k < n; ++k)
    for (std::uint64_t seed : seeds) {
      PlannedRun r;
      std::vector<std::string> ov = o.overrides;
      if (!o.spacings.empty()) {
        r.name = fmt::format("{}-dx{:g}mm-s{}", stem, o.spacings[k] * 1e3, seed);
        ov.push_back(fmt::format("spacing={:.17g}", o.spacings[k]));
      } else {
        r.name = fmt::format("{}-n{}-s{}", stem, o.counts[k], seed);
        ov.push_back(fmt::format("target_count={}", o.counts[k]));
      }
      ov.push_back(fmt::format("seed={}", seed));
      ov.push_back("output.dir=" + sim::toml_string(runs_dir.string()));
      ov.push_back("output.name=" + sim::toml_string(r.name));
      r.scene = sim::load_scene(o.scene, ov);
      r.h5 = runs_dir / (r.name + ".h5");
      r.record = runs_dir / (r.name + ".run.json");
      runs.push_back(std::move(r));
    }
  return runs;
}

// The flaw mode of the damaged materials, "" without damage.
std::string flaw_mode(const sim::Scene& s) {
  if (!s.has_term("damage")) return "";
  std::string mode;
  for (const auto& m : s.materials)
    if (m.flaws) mode = mode.empty() || mode == m.flaws->mode ? m.flaws->mode : "mixed";
  return mode;
}

std::optional<std::pair<double, std::int64_t>> reusable(const PlannedRun& r) {
  std::error_code ec;
  if (!fs::exists(r.h5, ec) || !fs::exists(r.record, ec)) return std::nullopt;
  try {
    std::ifstream in(r.record);
    const auto j = nlohmann::json::parse(in);
    // Same scene and same code: a run from another commit may have other physics.
    if (j.at("scene_toml").get<std::string>() != r.scene.toml_text) return std::nullopt;
    if (j.at("version").get<std::string>() != sim::version_string()) return std::nullopt;
    return std::pair{j.at("wall_seconds").get<double>(), j.at("steps").get<std::int64_t>()};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void save_record(const PlannedRun& r, const sim::RunSummary& s) {
  nlohmann::json j{{"wall_seconds", s.wall_seconds}, {"steps", s.steps},
                   {"particles", s.particles},       {"spacing", r.scene.spacing},
                   {"seed", r.scene.seed},           {"version", sim::version_string()},
                   {"scene_toml", r.scene.toml_text}};
  std::ofstream out(r.record);
  out << j.dump(2) << "\n";
  if (!out) throw sim::io::OutputError(r.record, "cannot write the run record");
}

std::vector<std::string> notes_for(const std::string& mode, std::size_t seeds) {
  std::vector<std::string> n;
  if (mode == "threshold")
    n.push_back(
        "In `threshold` flaw mode each particle's activation strain is eps_min = (k V)^(-1/m) with V its own "
        "volume, so the rock gets stronger as the spacing shrinks (the Weibull size effect, by "
        "construction). "
        "Damage and fragment quantities therefore are not expected to converge to a resolution-independent "
        "answer in this mode.");
  if (mode == "threshold" && seeds > 1)
    n.push_back(
        "Seeds change nothing in `threshold` mode (no random flaws); the runs per seed are identical.");
  if (mode == "weibull")
    n.push_back(
        "In `weibull` flaw mode every particle gets random flaws drawn from the Weibull distribution "
        "(seeded), so "
        "each resolution is an ensemble: compare the seed spread with the discretisation error.");
  n.push_back(
      "Wall times are per run on the machine that made them (serial below 1,024 particles; above, each step "
      "on one "
      "thread or all, whichever measured faster); other load on the machine inflates them.");
  return n;
}

}  // namespace

ConvergeResult run_convergence(const ConvergeOptions& o) {
  check(o);
  const auto specs = conv::with_exact(conv::standard_quantities(), o.exact);
  auto say = [&](const std::string& s) {
    if (o.log) o.log(s);
  };
  std::vector<std::uint64_t> seeds = o.seeds;
  if (seeds.empty()) seeds.push_back(sim::load_scene(o.scene, o.overrides).seed);
  const auto runs = plan(o, seeds);  // every scene validated before any work
  const std::string mode = flaw_mode(runs.front().scene);

  ConvergeResult result;
  conv::StudyInfo info{o.scene, sim::version_string(),        o.command, o.overrides,
                       mode,    notes_for(mode, seeds.size())};
  std::vector<conv::RunRecord> records;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const std::string head =
        fmt::format("[{}/{}] {} (dx = {:.4g} mm)", i + 1, runs.size(), r.name, r.scene.spacing * 1e3);
    double wall = 0;
    std::int64_t steps = 0;
    if (auto kept = o.reuse ? reusable(r) : std::nullopt) {
      std::tie(wall, steps) = *kept;
      ++result.runs_reused;
      say(head + fmt::format(": reused ({:.2f} s when made)", wall));
    } else {
      say(head + ": running");
      try {
        const sim::RunSummary s = sim::run_scene(r.scene);
        wall = s.wall_seconds;
        steps = s.steps;
        save_record(r, s);
        ++result.runs_made;
        say(head + fmt::format(": {} particles, {} steps, {:.2f} s", s.particles, s.steps, s.wall_seconds));
      } catch (const sim::SolverError& e) {
        ++result.runs_failed;
        say(head + ": stopped: " + e.what());
        info.notes.push_back(
            fmt::format("Run `{}` (dx = {:.4g} mm, seed {}) was stopped by the solver and is left out: {}",
                        r.name, r.scene.spacing * 1e3, r.scene.seed, e.what()));
        continue;
      }
    }
    conv::RunRecord rec = conv::measure_run(r.h5.string(), o.analysis);
    rec.wall_seconds = wall;
    rec.steps = steps;
    records.push_back(std::move(rec));
  }
  if (records.empty()) throw std::runtime_error("no run completed");
  result.study = conv::analyse_study(records, specs);
  conv::write_study(o.out, result.study, info, o.plots);
  result.report = o.out / "convergence.md";
  return result;
}

}  // namespace study
