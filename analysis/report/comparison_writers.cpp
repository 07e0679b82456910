#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "analysis/plot/canvas.hpp"
#include "analysis/plot/line_plot.hpp"
#include "analysis/report/comparison.hpp"
#include "analysis/report/format.hpp"

namespace analysis {
namespace {

namespace fs = std::filesystem;

const char* unit_name(Unit u) {
  switch (u) {
    case Unit::kFraction:
      return "fraction";
    case Unit::kMilliseconds:
      return "s";
    case Unit::kSpeed:
      return "m/s";
    case Unit::kCount:
      return "count";
    default:
      return "";
  }
}

std::ofstream open(const fs::path& p) {
  std::ofstream out(p);
  if (!out)
    throw std::filesystem::filesystem_error("cannot write", p,
                                            std::error_code(errno, std::generic_category()));
  return out;
}

void write_md(std::ostream& o, const std::vector<ComparedRun>& runs, const std::vector<ComparisonRow>& rows,
              const std::vector<std::string>& plots) {
  o << "# Per-shape comparison\n\nWritten by `sphfrac compare`. Runs:\n\n";
  for (const auto& r : runs) {
    const auto& p = r.result.provenance;
    o << "- **" << r.name << "**: `" << p.input << "`, " << p.selection
      << " (t = " << format::num(r.result.time * 1e3) << " ms), " << r.result.particle_count << " particles";
    if (!p.version.empty()) o << ", " << p.version;
    if (p.seed) o << ", seed " << *p.seed;
    if (!p.flaw_mode.empty()) o << ", flaw mode " << p.flaw_mode;
    o << "; debris at damage >= " << format::num(r.result.labels.damage_threshold) << ", link "
      << format::num(r.result.labels.link_length * 1e3)
      << " mm, fragments of >= " << r.result.options.min_fragment_particles << " particles; "
      << (r.paper
              ? "the paper's " + r.paper->name + " (its scene says paper_case = \"" + r.paper->name + "\")"
              : std::string("no paper case (its scene names none)"))
      << "; crack rows at " << (r.cracks ? r.cracks_when : std::string("no snapshot"));
    if (!p.run_end.empty()) o << "; " << (p.run_unfinished ? "**unfinished**: " : "the run ") << p.run_end;
    o << "\n";
  }
  o << "\n| quantity |";
  std::string rule = "|---|";
  std::vector<bool> paper_col(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    paper_col[k] = runs[k].paper.has_value();
    o << " " << runs[k].name << " |" << (paper_col[k] ? " paper |" : "");
    rule += paper_col[k] ? "---|---|" : "---|";
  }
  o << "\n" << rule << "\n";
  for (const auto& row : rows) {
    o << "| " << row.label << " |";
    for (std::size_t k = 0; k < runs.size(); ++k) {
      o << " " << show_value(row.ours[k], row.unit) << " |";
      if (paper_col[k]) o << " " << (row.paper[k] ? show_value(row.paper[k], row.unit) : "") << " |";
    }
    o << "\n";
  }
  o << "\nn/a: the input lacks what the quantity needs (e.g. no time series, no snapshot before impact).\n\n";
  o << "## Definitions\n\n";
  for (const auto& row : rows)
    o << "- **" << row.label << "** (`" << row.key << "`): " << row.definition << ".\n";
  o << "\nThe paper's energy figures do not agree with one another under one definition (its 62 % KE lost "
       "and "
       "restitution 0.79 for the disc cannot both hold for the mass-weighted mean speed); each of ours is "
       "computed under the definition stated above, without forcing agreement.\n\n";
  bool any = false;
  for (const auto& r : runs)
    if (const auto c = r.paper) {
      if (!any)
        o << "## What the paper observed\n\n| case | fracture planes | fragment motion | debris | our "
             "direction index |\n|---|---|---|---|---|\n";
      any = true;
      o << "| " << r.name << " | " << c->fracture_planes << " | " << c->fragment_motion << " | " << c->debris
        << " | " << format::num(r.result.rock.direction_index, 3) << " |\n";
    }
  if (any) o << "\n";
  if (!plots.empty()) o << "## Curves\n\n";
  for (const auto& p : plots) o << "![" << p << "](" << p << ")\n\n";
}

void write_csv(std::ostream& o, const std::vector<ComparedRun>& runs,
               const std::vector<ComparisonRow>& rows) {
  o << "run,paper_case,quantity,unit,value,paper_value\n";
  const auto num = [](const std::optional<double>& v) {
    return v ? fmt::format("{:.10g}", *v) : std::string();
  };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto c = runs[k].paper;
    for (const auto& row : rows)
      o << runs[k].name << "," << (c ? c->name : "") << "," << row.key << "," << unit_name(row.unit) << ","
        << num(row.ours[k]) << "," << num(row.paper[k]) << "\n";
  }
}

// One curve per run over time since contact (ms); the paper's value as a dashed level in the
// run's colour where the paper gives one.
std::string curves(const fs::path& dir, const std::string& file, const std::vector<ComparedRun>& runs,
                   const std::function<const std::vector<double>*(const AnalysisResult&)>& y,
                   const std::function<std::optional<double>(const PaperCase&)>& paper_level,
                   const std::string& paper_label, const plot::AxesStyle& style) {
  std::vector<plot::Series> series;
  std::vector<std::string> paper_drawn;  // one paper level per paper case, however many runs share it
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k].result;
    const auto* ys = y(r);
    if (!r.history || !ys || ys->empty()) continue;
    plot::Series s{runs[k].name};
    for (double t : r.history->time) s.x.push_back(t * 1e3);
    s.y = *ys;
    s.colour = plot::series_colour(int(k));
    series.push_back(s);
    const auto c = runs[k].paper;
    if (c && paper_level(*c) && !s.x.empty() &&
        std::find(paper_drawn.begin(), paper_drawn.end(), c->name) == paper_drawn.end()) {
      paper_drawn.push_back(c->name);
      series.push_back({c->name + " (paper: " + paper_label + ")",
                        {s.x.front(), s.x.back()},
                        {*paper_level(*c), *paper_level(*c)},
                        true,
                        false,
                        s.colour});
    }
  }
  if (series.empty()) return {};
  plot::plot_lines(dir / file, series, style);
  return file;
}

}  // namespace

