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
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "sim/core/reduction.hpp"
#include "sim/core/types.hpp"

namespace sim {

/// The sums over i < n of x[i * K + k], k < K (K series stored interleaved), on this process, and
/// over all processes through `r`. Collective: every process makes the same calls (one count, then
/// one maximum and one or two sums a series, all decided by global values), so it is called by one
/// thread, outside any parallel region. Its two passes over the values each read all K series at
/// once, on the threads when n is large (the parts' sums are exact, so any split gives the same
/// bits).
template <std::size_t K>
std::array<double, K> reproducible_sums(const double* x, std::size_t n,
                                        const Reduction& r = Reduction::alone()) {
  double m[K] = {};  // max |x| of each series, then over all processes
  bool not_finite[K] = {};
#pragma omp parallel for schedule(static) reduction(max      \
                                                    : m[:K]) \
    reduction(||                                             \
              : not_finite[:K]) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < K; ++k) {
      const double a = std::abs(x[i * K + k]);
      m[k] = std::max(m[k], a);
      not_finite[k] = not_finite[k] || !(a <= std::numeric_limits<double>::max());  // inf or NaN
    }
  std::array<double, K> s1{}, s2{}, total{};
  std::array<bool, K> plain{};
  bool any_grid = false;
  const double count = r.sum(static_cast<double>(n));
  for (std::size_t k = 0; k < K; ++k) {
    m[k] = r.max(not_finite[k] ? std::numeric_limits<double>::infinity() : m[k]);
    if (m[k] == 0) continue;  // total[k] = 0
    int em = 0, en = 0;
    std::frexp(m[k], &em);   // m < 2^em
    std::frexp(count, &en);  // count < 2^en
    // Grid 1: multiples of u1 = s1 2^-53, s1 = 2^(em + en + 1), so n (max|x| + u1) < s1 / 2.
    s1[k] = std::ldexp(1.0, em + en + 1);
    // inf, NaN or near overflow: a plain sum (in index order) says so.
    plain[k] = !std::isfinite(m[k]) || !std::isfinite(s1[k]);
    // Grid 2 for the remainders (|x - q1| <= u1): the same rule with max u1.
    if (!plain[k]) s2[k] = std::ldexp(s1[k], en + 1 - 53), any_grid = true;
  }
  double t1[K] = {}, t2[K] = {};
  if (any_grid) {
#pragma omp parallel for schedule(static) reduction(+ : t1[:K], t2[:K]) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < K; ++k) {  // every series (the others' sums are not used)
        const double v = x[i * K + k];
        const double q1 = (s1[k] + v) - s1[k];  // v on grid 1 (exact: the rounding of s1 + v)
        const double rest = v - q1;             // exact
        const double q2 = (s2[k] + rest) - s2[k];
        t1[k] += q1;  // exact in any order
        t2[k] += q2;
      }
  }
  for (std::size_t k = 0; k < K; ++k) {
    if (m[k] == 0) continue;
    if (plain[k]) {
      double sum = 0;
      for (std::size_t i = 0; i < n; ++i) sum += x[i * K + k];
      total[k] = r.sum(sum);
    } else {
      total[k] = r.sum(t1[k]) + r.sum(t2[k]);  // exact sums of exact parts; one rounding
    }
  }
  return total;
}

inline double reproducible_sum(const std::vector<double>& x, const Reduction& r = Reduction::alone()) {
  return reproducible_sums<1>(x.data(), x.size(), r)[0];
}

}  // namespace sim
