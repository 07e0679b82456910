#include "analysis/report/comparison.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/tolerance.hpp"
#include "tests/unit/analysis/synthetic.hpp"

namespace {

TEST(Comparison, PaperCasesAreNamedExactly) {
  EXPECT_EQ(analysis::paper_case_named("disc")->name, "disc");
  EXPECT_EQ(analysis::paper_case_named("square")->name, "square");
  EXPECT_FALSE(analysis::paper_case_named("annulus_fine"));  // a name, not a file stem
  EXPECT_FALSE(analysis::paper_case_named("none"));
}

TEST(Comparison, RowsHoldOursAndThePapersValues) {
  auto p = test_analysis::empty_set(0.002);
  test_analysis::add_lattice(p, 8, 8, 0.002, {0, 0, 0}, {0, 50, 0}, 1.0);
  analysis::AnalysisOptions opt;
  opt.reference = analysis::reference_from_speed(100.0, opt.impact_direction);
  auto r = analysis::analyze(p, opt);
  analysis::attach_history(r, {{0, 1e-4, 2e-4, 3e-4}, {10, 3, 4, 4.5}, {0, 4, 0.1, 0}, {0, 0.4, 0.6, 0.65}});
  const std::vector<analysis::ComparedRun> runs{{"disc", r, {}, 0, {}, analysis::paper_case_named("disc")},
                                                {"other", r, {}, 0, {}, {}}};
  const auto rows = analysis::comparison_rows(runs);
  const auto row = [&](const std::string& key) {
    for (const auto& x : rows)
      if (x.key == key) return x;
    throw std::runtime_error("no row " + key);
  };
  EXPECT_REL("ours", *row("restitution_mean_speed").ours[0], 0.5, 1e-12);
  EXPECT_REL("paper disc", *row("restitution_mean_speed").paper[0], 0.79, 1e-12);
  EXPECT_FALSE(row("restitution_mean_speed").paper[1]);
  EXPECT_REL("KE lost", *row("kinetic_lost_fraction").ours[0], 0.55, 1e-12);
  EXPECT_REL("final damage", *row("final_mean_damage").ours[0], 0.65, 1e-12);

  const auto dir = std::filesystem::temp_directory_path() / "sphfrac_compare_test";
  std::filesystem::remove_all(dir);
  analysis::write_comparison(runs, dir);
  for (const char* f : {"comparison.md", "comparison.csv", "mean_damage.png", "kinetic_energy_ratio.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
}

}  // namespace
