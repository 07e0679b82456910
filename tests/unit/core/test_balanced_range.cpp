// balanced_range: contiguous ranges that tile the rows in order, of about equal work.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "sim/core/balanced_range.hpp"

namespace {

TEST(BalancedRange, TilesTheRowsWithAboutEqualWork) {
  // Row i has work 1 + 10 for the first 100 rows (a compressed face), 1 + 1 for the other 900:
  // equal numbers of rows would give the first of 2 threads 1,500 of 2,800.
  std::vector<std::uint32_t> offset{0};
  for (std::uint32_t i = 0; i < 1000; ++i) offset.push_back(offset.back() + (i < 100 ? 10 : 1));
  const std::uint64_t total = offset.back() + 1000;
  for (int threads : {1, 2, 3, 8}) {
    std::size_t expected_first = 0;
    for (int t = 0; t < threads; ++t) {
      const auto [first, last] = sim::balanced_rows(offset.data(), 1000, t, threads);
      EXPECT_EQ(first, expected_first) << t << " of " << threads;
      EXPECT_LE(first, last);
      const std::uint64_t work = (offset[last] + last) - (offset[first] + first);
      EXPECT_LE(work, total / threads + 11) << t << " of " << threads;  // one row's work at most over
      EXPECT_GE(work + 11, total / threads) << t << " of " << threads;
      expected_first = last;
    }
    EXPECT_EQ(expected_first, 1000u);
  }
}

TEST(BalancedRange, NoRowsAndNoWork) {
  EXPECT_EQ(sim::balanced_range(0, 0, 2, [](std::size_t) { return 0; }),
            (std::pair<std::size_t, std::size_t>{0, 0}));
  // No entries: every row still counts one, so the rows are split evenly.
  const std::vector<std::uint32_t> empty(11, 0);
  EXPECT_EQ(sim::balanced_rows(empty.data(), 10, 0, 2), (std::pair<std::size_t, std::size_t>{0, 5}));
  EXPECT_EQ(sim::balanced_rows(empty.data(), 10, 1, 2), (std::pair<std::size_t, std::size_t>{5, 10}));
}

}  // namespace
