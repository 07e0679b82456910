// The study's figures: each quantity against each numeric axis with its seed interval as error
// bars (one line per value of the other axes), and the counted fragments' cumulative mass against
// size and against speed, one curve per point, pooled over its seeds.
#include <algorithm>
#include <map>

#include "analysis/plot/error_bar_plot.hpp"
#include "analysis/plot/line_plot.hpp"
#include "analysis/report/study_report.hpp"

namespace analysis {
namespace {

namespace fs = std::filesystem;

bool numeric(const StudyAxisInfo& a) {
  return !a.seed && a.values.size() > 1 &&
         std::all_of(a.numbers.begin(), a.numbers.end(), [](const auto& v) { return v.has_value(); });
}

// The point's values of every non-seed axis but `skip`, as a legend label.
std::string others(const StudyInputs& in, std::size_t p, std::size_t skip) {
  std::string s;
  for (std::size_t a = 0; a < in.axes.size(); ++a)
    if (a != skip && !in.axes[a].seed &&
        (in.axes[a].group.empty() || in.axes[a].group != in.axes[skip].group))
      s +=
          (s.empty() ? "" : ", ") + in.axes[a].label + " = " + shown_value(in.axes[a], in.points[p].index[a]);
  return s;
}

std::vector<fs::path> against_axis(const fs::path& dir, const StudyInputs& in, const StudyStatistics& st,
                                   std::size_t axis) {
  std::vector<fs::path> files;
  const auto& ax = in.axes[axis];
  for (const auto& q : study_quantities()) {
    std::map<std::string, plot::ErrorBarSeries> lines;  // by the other axes' values
    std::vector<std::string> order;
    for (std::size_t p = 0; p < in.points.size(); ++p) {
      const auto it = st.points[p].find(q.key);
      if (it == st.points[p].end()) continue;
      const std::string label = others(in, p, axis);
      if (!lines.count(label)) order.push_back(label);
      auto& s = lines[label];
      s.label = label;
      const auto& m = it->second;
      s.x.push_back(*ax.numbers[in.points[p].index[axis]]);
      s.y.push_back(m.mean);
      s.low.push_back(m.mean - m.half_width.value_or(0));
      s.high.push_back(m.mean + m.half_width.value_or(0));
    }
    if (lines.empty()) continue;
    std::vector<plot::ErrorBarSeries> series;
    for (const auto& l : order) series.push_back(lines[l]);
    const fs::path png = dir / (q.key + "_vs_" + ax.label + ".png");
    plot::plot_error_bars(png, series, {q.label + " (mean over seeds, 95 % interval)", ax.label, q.label});
    files.push_back(png);
  }
  return files;
}

// Mass fraction of the rock in counted fragments up to x, pooled over the point's seeds.
plot::Series pooled(const StudyInputs& in, std::size_t p, bool by_speed, const std::string& label) {
  std::vector<std::pair<double, double>> pts;
  int runs = 0;
  for (std::size_t c : in.points[p].cases) {
    if (!in.cases[c].measure) continue;
    ++runs;
    for (const auto& f : in.cases[c].measure->fragments)
      pts.push_back({by_speed ? f.speed : f.size, f.mass_fraction});
  }
  std::sort(pts.begin(), pts.end());
  plot::Series s;
  s.label = label;
  double sum = 0;
  for (const auto& [x, w] : pts) {
    sum += w / runs;
    s.x.push_back(x);
    s.y.push_back(sum);
  }
  return s;
}

}  // namespace

std::vector<fs::path> write_study_plots(const fs::path& dir, const StudyInputs& in,
                                        const StudyStatistics& st) {
  fs::create_directories(dir);
  std::vector<fs::path> files;
  for (std::size_t a = 0; a < in.axes.size(); ++a)
    if (numeric(in.axes[a])) {
      if (!names_points(in, a)) continue;  // zipped axes move together: the first of a group only
      for (auto& f : against_axis(dir, in, st, a)) files.push_back(std::move(f));
    }
  std::vector<plot::Series> sizes, speeds;
  for (std::size_t p = 0; p < in.points.size(); ++p) {
    auto s = pooled(in, p, false, point_title(in, p));
    if (s.x.size() > 1) sizes.push_back(std::move(s));
    auto v = pooled(in, p, true, point_title(in, p));
    if (v.x.size() > 1) speeds.push_back(std::move(v));
  }
  if (!sizes.empty()) {
    plot::AxesStyle st{"counted fragments by size (mass fraction of the rock, mean over seeds)",
                       "equivalent diameter (m)", "mass fraction, size <= d"};
    st.log_x = true;
    plot::plot_lines(dir / "cumulative_mass.png", sizes, st);
    files.push_back(dir / "cumulative_mass.png");
  }
  if (!speeds.empty()) {
    plot::plot_lines(dir / "fragment_speeds.png", speeds,
                     {"counted fragments by speed (mass fraction of the rock, mean over seeds)",
                      "fragment speed (m/s)", "mass fraction, speed <= v"});
    files.push_back(dir / "fragment_speeds.png");
  }
  return files;
}

}  // namespace analysis
