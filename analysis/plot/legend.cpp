#include "analysis/plot/legend.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "analysis/plot/canvas.hpp"

namespace analysis::plot {
namespace {

// Page fractions: the height of one legend line, and the room under the x axis for its numbers and
// label.
constexpr double kLegendLine = 0.06;
constexpr double kAxisLabelSpace = 0.115;

// Labels at 1, 2, 5 x 10^k inside [lo, hi] (log10 units) along side "b" or "lv" of the viewport;
// every integer mantissa under 0.7 decades, decades only over 2.5. With fewer than two labels in
// range (e.g. 1.1 to 1.9 mm) the two ends are labelled instead, so every log axis reads.
void log_labels(plstream& pls, double lo, double hi, const char* side) {
  std::vector<double> mantissas{1.0};
  if (hi - lo < 0.7)
    mantissas = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  else if (hi - lo < 2.5)
    mantissas = {1, 2, 5};
  std::vector<std::pair<double, std::string>> labels;  // position in log10 units, text
  for (int k = int(std::floor(lo)); k <= int(std::ceil(hi)); ++k)
    for (double m : mantissas) {
      const double v = std::log10(m) + k;
      if (v < lo - 1e-9 || v > hi + 1e-9) continue;
      labels.emplace_back(v, fmt::format("{:g}", m * std::pow(10.0, k)));
    }
  if (labels.size() < 2) {
    labels.clear();
    for (double v : {lo, hi}) labels.emplace_back(v, fmt::format("{:.2g}", std::pow(10.0, v)));
  }
  for (const auto& [v, text] : labels) {
    const double at = (v - lo) / (hi - lo);
    if (side[0] == 'b')
      pls.mtex("b", 1.6, at, 0.5, text.c_str());
    else
      pls.mtex("lv", 0.6, at, 1.0, text.c_str());
  }
}

}  // namespace

void draw_legend(plstream& pls, const std::vector<LegendEntry>& entries, LegendPlace place) {
  if (entries.empty()) return;
  const int n = int(entries.size());
  std::vector<PLINT> opt(n), colours(n), styles(n), patterns(n, 0), text_colours(n, kInk), numbers(n, 1);
  std::vector<PLFLT> widths(n, 2.5), box_scales(n, 0.8), box_widths(n, 1.0), symbol_scales(n, 1.0);
  std::vector<const char*> text(n), symbols(n, "●");  // filled circle (UTF-8)
  for (int k = 0; k < n; ++k) {
    const auto& e = entries[k];
    opt[k] = e.box ? PL_LEGEND_COLOR_BOX : (PL_LEGEND_LINE | (e.marker ? PL_LEGEND_SYMBOL : 0));
    colours[k] = e.colour;
    styles[k] = e.dashed ? 2 : 1;
    text[k] = e.text.c_str();
  }
  const bool right = place == LegendPlace::kTopRight || place == LegendPlace::kBottomRight;
  const bool top = place == LegendPlace::kTopRight || place == LegendPlace::kTopLeft;
  const bool below = place == LegendPlace::kBelow;
  const PLINT position = below ? PL_POSITION_BOTTOM | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT
                               : (right ? PL_POSITION_RIGHT : PL_POSITION_LEFT) |
                                     (top ? PL_POSITION_TOP : PL_POSITION_BOTTOM) | PL_POSITION_INSIDE |
                                     PL_POSITION_VIEWPORT;
  PLFLT w = 0, h = 0;
  pls.col0(kInk);
  // Below: under the x-axis numbers and label (kAxisLabelSpace of the page; PLplot's offset is in
  // units of the viewport's height).
  PLFLT vx0 = 0, vx1 = 1, vy0 = 0, vy1 = 1;
  pls.gvpd(vx0, vx1, vy0, vy1);
  const double y_offset = below ? kAxisLabelSpace / std::max(0.1, double(vy1 - vy0)) : 0.02;
  pls.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position, below ? 0.0 : 0.02, y_offset,
             0.08, 0, kInk, 1, 0, 0, n, opt.data(), 0.8, 0.9, 2.0, 0.0, text_colours.data(), text.data(),
             colours.data(), patterns.data(), box_scales.data(), box_widths.data(), colours.data(),
             styles.data(), widths.data(), colours.data(), symbol_scales.data(), numbers.data(),
             symbols.data());
  pls.lsty(1);
}

LegendPlace emptiest_corner(const std::vector<std::vector<PLFLT>>& xs,
                            const std::vector<std::vector<PLFLT>>& ys, double x0, double x1, double y0,
                            double y1, std::size_t entries, bool or_below, std::size_t longest) {
  // The legend box in window fractions: a line sample and about 0.0105 of the width a character
  // (the default font on a 1000-pixel page).
  const double w = std::clamp(0.13 + 0.0105 * double(longest), 0.45, 1.0);
  const double h = std::min(0.9, 0.06 + 0.075 * double(entries));
  const LegendPlace corners[] = {LegendPlace::kTopRight, LegendPlace::kTopLeft, LegendPlace::kBottomRight,
                                 LegendPlace::kBottomLeft};
  LegendPlace best = LegendPlace::kTopRight;
  std::size_t fewest = SIZE_MAX;
  for (LegendPlace c : corners) {
    const bool right = c == LegendPlace::kTopRight || c == LegendPlace::kBottomRight;
    const bool top = c == LegendPlace::kTopRight || c == LegendPlace::kTopLeft;
    std::size_t n = 0;
    for (std::size_t k = 0; k < xs.size(); ++k)
      for (std::size_t i = 0; i < xs[k].size(); ++i) {
        const double u = (xs[k][i] - x0) / (x1 - x0), v = (ys[k][i] - y0) / (y1 - y0);
        n += (right ? u > 1 - w : u < w) && (top ? v > 1 - h : v < h);
      }
    if (n < fewest) fewest = n, best = c;
  }
  return or_below && fewest > 0 ? LegendPlace::kBelow : best;
}

void draw_axes(plstream& pls, double x0, double x1, double y0, double y1, const AxesStyle& s,
               std::size_t legend_below) {
  pls.adv(0);
  pls.vpor(0.11, 0.95, 0.12 + (legend_below ? kLegendLine * double(legend_below) + kAxisLabelSpace : 0.0),
           0.91);
  pls.wind(x0, x1, y0, y1);
  pls.col0(kInk);
  pls.width(1.0);
  // PLplot labels log axes at decades only, unreadable over one decade: label 1-2-5 by hand.
  const std::string xo = s.log_x ? "bcstgl" : "bcnstg", yo = s.log_y ? "bcstgvl" : "bcnstgv";
  pls.lsty(1);
  pls.box(xo.c_str(), 0.0, 0, yo.c_str(), 0.0, 0);
  if (s.log_x) log_labels(pls, x0, x1, "b");
  if (s.log_y) log_labels(pls, y0, y1, "lv");
  pls.lab(s.x_label.c_str(), s.y_label.c_str(), s.title.c_str());
}

void pad_range(double& lo, double& hi, bool pad_low) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (hi <= lo) {
    const double d = lo != 0.0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= d, hi += d;
  }
  const double d = 0.04 * (hi - lo);
  if (pad_low) lo -= d;
  hi += d;
}

}  // namespace analysis::plot
