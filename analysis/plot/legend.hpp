#pragma once
// Shared legend and axes helpers of the line and histogram plots (internal to analysis/plot).
#include <plplot/plstream.h>

#include <string>
#include <vector>

#include "analysis/plot/line_plot.hpp"

namespace analysis::plot {

struct LegendEntry {
  std::string text;
  int colour = 1;
  bool box = false;  ///< colour box (histograms) instead of a line sample
  bool dashed = false;
  bool marker = false;
};

/// Legend inside the plot area, in the given corner.
void draw_legend(plstream& pls, const std::vector<LegendEntry>& entries, LegendPlace place);

/// The corner of the window [x0,x1]x[y0,y1] holding the fewest of the points (xs[k][i], ys[k][i]),
/// judged over a box the size of a legend with `entries` lines of at most `longest` characters;
/// with `or_below`, kBelow when every corner holds some.
LegendPlace emptiest_corner(const std::vector<std::vector<PLFLT>>& xs,
                            const std::vector<std::vector<PLFLT>>& ys, double x0, double x1, double y0,
                            double y1, std::size_t entries, bool or_below = false, std::size_t longest = 0);

/// Sets the viewport and window for data ranges already in plot coordinates (log10 where the
/// style asks for a log axis), draws the box and the labels. `legend_below` lines of legend are
/// kept free under the x axis (LegendPlace::kBelow).
void draw_axes(plstream& pls, double x0, double x1, double y0, double y1, const AxesStyle& style,
               std::size_t legend_below = 0);

/// [lo, hi] widened when empty and padded by 4 % on each side.
void pad_range(double& lo, double& hi, bool pad_low = true);

}  // namespace analysis::plot
