#include <gtest/gtest.h>

#include <filesystem>

#include "analysis/plot/histogram_plot.hpp"
#include "analysis/plot/legend.hpp"
#include "analysis/plot/line_plot.hpp"
#include "analysis/plot/snapshot_plot.hpp"
#include "tests/unit/analysis/synthetic.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "sphfrac_plot_test";
  fs::create_directories(dir);
  return dir / name;
}

// The plots are checked by eye during development; here only that each writes a PNG.
bool is_png(const fs::path& p) { return fs::exists(p) && fs::file_size(p) > 1000; }

TEST(Plot, SnapshotScalarLabelsLinesAndHistogram) {
  auto p = test_analysis::empty_set(0.002);
  test_analysis::add_lattice(p, 40, 30, 0.002, {-0.04, 0, 0}, {0, 0, 0}, 1.0);
  std::vector<double> speed;
  std::vector<int> label;
  for (const auto& x : p.x) {
    speed.push_back(2000.0 * (x.x() + 0.04) * 1e3 / 78.0 * 0.1);
    label.push_back(x.x() < 0 ? 0 : (x.y() > 0.03 ? 1 : -1));
  }
  analysis::plot::SnapshotStyle s{"speed at t = 0.86 ms", "speed (m/s)", 0.0, 220.0};
  analysis::plot::plot_snapshot(scratch("speed.png"), p.x, speed, s);
  EXPECT_TRUE(is_png(scratch("speed.png")));
  s.title = "fragments";
  analysis::plot::plot_snapshot_labels(scratch("labels.png"), p.x, label, s);
  EXPECT_TRUE(is_png(scratch("labels.png")));

  analysis::plot::AxesStyle damage{"mean damage", "time since contact (ms)", "mean damage"};
  damage.legend = analysis::plot::LegendPlace::kBottomRight;
  analysis::plot::plot_lines(
      scratch("lines.png"),
      {{"disc", {0, 0.1, 0.2, 0.3}, {0, 0.3, 0.6, 0.7}}, {"paper disc", {0, 0.3}, {0.7, 0.7}, true}}, damage);
  EXPECT_TRUE(is_png(scratch("lines.png")));
  analysis::plot::AxesStyle h{"fragment sizes", "equivalent diameter (mm)", "fragments"};
  h.log_x = true;
  analysis::plot::plot_histogram(scratch("hist.png"), {{"", {1, 2, 5, 10}, {3, 7, 1}}}, h);
  EXPECT_TRUE(is_png(scratch("hist.png")));
}

TEST(Plot, SnapshotFramesAreRobustToFarFlyingDebris) {
  // The 80 mm x 60 mm block of the test above and three particles flown 2 m away.
  auto p = test_analysis::empty_set(0.002);
  test_analysis::add_lattice(p, 40, 30, 0.002, {-0.04, 0, 0}, {0, 0, 0}, 1.0);
  auto f = analysis::plot::snapshot_frame(p.x);
  EXPECT_EQ(f.outside, 0u);  // without outliers: every particle, the data's own range
  EXPECT_DOUBLE_EQ(f.x0, -0.04);
  EXPECT_DOUBLE_EQ(f.y1, 0.058);
  for (const double x : {2.0, 2.1, -1.9}) p.x.push_back({x, 1.5, 0});
  f = analysis::plot::snapshot_frame(p.x);
  EXPECT_EQ(f.outside, 3u);
  EXPECT_LT(f.x1, 0.1);  // the rock fills the frame, not a strip of it
  EXPECT_GT(f.x0, -0.1);
  EXPECT_LT(f.y1, 0.1);
  std::vector<double> zero(p.x.size(), 0.0);
  analysis::plot::SnapshotStyle s{"block with three far particles", "speed (m/s)", 0.0, 220.0};
  analysis::plot::plot_snapshot(scratch("outliers.png"), p.x, zero, s);
  EXPECT_TRUE(is_png(scratch("outliers.png")));
}

TEST(Plot, ALegendGoesBelowThePlotWhenEveryCornerHoldsData) {
  using analysis::plot::LegendPlace;
  // Curves through all four corners of [0, 1] x [0, 1] (the energy partition: kinetic falling from 1,
  // dissipated rising to it, elastic along the bottom).
  std::vector<std::vector<PLFLT>> xs(3), ys(3);
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    for (int k = 0; k < 3; ++k) xs[k].push_back(t);
    ys[0].push_back(1 - t), ys[1].push_back(t), ys[2].push_back(0.05);
  }
  EXPECT_EQ(analysis::plot::emptiest_corner(xs, ys, 0, 1, 0, 1, 3, true), LegendPlace::kBelow);
  // Histograms keep a corner (their axes are drawn first).
  EXPECT_NE(analysis::plot::emptiest_corner(xs, ys, 0, 1, 0, 1, 3, false), LegendPlace::kBelow);
  // One curve along the bottom: the top corners are free.
  const std::vector<std::vector<PLFLT>> bx{xs[2]}, by{ys[2]};
  EXPECT_EQ(analysis::plot::emptiest_corner(bx, by, 0, 1, 0, 1, 3, true), LegendPlace::kTopRight);

  analysis::plot::AxesStyle st{"energy partition", "time since contact (ms)", "energy / initial kinetic"};
  std::vector<analysis::plot::Series> series;
  for (int k = 0; k < 3; ++k)
    series.push_back(
        {"curve " + std::to_string(k), {xs[k].begin(), xs[k].end()}, {ys[k].begin(), ys[k].end()}});
  analysis::plot::plot_lines(scratch("legend_below.png"), series, st);
  EXPECT_TRUE(is_png(scratch("legend_below.png")));
  // A log axis spanning less than a decade (spacings 1.1 to 1.9 mm) still gets labels (checked by eye).
  analysis::plot::AxesStyle conv{"error against spacing", "particle spacing dx (m)", "error"};
  conv.log_x = conv.log_y = true;
  analysis::plot::plot_lines(scratch("short_log_axis.png"),
                             {{"error", {1.1e-3, 1.4e-3, 1.9e-3}, {0.05, 0.1, 0.2}, false, true}}, conv);
  EXPECT_TRUE(is_png(scratch("short_log_axis.png")));
}

}  // namespace
