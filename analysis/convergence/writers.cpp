#include "analysis/convergence/writers.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "analysis/plot/canvas.hpp"
#include "analysis/plot/line_plot.hpp"
#include "analysis/report/format.hpp"

namespace analysis::convergence {
namespace {

namespace fs = std::filesystem;
using format::csv_num;
using format::csv_quote;
using format::num;

std::string reference_text(const QuantityStudy& q) {
  if (q.against_exact) return "exact " + num(q.reference_value);
  return q.spec.kind == QuantityKind::kCurve ? "finest run's curve" : "finest run";
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (auto v : seeds) s += (s.empty() ? "" : " ") + std::to_string(v);
  return s;
}

// Relative error where the reference is non-zero for this quantity, else the absolute error.
bool plots_relative(const QuantityStudy& q) { return q.reference_value && *q.reference_value != 0; }

std::optional<double> plotted(const QuantityStudy& q, const std::optional<double>& v) {
  if (!v) return std::nullopt;
  return plots_relative(q) ? std::optional<double>(*v / std::abs(*q.reference_value)) : v;
}

void write_runs_table(std::ostream& o, const Study& s) {
  o << "| level | spacing (mm) | particles | seeds | wall time per run (s) | steps per run |\n"
       "|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < s.levels.size(); ++k) {
    const auto& l = s.levels[k];
    o << fmt::format("| {} | {} | {:.0f} | {} | {} | {:.0f} |\n", k + 1, num(l.spacing * 1e3), l.particles,
                     seeds_text(l.seeds), num(l.wall_seconds, 3), l.steps);
  }
}

void write_summary_table(std::ostream& o, const Study& s) {
  o << "| quantity | reference | finest value | finest error (estimate) | seed spread at finest | order: "
       "slope of log error vs log dx | order: Richardson, 3 finest | slope of log error vs log wall time | "
       "verdict |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& q : s.quantities) {
    const auto& f = q.levels.back();
    const std::string finest = q.spec.kind == QuantityKind::kCurve ? "(curve)" : num(f.value);
    const std::string err = q.finest_error ? num(q.finest_error) + " (" + q.finest_error_source + ")" : "n/a";
    const std::string fit = q.error_vs_spacing ? fmt::format("{:.2f} ({} points)", q.error_vs_spacing->slope,
                                                             q.error_vs_spacing->points)
                                               : "n/a";
    const std::string rich =
        q.richardson.order ? fmt::format("{:.2f}", *q.richardson.order) : "n/a: " + q.richardson.note;
    const std::string wall =
        q.error_vs_wall_time ? fmt::format("{:.2f}", q.error_vs_wall_time->slope) : "n/a";
    o << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", q.spec.label, reference_text(q),
                     finest, err, num(f.spread), fit, rich, wall, q.verdict);
  }
}

void write_quantity(std::ostream& o, const Study& s, const QuantityStudy& q) {
  o << "\n### " << q.spec.label << " (`" << q.spec.key << "`)\n\n"
    << q.spec.definition << ". Reference: " << reference_text(q) << ".";
  if (q.richardson.extrapolated && q.richardson.order)
    o << " Richardson extrapolation to dx -> 0: " << num(q.richardson.extrapolated) << ".";
  o << "\n\n| spacing (mm) | particles | wall time per run (s) | "
    << (q.spec.kind == QuantityKind::kCurve ? "rms of mean curve" : "value (mean over seeds)")
    << " | seed spread (std dev) | error | relative error |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < s.levels.size(); ++k) {
    const auto& l = s.levels[k];
    const auto& a = q.levels[k];
    if (a.samples == 0) continue;
    const bool is_ref = !q.against_exact && k + 1 == s.levels.size();
    o << fmt::format(
        "| {} | {:.0f} | {} | {} | {} | {} | {} |\n", num(l.spacing * 1e3), l.particles,
        num(l.wall_seconds, 3),
        q.spec.kind == QuantityKind::kCurve ? (is_ref ? num(q.reference_value) : "") : num(a.value),
        num(a.spread), is_ref ? "(reference)" : num(a.error),
        is_ref ? "" : format::percent(a.relative_error));
  }
}

std::ofstream open(const fs::path& p) {
  std::ofstream out(p);
  if (!out)
    throw std::filesystem::filesystem_error("cannot write", p,
                                            std::error_code(errno, std::generic_category()));
  return out;
}

}  // namespace

void write_markdown(std::ostream& o, const Study& s, const StudyInfo& info) {
  o << "# Convergence study: `" << info.scene << "`\n\nWritten by `sphfrac converge`";
  if (!info.version.empty()) o << " (" << info.version << ")";
  o << ".";
  if (!info.command.empty()) o << " Regenerate with:\n\n```sh\n" << info.command << "\n```\n";
  o << "\n";
  if (!info.overrides.empty()) {
    o << "Overrides:";
    for (const auto& v : info.overrides) o << " `" << v << "`";
    o << ".\n";
  }
  if (!info.flaw_mode.empty()) o << "Flaw mode: `" << info.flaw_mode << "`.\n";
  for (const auto& n : info.notes) o << "\n" << n << "\n";
  o << "\n## Runs\n\n";
  write_runs_table(o, s);
  o << "\n## Summary\n\n"
       "Errors are against the exact answer where one is known, else against the finest run (which then has "
       "no error of its own: its error is estimated by Richardson extrapolation from the three finest runs, "
       "p = ln((q1 - q2)/(q2 - q3)) / ln r for a constant ratio r, the general equation otherwise, or, "
       "failing that, by the last change). The slope of log error against log spacing is fitted over the "
       "runs "
       "that have an error; against the finest run it is biased high when the finest run is itself not "
       "converged. Curves are compared by the root mean square of their difference over the common time "
       "range. "
       "The seed spread is the sample standard deviation over seeds at one resolution.\n\n";
  write_summary_table(o, s);
  o << "\n## Per resolution\n";
  for (const auto& q : s.quantities) write_quantity(o, s, q);
  o << "\n## Runs files\n\n";
  for (std::size_t k = 0; k < s.levels.size(); ++k)
    for (const auto& f : s.levels[k].files) o << "- level " << k + 1 << ": `" << f << "`\n";
}

