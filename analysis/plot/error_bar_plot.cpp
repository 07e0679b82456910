#include "analysis/plot/error_bar_plot.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/plot/canvas.hpp"
#include "analysis/plot/legend.hpp"

namespace analysis::plot {

void plot_error_bars(const std::filesystem::path& png, const std::vector<ErrorBarSeries>& series,
                     const AxesStyle& style) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  std::vector<std::vector<PLFLT>> xs(series.size()), ys(series.size()), lo(series.size()), hi(series.size());
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size() && i < s.low.size() && i < s.high.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xs[k].push_back(s.x[i]), ys[k].push_back(s.y[i]);
      lo[k].push_back(std::isfinite(s.low[i]) ? s.low[i] : s.y[i]);
      hi[k].push_back(std::isfinite(s.high[i]) ? s.high[i] : s.y[i]);
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, lo[k].back()), y1 = std::max(y1, hi[k].back());
    }
  }
  pad_range(x0, x1), pad_range(y0, y1);
  if (style.x_range) std::tie(x0, x1) = *style.x_range;
  if (style.y_range) std::tie(y0, y1) = *style.y_range;
  std::vector<LegendEntry> legend;
  for (std::size_t k = 0; k < series.size(); ++k)
    if (!series[k].label.empty())
      legend.push_back({series[k].label, series_colour(int(k)), false, false, true});
  const bool below = !legend.empty() && legend.size() > 1;
  auto pls = open_png(png, style.width, style.height);
  draw_axes(*pls, x0, x1, y0, y1, style, below ? legend.size() : 0);
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (xs[k].empty()) continue;
    pls->col0(series_colour(int(k)));
    pls->lsty(1);
    pls->width(2.0);
    if (xs[k].size() > 1) pls->line(int(xs[k].size()), xs[k].data(), ys[k].data());
    pls->erry(int(xs[k].size()), xs[k].data(), lo[k].data(), hi[k].data());
    pls->string(int(xs[k].size()), xs[k].data(), ys[k].data(), "●");
  }
  pls->width(1.0);
  if (below) draw_legend(*pls, legend, LegendPlace::kBelow);
}

}  // namespace analysis::plot
