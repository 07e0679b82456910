// The study's statistics on made-up measurements: per point means with Student intervals,
// neighbouring points compared with Welch's interval, and the resolution axis handed to
// converge's error estimates.
#include <gtest/gtest.h>

#include "analysis/report/study_statistics.hpp"

namespace {

using analysis::StudyInputs;

// One case measuring restitution_mean_speed = e, at spacing dx.
analysis::StudyCaseInfo measured(std::size_t point, double e, double dx = 0.002) {
  analysis::StudyCaseInfo c;
  c.point = point;
  c.status = "made";
  analysis::StudyMeasure m;
  m.record.spacing = dx;
  m.record.scalars["restitution_mean_speed"] = e;
  c.measure = m;
  return c;
}

// Axis "shape" with `n` values crossed with 3 seeds; point p's seeds measure values[p].
StudyInputs shapes(const std::vector<std::vector<double>>& values) {
  StudyInputs in;
  analysis::StudyAxisInfo shape{"bodies.0.sides", "sides", {}, {}, "", false, false, {}};
  for (std::size_t p = 0; p < values.size(); ++p) shape.values.push_back(std::to_string(p + 3));
  in.axes = {shape, {"seed", "seed", {"1", "2", "3"}, {1.0, 2.0, 3.0}, "", true, false, {}}};
  for (std::size_t p = 0; p < values.size(); ++p) {
    in.points.push_back({"sides-" + shape.values[p], {p, 0}, {}});
    for (double v : values[p]) {
      in.points[p].cases.push_back(in.cases.size());
      in.cases.push_back(measured(p, v));
    }
  }
  return in;
}

TEST(StudyStatistics, MeansAndNeighbourDifferences) {
  const auto in = shapes({{1, 2, 3}, {4, 6, 8}, {4.1, 6.1, 8.1}});
  const auto st = analysis::study_statistics(in);
  ASSERT_EQ(st.points.size(), 3u);
  const auto& m = st.points[0].at("restitution_mean_speed");
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  // sd 1, t_{0.975, 2} = 4.3027: half width 4.3027 / sqrt(3) = 2.4841.
  EXPECT_NEAR(*m.half_width, 2.4841, 1e-4);
  ASSERT_EQ(st.comparisons.size(), 2u);  // 3 -> 4 and 4 -> 5 sides, not 3 -> 5
  EXPECT_EQ(st.comparisons[0].from, 0u);
  EXPECT_EQ(st.comparisons[0].to, 1u);
  const auto& d = st.comparisons[0].differences.at("restitution_mean_speed");
  EXPECT_DOUBLE_EQ(d.value, 4.0);
  EXPECT_NEAR(*d.half_width, 4.16, 0.01);  // hand-computed in test_seed_interval.cpp
  EXPECT_FALSE(d.exceeds_scatter());
  EXPECT_TRUE(st.comparisons[1].resolved.empty());  // no resolution axis: nothing said
  EXPECT_TRUE(st.resolution.empty());
  EXPECT_EQ(analysis::point_title(in, 1), "sides = 4");
}

TEST(StudyStatistics, ALeftOutCaseShrinksItsPoint) {
  auto in = shapes({{1, 2, 3}, {5, 5, 9}});
  in.cases[5].measure.reset();  // stopped by the solver
  in.cases[5].status = "stopped";
  const auto st = analysis::study_statistics(in);
  const auto& m = st.points[1].at("restitution_mean_speed");
  EXPECT_EQ(m.n, 2u);
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  ASSERT_TRUE(m.sd);
  EXPECT_DOUBLE_EQ(*m.sd, 0.0);
}

TEST(StudyStatistics, ResolutionAxisGivesConvergeEstimates) {
  // q = 1 + dx (first order) at dx = 4, 2, 1 mm, two seeds scattering by +-0.0001.
  StudyInputs in;
  in.axes = {{"spacing", "spacing", {"0.004", "0.002", "0.001"}, {0.004, 0.002, 0.001}, "", false, true, {}},
             {"seed", "seed", {"1", "2"}, {1.0, 2.0}, "", true, false, {}}};
  const std::vector<double> dx{0.004, 0.002, 0.001};
  for (std::size_t p = 0; p < 3; ++p) {
    in.points.push_back({"spacing-" + in.axes[0].values[p], {p, 0}, {}});
    for (double s : {-1e-4, 1e-4}) {
      in.points[p].cases.push_back(in.cases.size());
      in.cases.push_back(measured(p, 1 + dx[p] + s, dx[p]));
    }
  }
  const auto st = analysis::study_statistics(in);
  EXPECT_TRUE(st.comparisons.empty());  // points differing in resolution are not "shapes"
  ASSERT_EQ(st.resolution.size(), 1u);
  EXPECT_EQ(st.resolution[0].name, "all");
  const auto& q = st.resolution[0].study.quantities;
  const auto it =
      std::find_if(q.begin(), q.end(), [](const auto& x) { return x.spec.key == "restitution_mean_speed"; });
  ASSERT_NE(it, q.end());
  ASSERT_TRUE(it->richardson.order);
  EXPECT_NEAR(*it->richardson.order, 1.0, 1e-6);
  ASSERT_TRUE(it->finest_error);
  EXPECT_NEAR(*it->finest_error, 0.001, 1e-6);  // Richardson: q(h->0) = 1, finest 1.001
}

}  // namespace

namespace {

TEST(StudyStatistics, ADifferenceIsResolvedWhenItExceedsTheResolutionError) {
  // Two shapes 0.5 apart, each q = base + dx (first order), seeds +-1e-4, at dx = 4, 2, 1 mm.
  StudyInputs in;
  in.axes = {{"bodies.0.sides", "sides", {"3", "4"}, {3.0, 4.0}, "", false, false, {}},
             {"spacing", "spacing", {"0.004", "0.002", "0.001"}, {0.004, 0.002, 0.001}, "", false, true, {}},
             {"seed", "seed", {"1", "2"}, {1.0, 2.0}, "", true, false, {}}};
  const std::vector<double> dx{0.004, 0.002, 0.001};
  for (std::size_t a = 0; a < 2; ++a)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t p = in.points.size();
      in.points.push_back({"p" + std::to_string(p), {a, k, 0}, {}});
      for (double s : {-1e-4, 1e-4}) {
        in.points[p].cases.push_back(in.cases.size());
        in.cases.push_back(measured(p, 1 + 0.5 * double(a) + dx[k] + s, dx[k]));
      }
    }
  const auto st = analysis::study_statistics(in);
  ASSERT_EQ(st.resolution.size(), 2u);   // one family per shape
  ASSERT_EQ(st.comparisons.size(), 3u);  // 3 -> 4 sides at each spacing
  for (const auto& c : st.comparisons) {
    EXPECT_NEAR(c.differences.at("restitution_mean_speed").value, 0.5, 1e-9);
    ASSERT_TRUE(c.resolved.count("restitution_mean_speed"));
    EXPECT_TRUE(c.resolved.at("restitution_mean_speed"));  // 0.5 against errors of at most 0.003
  }
}

}  // namespace
