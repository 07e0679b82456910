#include "analysis/report/study_report.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/report/format.hpp"

namespace analysis {
namespace {

namespace fs = std::filesystem;
using format::csv_num;
using format::csv_quote;
using format::num;

std::string interval_text(const MeanInterval& m) {
  if (!m.half_width) return num(m.mean) + " (n = 1, no interval)";
  return fmt::format("{} ± {} (n = {})", num(m.mean), num(*m.half_width, 2), m.n);
}

std::string difference_text(const Difference& d) {
  if (!d.half_width) return num(d.value) + " (no interval: one seed)";
  return fmt::format("{} ± {}", num(d.value), num(*d.half_width, 2));
}

struct Counts {
  int made = 0, reused = 0, stopped = 0, failed = 0;
};
Counts counts(const StudyInputs& in) {
  Counts c;
  for (const auto& k : in.cases)
    ++(k.status == "made"      ? c.made
       : k.status == "reused"  ? c.reused
       : k.status == "stopped" ? c.stopped
                               : c.failed);
  return c;
}

void write_inputs(std::ostream& o, const StudyInputs& in) {
  const Counts c = counts(in);
  o << "# Study: `" << in.study_file << "`\n\n"
    << "Written by `sphfrac study` (" << in.version << "). Regenerate with:\n\n```sh\n"
    << in.command << "\n```\n\n"
    << "- base scene: `" << in.base_scene << "`\n";
  if (!in.overrides.empty()) {
    o << "- set in every case:";
    for (const auto& v : in.overrides) o << " `" << v << "`";
    o << "\n";
  }
  o << "- axes:";
  for (const auto& a : in.axes) {
    o << fmt::format(" `{}` ({}{}{}):", a.key, a.label, a.seed ? ", the seed axis" : "",
                     a.group.empty() ? "" : ", zipped in " + a.group);
    // With plot_values, each value with what the tables show for it.
    const bool shown = !a.shown.empty() && a.shown != a.values;
    for (std::size_t i = 0; i < a.values.size(); ++i)
      o << " " << a.values[i] << (shown ? " (" + a.label + " " + shown_value(a, i) + ")" : "");
    o << ";";
  }
  o << fmt::format(
      "\n- cases: {} in total, {} complete ({} run now, {} reused from earlier runs of the same "
      "scene and build), {} stopped by the solver, {} failed; stopped and failed cases are left out\n",
      in.cases.size(), c.made + c.reused, c.made, c.reused, c.stopped, c.failed);
  o << "\nIntervals are 95 % intervals of the mean over seeds (Student t with n - 1 degrees of freedom): "
       "they measure the scatter the flaw seed causes at this resolution, not the discretisation error.\n";
}

void write_means(std::ostream& o, const StudyInputs& in, const StudyStatistics& st) {
  o << "\n## Mean over seeds, with 95 % interval\n\n| quantity |";
  for (std::size_t p = 0; p < in.points.size(); ++p) o << " " << point_title(in, p) << " |";
  o << "\n|---|";
  for (std::size_t p = 0; p < in.points.size(); ++p) o << "---|";
  o << "\n";
  for (const auto& s : study_quantities()) {
    o << "| " << s.label << " |";
    for (std::size_t p = 0; p < in.points.size(); ++p) {
      const auto it = st.points[p].find(s.key);
      o << " " << (it == st.points[p].end() ? "n/a" : interval_text(it->second)) << " |";
    }
    o << "\n";
  }
  o << "\nDefinitions:";
  for (const auto& s : study_quantities()) o << " **" << s.label << "**: " << s.definition << ".";
  o << " n/a: not measured (e.g. fewer than 10 counted fragments for the size fits, or no unloading "
       "within the run).\n";
}

void write_comparisons(std::ostream& o, const StudyInputs& in, const StudyStatistics& st) {
  if (st.comparisons.empty()) return;
  o << "\n## Differences between neighbouring points\n\n"
       "Each difference is the later point's mean minus the earlier one's, with its 95 % interval "
       "(Welch's t, unequal variances). **exceeds scatter**: the interval excludes 0. *inside scatter*: "
       "the seeds scatter more than the points differ, so this study does not tell them apart.";
  if (!st.resolution.empty())
    o << " **resolved?** (for the differences that exceed the scatter): whether the difference also "
         "exceeds the discretisation error at that resolution (the finest level's estimate; at a "
         "coarser level, its error against the finest).";
  o << "\n";
  const bool any_resolution = !st.resolution.empty();
  for (const auto& c : st.comparisons) {
    o << fmt::format("\n### {} → {}\n\n| quantity | difference | verdict |{}\n|---|---|---|{}\n",
                     point_title(in, c.from), point_title(in, c.to), any_resolution ? " resolved? |" : "",
                     any_resolution ? "---|" : "");
    std::vector<std::string> inside;
    for (const auto& s : study_quantities()) {
      const auto it = c.differences.find(s.key);
      if (it == c.differences.end()) continue;
      const auto& d = it->second;
      const std::string verdict = !d.half_width         ? "no interval"
                                  : d.exceeds_scatter() ? "**exceeds scatter**"
                                                        : "*inside scatter*";
      if (d.half_width && !d.exceeds_scatter()) inside.push_back(s.label);
      std::string resolved;
      if (any_resolution) {
        const auto r = c.resolved.find(s.key);
        // Only a difference the seeds resolve can be asked whether the resolution does.
        resolved = !d.exceeds_scatter()    ? " - |"
                   : r == c.resolved.end() ? " unknown |"
                   : r->second             ? " yes |"
                                           : " no: within the resolution error |";
      }
      o << fmt::format("| {} | {} | {} |{}\n", s.label, difference_text(d), verdict, resolved);
    }
    if (!inside.empty()) {
      o << "\nInside the seed scatter:";
      for (std::size_t k = 0; k < inside.size(); ++k) o << (k ? ", " : " ") << inside[k];
      o << ".\n";
    }
  }
}

void write_resolution(std::ostream& o, const StudyStatistics& st) {
  if (st.resolution.empty()) {
    o << "\n## Resolution\n\nThis study has no spacing or target_count axis: it says nothing about the "
         "discretisation error, and a difference that exceeds the seed scatter may still be within it "
         "(docs/convergence.md).\n";
    return;
  }
  o << "\n## Error against resolution\n\nFor each family of points that differ only in resolution, "
       "converge's estimates (analysis/convergence): the error at the finest resolution (Richardson from "
       "the three finest, else the last change) beside the seed spread there. A quantity whose finest error "
       "is below 5 % of its value is reported as resolved to 5 %.\n";
  for (const auto& f : st.resolution) {
    o << "\n### " << f.name << "\n\n| quantity | finest value | finest error (estimate) | relative | seed "
      << "spread at finest | order (slope) | 5 % resolved? | verdict |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& q : f.study.quantities) {
      if (q.levels.empty()) continue;
      const auto& last = q.levels.back();
      std::optional<double> rel;
      if (q.finest_error && last.value && *last.value != 0) rel = *q.finest_error / std::abs(*last.value);
      o << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", q.spec.label, num(last.value),
                       q.finest_error ? num(q.finest_error) + " (" + q.finest_error_source + ")" : "n/a",
                       format::percent(rel), num(last.spread),
                       q.error_vs_spacing ? fmt::format("{:.2f}", q.error_vs_spacing->slope) : "n/a",
                       !rel          ? "unknown"
                       : *rel < 0.05 ? "yes"
                                     : "no",
                       q.verdict);
    }
  }
}

