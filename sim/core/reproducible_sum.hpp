#pragma once
// A sum of doubles whose bits do not depend on the order of the additions or on how the values are
// split between threads and processes: two-fold pre-rounding (the extraction of Rump, Ogita and
// Oishi, as in Demmel and Nguyen's reproducible summation). From the global largest |x| and count,
// two fixed power-of-two grids are chosen; each x is split exactly into its part on the first grid,
// its part on the second, and a remainder below both that is dropped. The parts' sums are exact in
// any order (every partial sum is a multiple of its grid and below 2^53 of them), so the total,
// T1 + T2 rounded once, is the same everywhere; it is Sum x to about 2^-50 of n max|x|.
// An exact long accumulator (Kulisch) cost 40 instructions a value here, 5 % of a paper disc
// step for the time series; this costs about 9 flops a value, and vectorises.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "sim/core/reduction.hpp"

namespace sim {

/// Sum over i < n of x[i * stride] on this process, and over all processes through `r` (collective:
/// four reductions).
inline double reproducible_sum(const double* x, std::size_t n, std::size_t stride = 1,
                               const Reduction& r = Reduction::alone()) {
  auto value = [&](std::size_t i) { return x[i * stride]; };
  double m = 0;
  bool not_finite = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::abs(value(i));
    m = std::max(m, a);
    not_finite |= !std::isfinite(a);
  }
  m = r.max(not_finite ? std::numeric_limits<double>::infinity() : m);
  const double count = r.sum(static_cast<double>(n));
  if (m == 0) return 0.0;
  int em = 0, en = 0;
  std::frexp(m, &em);      // m < 2^em
  std::frexp(count, &en);  // count < 2^en
  // Grid 1: multiples of u1 = s1 2^-53, s1 = 2^(em + en + 1), so n (max|x| + u1) < s1 / 2.
  const double s1 = std::ldexp(1.0, em + en + 1);
  if (!std::isfinite(m) || !std::isfinite(s1)) {  // inf, NaN or near overflow: a plain sum says so
    double plain = 0;
    for (std::size_t i = 0; i < n; ++i) plain += value(i);
    return r.sum(plain);
  }
  // Grid 2 for the remainders (|x - q1| <= u1): the same rule with max u1.
  const double s2 = std::ldexp(s1, en + 1 - 53);
  double t1 = 0, t2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = value(i);
    const double q1 = (s1 + x) - s1;  // x on grid 1 (exact: the rounding of s1 + x)
    const double rest = x - q1;       // exact
    const double q2 = (s2 + rest) - s2;
    t1 += q1;  // exact in any order
    t2 += q2;
  }
  return r.sum(t1) + r.sum(t2);  // exact sums of exact parts; one rounding
}
inline double reproducible_sum(const std::vector<double>& x, const Reduction& r = Reduction::alone()) {
  return reproducible_sum(x.data(), x.size(), 1, r);
}

}  // namespace sim