void write_csv(std::ostream& o, const Study& s) {
  o << "quantity,kind,reference,level,spacing_m,particles,wall_seconds,steps,seeds,samples,value,spread,"
       "error,"
       "relative_error\n";
  for (const auto& q : s.quantities)
    for (std::size_t k = 0; k < s.levels.size(); ++k) {
      const auto& l = s.levels[k];
      const auto& a = q.levels[k];
      o << fmt::format("{},{},{},{},{:.10g},{:.10g},{:.6g},{:.10g},{},{},{},{},{},{}\n", q.spec.key,
                       q.spec.kind == QuantityKind::kCurve ? "curve" : "scalar",
                       q.against_exact ? "exact" : "finest", k + 1, l.spacing, l.particles, l.wall_seconds,
                       l.steps, csv_quote(seeds_text(l.seeds)), a.samples, csv_num(a.value),
                       csv_num(a.spread), csv_num(a.error), csv_num(a.relative_error));
    }
}

void write_order_csv(std::ostream& o, const Study& s) {
  o << "quantity,reference,reference_value,order_fit_spacing,fit_points,slope_wall_time,richardson_order,"
       "richardson_extrapolated,richardson_note,finest_error,finest_error_source,finest_spread,verdict\n";
  for (const auto& q : s.quantities) {
    const auto fit = q.error_vs_spacing;
    o << fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", q.spec.key, q.against_exact ? "exact" : "finest",
        csv_num(q.reference_value), csv_num(fit ? std::optional(fit->slope) : std::nullopt),
        fit ? fit->points : 0,
        csv_num(q.error_vs_wall_time ? std::optional(q.error_vs_wall_time->slope) : std::nullopt),
        csv_num(q.richardson.order), csv_num(q.richardson.extrapolated), csv_quote(q.richardson.note),
        csv_num(q.finest_error), q.finest_error_source, csv_num(q.levels.back().spread),
        csv_quote(q.verdict));
  }
}

std::vector<fs::path> write_plots(const fs::path& dir, const Study& s) {
  std::vector<plot::Series> by_dx, by_time;
  int colour = 0;
  for (const auto& q : s.quantities) {
    plot::Series e, et, sp, spt;
    const std::string suffix = plots_relative(q) ? "" : " (abs)";
    e.label = q.spec.key + suffix;
    e.markers = true;
    sp.label = q.spec.key + " seed spread" + suffix;
    sp.dashed = sp.markers = true;
    for (std::size_t k = 0; k < s.levels.size(); ++k) {
      if (auto v = plotted(q, q.levels[k].error)) {
        e.x.push_back(s.levels[k].spacing);
        et.x.push_back(s.levels[k].wall_seconds);
        e.y.push_back(*v);
      }
      if (auto v = plotted(q, q.levels[k].spread); v && *v > 0) {
        sp.x.push_back(s.levels[k].spacing);
        spt.x.push_back(s.levels[k].wall_seconds);
        sp.y.push_back(*v);
      }
    }
    if (e.y.empty()) continue;
    e.colour = sp.colour = plot::series_colour(colour++);
    et.label = e.label, et.markers = true, et.colour = e.colour, et.y = e.y;
    spt.label = sp.label, spt.dashed = spt.markers = true, spt.colour = sp.colour, spt.y = sp.y;
    by_dx.push_back(e);
    by_time.push_back(et);
    if (!sp.y.empty()) {
      by_dx.push_back(sp);
      by_time.push_back(spt);
    }
  }
  if (by_dx.empty()) return {};
  plot::AxesStyle st;
  st.log_x = st.log_y = true;
  st.y_label = "error (relative; abs where the reference is 0)";
  st.title = "Error against spacing";
  st.x_label = "particle spacing dx (m)";
  const fs::path a = dir / "error_vs_spacing.png", b = dir / "error_vs_wall_time.png";
  plot::plot_lines(a, by_dx, st);
  st.title = "Error against run time";
  st.x_label = "wall time per run (s)";
  plot::plot_lines(b, by_time, st);
  return {a, b};
}

void write_study(const fs::path& dir, const Study& s, const StudyInfo& info, bool plots) {
  fs::create_directories(dir);
  {
    auto f = open(dir / "convergence.csv");
    write_csv(f, s);
  }
  {
    auto f = open(dir / "convergence_order.csv");
    write_order_csv(f, s);
  }
  std::vector<fs::path> pngs;
  if (plots) pngs = write_plots(dir, s);
  auto f = open(dir / "convergence.md");
  write_markdown(f, s, info);
  if (!pngs.empty()) {
    f << "\n## Plots\n\n";
    for (const auto& p : pngs) f << "![" << p.stem().string() << "](" << p.filename().string() << ")\n";
  }
}

}  // namespace analysis::convergence