void write_cases(std::ostream& o, const StudyInputs& in) {
  o << "\n## Cases\n\n| case | status | particles | spacing (mm) | wall time (s) | note "
       "|\n|---|---|---|---|---|---|\n";
  for (const auto& c : in.cases)
    o << fmt::format("| {} | {} | {} | {} | {} | {} |\n", c.name, c.status,
                     c.measure ? std::to_string(c.measure->record.particles) : "",
                     c.measure ? num(c.measure->record.spacing * 1e3) : "", num(c.wall_seconds, 3),
                     c.message);
}

}  // namespace

void write_study_markdown(std::ostream& o, const StudyInputs& in, const StudyStatistics& st,
                          const std::vector<fs::path>& figures) {
  write_inputs(o, in);
  write_means(o, in, st);
  write_comparisons(o, in, st);
  write_resolution(o, st);
  if (!figures.empty()) {
    o << "\n## Figures\n\n";
    for (const auto& f : figures)
      o << "![" << f.stem().string() << "](figures/" << f.filename().string() << ")\n\n";
  }
  write_cases(o, in);
}

void write_study_csv(std::ostream& o, const StudyInputs& in) {
  o << "case,point,status,wall_seconds,particles,spacing,seed";
  for (const auto& a : in.axes) o << "," << csv_quote(a.key);
  for (const auto& s : study_quantities()) o << "," << s.key;
  o << "\n";
  for (const auto& c : in.cases) {
    const auto* m = c.measure ? &*c.measure : nullptr;
    o << fmt::format("{},{},{},{:.6g},{},{},{}", csv_quote(c.name), csv_quote(in.points[c.point].name),
                     c.status, c.wall_seconds, m ? std::to_string(m->record.particles) : "",
                     m ? fmt::format("{:.10g}", m->record.spacing) : "",
                     m ? std::to_string(m->record.seed) : "");
    for (std::size_t a = 0; a < in.axes.size(); ++a) {
      // The case's own value: its point's, or for the seed axis, the seed it ran with.
      o << ","
        << (in.axes[a].seed ? (m ? std::to_string(m->record.seed) : "")
                            : csv_quote(in.axes[a].values[in.points[c.point].index[a]]));
    }
    for (const auto& s : study_quantities()) {
      std::optional<double> v;
      if (m)
        if (auto it = m->record.scalars.find(s.key); it != m->record.scalars.end()) v = it->second;
      o << "," << csv_num(v);
    }
    o << "\n";
  }
}

