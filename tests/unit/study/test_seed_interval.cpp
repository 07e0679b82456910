// Seed statistics against hand-computed numbers: Student t quantiles, the mean's 95 % interval and
// Welch's difference interval.
#include <gtest/gtest.h>

#include "analysis/statistics/seed_interval.hpp"

namespace {

TEST(SeedInterval, StudentQuantilesMatchTables) {
  // Two-sided 95 %: t_{0.975} for 1, 4 and 10 degrees of freedom (any statistics table).
  EXPECT_NEAR(analysis::student_t(0.95, 1), 12.7062, 1e-4);
  EXPECT_NEAR(analysis::student_t(0.95, 4), 2.7764, 1e-4);
  EXPECT_NEAR(analysis::student_t(0.95, 10), 2.2281, 1e-4);
}

TEST(SeedInterval, MeanIntervalOfFiveSeeds) {
  // 1, 2, 3, 4, 5: mean 3, sd sqrt(2.5) = 1.5811; half width 2.7764 * 1.5811 / sqrt(5) = 1.9632.
  const auto m = analysis::mean_interval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_EQ(m.n, 5u);
  ASSERT_TRUE(m.sd && m.half_width);
  EXPECT_NEAR(*m.sd, 1.58114, 1e-5);
  EXPECT_NEAR(*m.half_width, 1.96324, 1e-4);
}

TEST(SeedInterval, OneSeedHasNoInterval) {
  const auto m = analysis::mean_interval({0.7});
  EXPECT_DOUBLE_EQ(m.mean, 0.7);
  EXPECT_FALSE(m.sd);
  EXPECT_FALSE(m.half_width);
  EXPECT_FALSE(analysis::welch_difference({0.7}, {0.8, 0.9}).half_width);
  EXPECT_THROW(analysis::mean_interval({}), std::invalid_argument);
}

TEST(SeedInterval, WelchDifference) {
  // a = 1,2,3 (var 1), b = 4,6,8 (var 4): d = 6 - 2 = 4, se^2 = 1/3 + 4/3 = 5/3,
  // nu = (5/3)^2 / ((1/3)^2/2 + (4/3)^2/2) = 2.7778 / 0.94444 = 2.9412, t_{0.975, 2.9412} = 3.2257
  // (interpolated in t, checked against R's qt(0.975, 2.941176) = 3.2253...), half width = t * 1.29099.
  const auto d = analysis::welch_difference({1, 2, 3}, {4, 6, 8});
  EXPECT_DOUBLE_EQ(d.value, 4.0);
  ASSERT_TRUE(d.dof && d.half_width);
  EXPECT_NEAR(*d.dof, 2.941176, 1e-5);
  EXPECT_NEAR(*d.half_width, analysis::student_t(0.95, 2.941176) * 1.290994, 1e-5);
  EXPECT_NEAR(*d.half_width, 4.16, 0.01);
  EXPECT_FALSE(d.exceeds_scatter());  // 4 +- 4.16 holds 0
  const auto far = analysis::welch_difference({1, 2, 3}, {14, 16, 18});
  EXPECT_TRUE(far.exceeds_scatter());
  const auto same = analysis::welch_difference({2, 2}, {2, 2});
  ASSERT_TRUE(same.half_width);
  EXPECT_DOUBLE_EQ(*same.half_width, 0.0);
  EXPECT_FALSE(same.exceeds_scatter());
}

}  // namespace
