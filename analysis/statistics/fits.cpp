#include "analysis/statistics/fits.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace analysis {

std::optional<LineFit> fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return std::nullopt;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= double(n), my /= double(n);
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0.0)) return std::nullopt;
  LineFit f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r2 = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
  f.n = n;
  return f;
}

std::optional<PowerLawFit> fit_cumulative_power_law(const std::vector<double>& values) {
  std::vector<double> v;
  for (double m : values)
    if (m > 0.0 && std::isfinite(m)) v.push_back(m);
  std::sort(v.begin(), v.end(), std::greater<>());
  // For each distinct value m, N(>= m) is the index one past its last occurrence.
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (k + 1 == v.size() || v[k + 1] != v[k]) {
      lx.push_back(std::log(v[k]));
      ly.push_back(std::log(double(k + 1)));
    }
  if (lx.size() < 3) return std::nullopt;
  const auto line = fit_line(lx, ly);
  if (!line) return std::nullopt;
  return PowerLawFit{-line->slope, std::exp(line->intercept), line->r2, line->n, v.back(), v.front()};
}

std::optional<RosinRammlerFit> fit_rosin_rammler(const std::vector<double>& size,
                                                 const std::vector<double>& passing_fraction) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < std::min(size.size(), passing_fraction.size()); ++i) {
    const double d = size[i], F = passing_fraction[i];
    if (!(d > 0.0) || !(F > 0.0) || !(F < 1.0)) continue;
    lx.push_back(std::log(d));
    ly.push_back(std::log(-std::log1p(-F)));
  }
  if (lx.size() < 2) return std::nullopt;
  const auto line = fit_line(lx, ly);
  if (!line || !(line->slope > 0.0)) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(lx.begin(), lx.end());
  return RosinRammlerFit{
      line->slope, std::exp(-line->intercept / line->slope), line->r2, line->n, std::exp(*lo), std::exp(*hi)};
}

}  // namespace analysis