void write_study_json(std::ostream& o, const StudyInputs& in, const StudyStatistics& st) {
  using J = nlohmann::ordered_json;
  auto opt = [](const std::optional<double>& v) { return v ? J(*v) : J(nullptr); };
  J j{{"study_file", in.study_file},
      {"base_scene", in.base_scene},
      {"version", in.version},
      {"command", in.command},
      {"overrides", in.overrides}};
  J axes = J::array();
  for (const auto& a : in.axes)
    axes.push_back({{"key", a.key},
                    {"label", a.label},
                    {"values", a.values},
                    {"shown", a.shown.empty() ? a.values : a.shown},
                    {"group", a.group},
                    {"seed", a.seed},
                    {"resolution", a.resolution}});
  j["axes"] = axes;
  J points = J::array();
  for (std::size_t p = 0; p < in.points.size(); ++p) {
    J q = J::object();
    for (const auto& [key, m] : st.points[p])
      q[key] = {{"mean", m.mean}, {"n", m.n}, {"sd", opt(m.sd)}, {"half_width_95", opt(m.half_width)}};
    J cases = J::array();
    for (std::size_t c : in.points[p].cases) cases.push_back(in.cases[c].name);
    points.push_back(
        {{"name", in.points[p].name}, {"title", point_title(in, p)}, {"cases", cases}, {"quantities", q}});
  }
  j["points"] = points;
  J cmp = J::array();
  for (const auto& c : st.comparisons) {
    J d = J::object();
    for (const auto& [key, v] : c.differences) {
      d[key] = {{"difference", v.value},
                {"half_width_95", opt(v.half_width)},
                {"dof", opt(v.dof)},
                {"exceeds_scatter", v.exceeds_scatter()}};
      if (auto r = c.resolved.find(key); r != c.resolved.end()) d[key]["resolved"] = r->second;
    }
    cmp.push_back({{"from", in.points[c.from].name},
                   {"to", in.points[c.to].name},
                   {"axis", in.axes[c.axis].key},
                   {"differences", d}});
  }
  j["comparisons"] = cmp;
  J res = J::array();
  for (const auto& f : st.resolution) {
    J q = J::object();
    for (const auto& s : f.study.quantities)
      q[s.spec.key] = {{"finest_error", opt(s.finest_error)},
                       {"source", s.finest_error_source},
                       {"order", s.error_vs_spacing ? J(s.error_vs_spacing->slope) : J(nullptr)},
                       {"verdict", s.verdict}};
    res.push_back({{"family", f.name}, {"quantities", q}});
  }
  j["resolution"] = res;
  J cases = J::array();
  for (const auto& c : in.cases) {
    J s = J::object();
    if (c.measure)
      for (const auto& [key, v] : c.measure->record.scalars) s[key] = v;
    cases.push_back({{"name", c.name},
                     {"point", in.points[c.point].name},
                     {"status", c.status},
                     {"message", c.message},
                     {"wall_seconds", c.wall_seconds},
                     {"quantities", s}});
  }
  j["cases"] = cases;
  o << j.dump(2) << "\n";
}

void write_study(const fs::path& out, const StudyInputs& in, bool plots) {
  fs::create_directories(out);
  const StudyStatistics st = study_statistics(in);
  const auto figures = plots ? write_study_plots(out / "figures", in, st) : std::vector<fs::path>{};
  auto write = [&](const char* name, auto&& body) {
    std::ofstream f(out / name);
    body(f);
    if (!f) throw std::runtime_error((out / name).string() + ": cannot be written");
  };
  write("study.md", [&](std::ostream& f) { write_study_markdown(f, in, st, figures); });
  write("study.csv", [&](std::ostream& f) { write_study_csv(f, in); });
  write("study.json", [&](std::ostream& f) { write_study_json(f, in, st); });
}

}  // namespace analysis
