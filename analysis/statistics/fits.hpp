#pragma once
// Least-squares fits of fragment size distributions, on the cumulative distribution (binning-free).
#include <optional>
#include <vector>

namespace analysis {

struct LineFit {
  double slope = 0.0, intercept = 0.0;
  double r2 = 0.0;    ///< coefficient of determination of the linearised fit
  std::size_t n = 0;  ///< points used
};

/// Ordinary least squares y = slope x + intercept. Needs two distinct x values.
std::optional<LineFit> fit_line(const std::vector<double>& x, const std::vector<double>& y);

/// N(>= m) = prefactor * m^-exponent, fitted as log N against log m over the distinct values.
struct PowerLawFit {
  double exponent = 0.0, prefactor = 0.0, r2 = 0.0;
  std::size_t n = 0;                ///< distinct values fitted
  double x_min = 0.0, x_max = 0.0;  ///< range of the values fitted: draw the fit over it only
};
/// Cumulative number distribution of positive `values`; needs at least three distinct values.
std::optional<PowerLawFit> fit_cumulative_power_law(const std::vector<double>& values);

/// Rosin-Rammler (Weibull) passing fraction F(d) = 1 - exp(-(d / scale)^shape), fitted as
/// ln(-ln(1 - F)) against ln d. Points with F outside (0, 1) or d <= 0 are skipped.
struct RosinRammlerFit {
  double shape = 0.0, scale = 0.0, r2 = 0.0;
  std::size_t n = 0;                ///< points fitted
  double x_min = 0.0, x_max = 0.0;  ///< range of the sizes fitted: draw the fit over it only
};
std::optional<RosinRammlerFit> fit_rosin_rammler(const std::vector<double>& size,
                                                 const std::vector<double>& passing_fraction);

}  // namespace analysis
