#include "study/stability.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "sim/run.hpp"
#include "sim/scene/scene_toml.hpp"

namespace study {
namespace {

namespace fs = std::filesystem;

// Markdown table cells must not contain '|' or newlines.
std::string cell(std::string s) {
  for (auto& c : s)
    if (c == '|' || c == '\n') c = c == '|' ? '/' : ' ';
  return s;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct Planned {
  StabilityCase c;
  std::string name;
  sim::Scene scene;
};

void write_csv(const fs::path& path, const std::vector<StabilityRow>& rows) {
  std::ofstream f(path);
  f << "scene,expect,outcome,as_expected,particles,spacing_m,steps,end_time_s,reached_time_s,min_dt_s,min_dt_"
       "limiter,"
       "energy_drift,energy_bound,max_penetration_dx,wall_s,health_check_s,diagnostic\n";
  for (const auto& r : rows)
    f << fmt::format(
        "{},{},{},{},{},{:.6g},{},{:.6g},{:.6g},{:.6g},{},{:.6g},{:.6g},{:.6g},{:.3f},{:.3f},{}\n", r.name,
        r.expect, r.outcome, r.as_expected ? 1 : 0, r.particles, r.spacing, r.steps, r.end_time,
        r.reached_time, r.min_dt, r.min_dt_limiter, r.energy_drift, r.energy_bound, r.max_penetration,
        r.wall_seconds, r.health_seconds, csv_field(r.diagnostic));
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

void write_md(const fs::path& path, const StabilityOptions& o, const std::vector<StabilityRow>& rows,
              const std::vector<Planned>& plan, int unexpected) {
  std::ofstream f(path);
  f << "# Stability table\n\n";
  f << fmt::format("Manifest `{}`{}; {}.\n\n", o.manifest.string(),
                   o.small ? " (small versions: `--small`)" : "", sim::version_string());
  if (!o.command.empty()) f << "Regenerate with:\n\n```\n" << o.command << "\n```\n\n";
  f << fmt::format("{} scenes, {} with the expected outcome, {} unexpected.\n\n", rows.size(),
                   rows.size() - unexpected, unexpected);
  f << "Energy drift = (E_end - E_0 - W_contact) / E_0 at the end of the run (or at the last good state); "
       "the "
       "solver stops a run whose drift exceeds the bound (`health.energy_growth`) at any step. Penetration "
       "is the "
       "largest plate overlap in units of the spacing dx (stop bound `health.penetration`).\n\n";
  f << "| scene | particles | dx (mm) | expected | outcome | ok | steps | t reached / end (ms) | min dt (s) "
       "[criterion] | energy drift (bound) | max penetration (dx) | wall (s) | health checks |\n";
  f << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    f << fmt::format(
        "| {} | {} | {:.3g} | {} | {} | {} | {} | {:.4g} / {:.4g} | {:.3e} [{}] | {:+.3e} ({:g}) | "
        "{:.3g} | {:.1f} | {:.1f} % |\n",
        r.name, r.particles, r.spacing * 1e3, r.expect, r.outcome, r.as_expected ? "yes" : "**NO**", r.steps,
        r.reached_time * 1e3, r.end_time * 1e3, r.min_dt, r.min_dt_limiter, r.energy_drift, r.energy_bound,
        r.max_penetration, r.wall_seconds, 100 * r.health_seconds / std::max(r.wall_seconds, 1e-12));
  f << "\n## Diagnostics of the stopped runs\n\n";
  bool any = false;
  for (const auto& r : rows)
    if (!r.diagnostic.empty()) {
      f << "- **" << r.name << "**: " << cell(r.diagnostic) << "\n";
      any = true;
    }
  if (!any) f << "None.\n";
  f << "\n## What each scene tests\n\n";
  for (const auto& p : plan) {
    f << "- **" << p.name << "** (`" << p.c.file << "`): " << cell(p.c.why);
    if (o.small && !p.c.small.empty()) {
      std::string ov;
      for (const auto& s : p.c.small) ov += (ov.empty() ? "" : " ") + s;
      f << " Small version: `" << ov << "`.";
    }
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

const std::vector<std::string>& stability_outcomes() {
  static const std::vector<std::string> o{"complete",      "non_finite", "dt_floor",
                                          "energy_growth", "escape",     "penetration"};
  return o;
}

std::vector<StabilityCase> read_stability_manifest(const fs::path& manifest) {
  const std::string m = manifest.string();
  toml::table root;
  try {
    root = toml::parse_file(m);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}: line {}: TOML syntax error: {}", m, e.source().begin.line,
                                            std::string(e.description())));
  }
  for (const auto& [k, v] : root)
    if (k.str() != "scenes")
      throw std::invalid_argument(fmt::format("{}: {}: unknown key; allowed: scenes", m, k.str()));
  const auto* arr = root["scenes"].as_array();
  if (!arr || arr->empty()) throw std::invalid_argument(m + ": scenes: missing; add [[scenes]] tables");
  std::vector<StabilityCase> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto* t = arr->get(i)->as_table();
    const std::string at = fmt::format("{}: scenes.{}", m, i);
    if (!t) throw std::invalid_argument(at + ": expected a table [[scenes]]");
    for (const auto& [k, v] : *t)
      if (k.str() != "file" && k.str() != "expect" && k.str() != "small" && k.str() != "why")
        throw std::invalid_argument(
            fmt::format("{}.{}: unknown key; allowed: file, expect, small, why", at, k.str()));
    StabilityCase c;
    auto file = (*t)["file"].value<std::string>();
    auto expect = (*t)["expect"].value<std::string>();
    if (!file) throw std::invalid_argument(at + ".file: missing required string");
    if (!expect) throw std::invalid_argument(at + ".expect: missing required string");
    c.file = *file;
    c.expect = *expect;
    const auto& ok = stability_outcomes();
    if (std::find(ok.begin(), ok.end(), c.expect) == ok.end()) {
      std::string list;
      for (const auto& s : ok) list += (list.empty() ? "" : ", ") + s;
      throw std::invalid_argument(fmt::format("{}.expect = \"{}\": must be one of: {}", at, c.expect, list));
    }
    c.why = (*t)["why"].value<std::string>().value_or("");
    if (const auto* small = (*t)["small"].as_array())
      for (const auto& e : *small) {
        auto s = e.value<std::string>();
        if (!s) throw std::invalid_argument(at + ".small: expected an array of \"key=value\" strings");
        c.small.push_back(*s);
      }
    out.push_back(std::move(c));
  }
  return out;
}

StabilityResult run_stability(const StabilityOptions& o) {
  const auto cases = read_stability_manifest(o.manifest);
  const fs::path base = o.manifest.parent_path();
  const fs::path runs = o.out / "runs";
  fs::create_directories(runs);
  // Load every scene first: a typo costs nothing.
  std::vector<Planned> plan;
  for (const auto& c : cases) {
    Planned p{c, fs::path(c.file).stem().string(), {}};
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), p.name) == o.only.end()) continue;
    std::vector<std::string> ov;
    if (o.small) ov = c.small;
    ov.insert(ov.end(), o.overrides.begin(), o.overrides.end());
    ov.push_back("output.dir=" + sim::toml_string(runs.string()));
    ov.push_back("output.name=" + sim::toml_string(p.name));
    p.scene = sim::load_scene((base / c.file).string(), ov);
    plan.push_back(std::move(p));
  }
  for (const auto& name : o.only)
    if (std::none_of(plan.begin(), plan.end(), [&](const Planned& p) { return p.name == name; }))
      throw std::invalid_argument("--only " + name + ": no such scene in " + o.manifest.string());

  StabilityResult res;
  for (const auto& p : plan) {
    sim::RunOptions ro;
    ro.return_on_stop = true;
    const sim::RunSummary s = sim::run_scene(p.scene, ro);
    StabilityRow r;
    r.name = p.name;
    r.file = p.c.file;
    r.expect = p.c.expect;
    r.outcome = s.stopped ? s.stopped->check : "complete";
    r.as_expected = r.outcome == r.expect;
    r.particles = s.particles;
    r.spacing = p.scene.spacing;
    r.steps = s.steps;
    r.end_time = p.scene.time.end;
    r.reached_time = s.physical_time;
    r.min_dt = std::isfinite(s.min_dt) ? s.min_dt : 0.0;
    r.min_dt_limiter = s.min_dt_limiter;
    r.energy_drift = s.energy_drift;
    r.energy_bound = p.scene.health.energy_growth;
    r.max_penetration = s.max_penetration / p.scene.spacing;
    r.wall_seconds = s.wall_seconds;
    r.health_seconds = s.health_seconds;
    if (s.stopped) r.diagnostic = s.stopped->message;
    if (!r.as_expected) ++res.unexpected;
    if (o.log)
      o.log(fmt::format("{}: {} after {} steps, t = {:.4g} ms (expected {}){}", r.name, r.outcome, r.steps,
                        r.reached_time * 1e3, r.expect, r.as_expected ? "" : "  <-- UNEXPECTED"));
    res.rows.push_back(std::move(r));
  }
  res.md = o.out / "stability.md";
  res.csv = o.out / "stability.csv";
  write_csv(res.csv, res.rows);
  write_md(res.md, o, res.rows, plan, res.unexpected);
  return res;
}

}  // namespace study
