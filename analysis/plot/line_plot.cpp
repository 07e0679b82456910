#include "analysis/plot/line_plot.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/plot/canvas.hpp"
#include "analysis/plot/legend.hpp"

namespace analysis::plot {
namespace {

// Points in plot coordinates: log10 on log axes, dropping what a log axis cannot show.
void transform(const Series& s, const AxesStyle& st, std::vector<PLFLT>& x, std::vector<PLFLT>& y) {
  x.clear(), y.clear();
  for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
    double a = s.x[i], b = s.y[i];
    if (!std::isfinite(a) || !std::isfinite(b) || (st.log_x && a <= 0) || (st.log_y && b <= 0)) continue;
    x.push_back(st.log_x ? std::log10(a) : a);
    y.push_back(st.log_y ? std::log10(b) : b);
  }
}

std::pair<double, double> axis_range(const std::optional<std::pair<double, double>>& given, bool log,
                                     double lo, double hi) {
  if (given) return log ? std::pair{std::log10(given->first), std::log10(given->second)} : *given;
  pad_range(lo, hi);
  return {lo, hi};
}

}  // namespace

void plot_lines(const std::filesystem::path& png, const std::vector<Series>& series, const AxesStyle& style) {
  std::vector<std::vector<PLFLT>> xs(series.size()), ys(series.size());
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (std::size_t k = 0; k < series.size(); ++k) {
    transform(series[k], style, xs[k], ys[k]);
    for (std::size_t i = 0; i < xs[k].size(); ++i) {
      x0 = std::min(x0, xs[k][i]), x1 = std::max(x1, xs[k][i]);
      y0 = std::min(y0, ys[k][i]), y1 = std::max(y1, ys[k][i]);
    }
  }
  const auto [wx0, wx1] = axis_range(style.x_range, style.log_x, x0, x1);
  const auto [wy0, wy1] = axis_range(style.y_range, style.log_y, y0, y1);
  std::vector<LegendEntry> legend;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int colour = series[k].colour >= 0 ? series[k].colour : series_colour(int(k));
    if (!series[k].label.empty())
      legend.push_back({series[k].label, colour, false, series[k].dashed, series[k].markers});
  }
  std::size_t longest = 0;
  for (const auto& e : legend) longest = std::max(longest, e.text.size());
  // Dense copies of the curves so a legend does not hide a line between two far-apart points.
  std::vector<std::vector<PLFLT>> dx(xs.size()), dy(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k)
    for (std::size_t i = 0; i + 1 < xs[k].size(); ++i)
      for (int j = 0; j < 20; ++j) {
        dx[k].push_back(xs[k][i] + (xs[k][i + 1] - xs[k][i]) * j / 20.0);
        dy[k].push_back(ys[k][i] + (ys[k][i + 1] - ys[k][i]) * j / 20.0);
      }
  const LegendPlace place = style.legend != LegendPlace::kAuto
                                ? style.legend
                                : emptiest_corner(dx, dy, wx0, wx1, wy0, wy1, legend.size(), true, longest);
  auto pls = open_png(png, style.width, style.height);
  draw_axes(*pls, wx0, wx1, wy0, wy1, style, place == LegendPlace::kBelow ? legend.size() : 0);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int colour = series[k].colour >= 0 ? series[k].colour : series_colour(int(k));
    pls->col0(colour);
    pls->lsty(series[k].dashed ? 2 : 1);
    pls->width(2.5);
    if (xs[k].size() > 1) pls->line(int(xs[k].size()), xs[k].data(), ys[k].data());
    if (series[k].markers && !xs[k].empty()) pls->string(int(xs[k].size()), xs[k].data(), ys[k].data(), "●");
  }
  pls->width(1.0);
  draw_legend(*pls, legend, place);
}

}  // namespace analysis::plot
