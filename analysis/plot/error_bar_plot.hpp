#pragma once
// Points with vertical error bars joined by lines, e.g. a study quantity's mean over seeds with its
// 95 % interval against a numeric axis (tilt, aspect ratio). Linear axes.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/plot/line_plot.hpp"

namespace analysis::plot {

struct ErrorBarSeries {
  std::string label = {};
  std::vector<double> x = {}, y = {};
  std::vector<double> low = {}, high = {};  ///< bar ends; equal to y where there is no interval
};

void plot_error_bars(const std::filesystem::path& png, const std::vector<ErrorBarSeries>& series,
                     const AxesStyle& style);

}  // namespace analysis::plot
