#pragma once
// Overlaid curves with a legend, e.g. mean damage and KE ratio over time for several runs
// (the paper's Figs. 4 and 6), or a distribution with its fitted form.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace analysis::plot {

struct Series {
  std::string label = {};
  std::vector<double> x = {}, y = {};
  bool dashed = false;   ///< e.g. a fit or a reference value
  bool markers = false;  ///< draw a symbol at each point too
  int colour = -1;       ///< categorical colour index; -1: position in the list
};

/// Where the legend goes: a corner inside the plot area, or below it (kBelow), where it covers no
/// data. kAuto picks the corner with the fewest points, or below the plot when every corner has some
/// (line plots; histograms take the emptiest corner).
enum class LegendPlace { kAuto, kTopRight, kBottomRight, kTopLeft, kBottomLeft, kBelow };

struct AxesStyle {
  std::string title = {}, x_label = {}, y_label = {};
  bool log_x = false, log_y = false;  ///< log axes; non-positive values are dropped
  std::optional<std::pair<double, double>> x_range = {}, y_range = {};  ///< default: data range
  LegendPlace legend = LegendPlace::kAuto;
  int width = 1000, height = 700;
};

void plot_lines(const std::filesystem::path& png, const std::vector<Series>& series, const AxesStyle& style);

}  // namespace analysis::plot
