// reproducible_sum: the same bits for any order of the values (and so any split between threads
// or processes, which the multi-process tests check through whole frame files), close to the
// true sum, and through cancellation that a plain sum loses; reproducible_sums, K interleaved
// series at once on the threads, gives each series' bits alone on one thread.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "sim/core/reproducible_sum.hpp"

namespace {

double rsum(const std::vector<double>& v) { return sim::reproducible_sum(v); }

TEST(ReproducibleSum, SmallCases) {
  EXPECT_EQ(rsum({}), 0.0);
  EXPECT_EQ(rsum({0.0, 0.0}), 0.0);
  EXPECT_EQ(rsum({-2.5, -0.5}), -3.0);
  EXPECT_NEAR(rsum({1.0, 1e-20, -1.0}), 1e-20, 1e-28);  // below the first grid: kept by the second
  EXPECT_EQ(rsum({0.1, 0.2, -0.3}), rsum({-0.3, 0.2, 0.1}));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(rsum({tiny, tiny, tiny}), 3 * tiny);
}

TEST(ReproducibleSum, NonFiniteValuesShow) {
  EXPECT_TRUE(std::isinf(rsum({1.0, std::numeric_limits<double>::infinity()})));
  EXPECT_TRUE(std::isnan(rsum({1.0, std::nan("")})));
  EXPECT_TRUE(std::isnan(rsum({std::nan(""), 1.0})));
  EXPECT_EQ(rsum({1e300, 1e300, -1e300}), 1e300);
}

TEST(ReproducibleSum, SameBitsForAnyOrderAndCloseToTheTrueSum) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-20, 20);
  std::vector<double> v(20000);
  for (double& x : v) x = std::ldexp(mantissa(rng), exponent(rng));
  const double reference = rsum(v);
  double naive0 = 0;
  for (double x : v) naive0 += x;
  int naive_orders_that_differ = 0;
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(v.begin(), v.end(), rng);
    EXPECT_EQ(rsum(v), reference);
    double naive = 0;
    for (double x : v) naive += x;
    naive_orders_that_differ += naive != naive0;
  }
  EXPECT_GT(naive_orders_that_differ, 0) << "the data did not exercise rounding";
  long double exact = 0, magnitude = 0;
  std::sort(v.begin(), v.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  for (double x : v) exact += x, magnitude += std::abs(x);
  EXPECT_NEAR(reference, static_cast<double>(exact), 1e-15 * static_cast<double>(magnitude));
}

TEST(ReproducibleSum, CancellationAPlainSumLoses) {
  // 1e10 + many small values - 1e10: a plain left-to-right sum loses the small ones' last bits.
  std::vector<double> v{1e10};
  for (int i = 0; i < 1000; ++i) v.push_back(1e-7 * (1 + i % 7));
  v.push_back(-1e10);
  double small = 0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) small += v[i];
  EXPECT_NEAR(rsum(v), small, 1e-15 * 1e10 * 1002);
  std::reverse(v.begin(), v.end());
  EXPECT_EQ(rsum(v), rsum(std::vector<double>(v.rbegin(), v.rend())));
}

TEST(ReproducibleSum, InterleavedSeriesOnThreadsAreEachSeriesAlone) {
  // Three series of 5,000 (above the threads' threshold): wide exponents, one all zero, and one
  // with an infinity in it (the plain sum's path), on 1, 2 and 3 threads, against each series
  // summed alone on one thread.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  const std::size_t n = 5000;
  std::vector<double> x(3 * n), series[3];
  for (std::size_t i = 0; i < n; ++i) {
    x[3 * i] = std::ldexp(mantissa(rng), exponent(rng));
    x[3 * i + 1] = 0.0;
    x[3 * i + 2] = i == 4321 ? std::numeric_limits<double>::infinity() : mantissa(rng);
    for (int k = 0; k < 3; ++k) series[k].push_back(x[3 * i + k]);
  }
  omp_set_num_threads(1);
  double alone[3];
  for (int k = 0; k < 3; ++k) alone[k] = rsum(series[k]);
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const auto sums = sim::reproducible_sums<3>(x.data(), n);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(std::memcmp(&sums[k], &alone[k], sizeof(double)), 0)
          << "series " << k << ", threads " << threads;
    }
    EXPECT_TRUE(std::isinf(sums[2]));
  }
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace
