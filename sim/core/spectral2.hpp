#pragma once
// g applied to the eigenvalues of a symmetric 2x2 matrix, f(S) = sum_a g(l_a) v_a v_a^T, without
// eigenvectors or trigonometry:  f(S) = g(l-) I + (g(l+) - g(l-)) P+,  P+ = (S - l- I) / (l+ - l-).
// Stable for a Lipschitz g: the round-off in P+ (~ eps |S| / (l+ - l-)) is multiplied by
// g(l+) - g(l-), itself of order l+ - l-. The damage policy and the artificial stress use it on
// every particle every step, where a general eigen solver costs several times more.
#include <Eigen/Core>
#include <cmath>

namespace sim {

template <class G>
Eigen::Matrix2d spectral_function_2x2(const Eigen::Matrix2d& s, G&& g) {
  const double mean = 0.5 * (s(0, 0) + s(1, 1)), half = 0.5 * (s(0, 0) - s(1, 1));
  const double r = std::hypot(half, s(0, 1));
  const double lo = mean - r, g_hi = g(mean + r), g_lo = g(lo);
  if (r == 0.0) return g_lo * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d projector = (s - lo * Eigen::Matrix2d::Identity()) / (2.0 * r);
  return g_lo * Eigen::Matrix2d::Identity() + (g_hi - g_lo) * projector;
}

}  // namespace sim
