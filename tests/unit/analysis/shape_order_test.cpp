// Sentences about how shapes rank come from the numbers: the paper's kinetic-energy column read
// as lost and as retained, each compared with our order (issue 16: a standing sentence claimed
// "with either reading the order differs from ours" when the retained reading gives ours).
#include "analysis/report/shape_order.hpp"

#include <gtest/gtest.h>

namespace {

const std::vector<std::string> kShapes{"disc", "annulus", "square"};

TEST(ShapeOrder, RanksLargestFirstAndNeedsEveryValue) {
  EXPECT_EQ(analysis::rank(kShapes, {0.2, 0.5, 0.1}), "annulus > disc > square");
  EXPECT_EQ(analysis::rank(kShapes, {0.2, std::nullopt, 0.1}), "");
}

TEST(ShapeOrder, ThePaperColumnReadAsRetainedGivesOurOrderOfTheDocsRuns) {
  // docs/paper-reproduction.md: ours lose 44.1 / 67.4 / 77.2 % (keep 55.9 / 32.6 / 22.8 %); the paper 62 / 48
  // / 20 %.
  const std::string s = analysis::kinetic_order_sentence(kShapes, {0.441, 0.674, 0.772}, {0.62, 0.48, 0.20});
  EXPECT_NE(s.find("ours give disc > annulus > square (55.9 / 32.6 / 22.8 % kept)"), std::string::npos) << s;
  EXPECT_NE(s.find("read as the energy lost, the paper's column ranks them square > annulus > disc (38.0 / "
                   "52.0 / 80.0 % kept): not our order"),
            std::string::npos)
      << s;
  EXPECT_NE(
      s.find("read as the energy retained, the paper's column ranks them disc > annulus > square (62.0 / "
             "48.0 / 20.0 % kept): our order"),
      std::string::npos)
      << s;
}

TEST(ShapeOrder, NeitherReadingMatchesWhenOursDiffersFromBoth) {
  const std::string s = analysis::kinetic_order_sentence(kShapes, {0.70, 0.10, 0.40}, {0.62, 0.48, 0.20});
  EXPECT_EQ(s.find(": our order"), std::string::npos) << s;
  EXPECT_NE(s.find("ours give annulus > square > disc"), std::string::npos) << s;
}

TEST(ShapeOrder, NoSentenceWithoutOurNumbers) {
  EXPECT_EQ(analysis::kinetic_order_sentence(kShapes, {0.4, std::nullopt, 0.3}, {0.62, 0.48, 0.20}), "");
}

}  // namespace
