// ExactSum: the sum of doubles held exactly, so its rounded value does not depend on the order of
// the additions or on how they are split between accumulators (threads, processes).
#include "sim/core/exact_sum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

double sum_of(const std::vector<double>& v) {
  sim::ExactSum s;
  for (double x : v) s.add(x);
  return s.value();
}

TEST(ExactSum, CancellationThatNaiveSummationLoses) {
  // 1e300 + 1 - 1e300: naive summation gives 0, the exact sum 1.
  EXPECT_EQ(sum_of({1e300, 1.0, -1e300}), 1.0);
  EXPECT_EQ(sum_of({1.0, 1e-30, -1.0}), 1e-30);
  EXPECT_EQ(sum_of({0.1, 0.2, -0.3}), std::ldexp(1.0, -55));  // the doubles' exact excess
  EXPECT_EQ(sum_of({}), 0.0);
  EXPECT_EQ(sum_of({-2.5, -0.5}), -3.0);
}

TEST(ExactSum, SubnormalsAndTheLargestDoubles) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sum_of({tiny, tiny, tiny}), 3 * tiny);
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(sum_of({big, -big, big}), big);
  EXPECT_EQ(sum_of({big, tiny, -big}), tiny);
}

TEST(ExactSum, NonFiniteValuesPropagate) {
  EXPECT_TRUE(std::isinf(sum_of({1.0, std::numeric_limits<double>::infinity()})));
  EXPECT_TRUE(std::isnan(sum_of({std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()})));
  EXPECT_TRUE(std::isnan(sum_of({1.0, std::nan("")})));
}

TEST(ExactSum, SameBitsForAnyOrderAndAnySplit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-60, 60);
  std::vector<double> v(20000);
  for (double& x : v) x = std::ldexp(mantissa(rng), exponent(rng));
  const double reference = sum_of(v);
  // Naive sums of shuffled orders differ from each other; the exact one never does.
  int naive_orders_that_differ = 0;
  double naive0 = 0;
  for (double x : v) naive0 += x;
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(v.begin(), v.end(), rng);
    EXPECT_EQ(sum_of(v), reference);
    double naive = 0;
    for (double x : v) naive += x;
    naive_orders_that_differ += naive != naive0;
    // Split into 3 accumulators (as 3 processes), combined.
    sim::ExactSum a, b, c;
    for (std::size_t i = 0; i < v.size(); ++i) (i % 3 == 0 ? a : i % 3 == 1 ? b : c).add(v[i]);
    a += b;
    a += c;
    EXPECT_EQ(a.value(), reference);
    EXPECT_EQ(sim::ExactSum::from(a.digits()).value(), reference);
  }
  EXPECT_GT(naive_orders_that_differ, 0) << "the test's data did not exercise rounding";
  // And the value is the true sum to a double's precision (long double reference, sorted by size).
  std::sort(v.begin(), v.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
  long double ref = 0;
  for (double x : v) ref += x;
  EXPECT_NEAR(reference, static_cast<double>(ref), 1e-15 * std::abs(static_cast<double>(ref)) + 1e-300);
}

}  // namespace