std::string show_value(const std::optional<double>& v, Unit u) {
  if (!v) return "n/a";
  switch (u) {
    case Unit::kFraction:
      return format::percent(v);
    case Unit::kMilliseconds:
      return format::num(*v * 1e3, 3) + " ms";
    case Unit::kSpeed:
      return format::num(*v, 3) + " m/s";
    case Unit::kCount:
      return fmt::format("{:.0f}", *v);
    default:
      return format::num(*v, 3);
  }
}

void write_comparison(const std::vector<ComparedRun>& runs, const fs::path& dir, bool plots) {
  fs::create_directories(dir);
  const auto rows = comparison_rows(runs);
  std::vector<std::string> files;
  if (plots) {
    plot::AxesStyle damage{"Mean damage over time (cf. the paper's Fig. 4)", "time since contact (ms)",
                           "mean damage"};
    damage.y_range = {{0.0, 1.0}};
    files.push_back(curves(
        dir, "mean_damage.png", runs,
        [](const AnalysisResult& r) { return r.history ? &r.history->mean_damage : nullptr; },
        [](const PaperCase& c) { return std::optional(c.final_mean_damage); }, "final", damage));
    plot::AxesStyle ke{"Kinetic energy over time (cf. the paper's Fig. 6)", "time since contact (ms)",
                       "kinetic energy / initial"};
    ke.y_range = {{0.0, 1.05}};
    files.push_back(curves(
        dir, "kinetic_energy_ratio.png", runs,
        [](const AnalysisResult& r) { return r.energy ? &r.energy->kinetic_ratio : nullptr; },
        [](const PaperCase& c) { return std::optional(c.min_kinetic_ratio); }, "minimum", ke));
    std::erase(files, std::string());
  }
  auto md = open(dir / "comparison.md");
  write_md(md, runs, rows, files);
  auto csv = open(dir / "comparison.csv");
  write_csv(csv, runs, rows);
}

}  // namespace analysis
