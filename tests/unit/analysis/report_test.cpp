#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/report/analysis_plots.hpp"
#include "analysis/report/analysis_result.hpp"
#include "analysis/report/fragments_csv.hpp"
#include "analysis/report/summary_json.hpp"
#include "analysis/report/write_analysis.hpp"
#include "tests/support/tolerance.hpp"
#include "tests/unit/analysis/synthetic.hpp"

namespace {

using test_analysis::add_lattice;
using test_analysis::empty_set;

analysis::ParticleSet two_pieces() {
  auto p = empty_set(0.002);
  add_lattice(p, 10, 10, 0.002, {0, 0, 0}, {0, 60, 0}, 1.0);
  add_lattice(p, 6, 3, 0.002, {0.05, 0, 0}, {80, 0, 0}, 1.0);
  add_lattice(p, 4, 1, 0.002, {0.1, 0, 0}, {0, 0, 0}, 1.0, 1.0);
  p.time = 8.6e-4;
  return p;
}

TEST(Report, SummaryJsonHasTheStableKeys) {
  auto opt = analysis::AnalysisOptions{};
  opt.reference = analysis::reference_from_speed(100.0, opt.impact_direction);
  const auto r = analysis::analyze(two_pieces(), opt);
  const auto j = analysis::summary_json(r);
  for (const char* key : {"fragment_count", "debris_mass_fraction", "largest_fragment_mass_fraction",
                          "restitution_mean_speed", "restitution_com", "thresholds", "direction_index",
                          "kinetic_energy", "size_distribution", "input", "schema_version"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"damage_threshold", "link_length", "spacing", "min_fragment_particles"})
    EXPECT_TRUE(j["thresholds"].contains(key)) << key;
  EXPECT_EQ(j["fragment_count"], 2);
  EXPECT_REL("debris", j["debris_mass_fraction"].get<double>(), 4.0 / 122.0, 1e-12);
  EXPECT_REL("restitution_com", j["restitution_com"].get<double>(), 6000.0 / 122.0 / 100.0, 1e-12);
  EXPECT_TRUE(j["energy_history"].is_null());
}

TEST(Report, UnknownRestitutionIsNullNotNaN) {
  const auto r = analysis::analyze(two_pieces());
  const auto j = analysis::summary_json(r);
  EXPECT_TRUE(j["restitution_mean_speed"].is_null());
  EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
}

TEST(Report, FragmentsCsvHasOneRowPerFragment) {
  const auto r = analysis::analyze(two_pieces());
  std::ostringstream csv;
  analysis::write_fragments_csv(csv, r);
  std::istringstream in(csv.str());
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("label,count,counted,mass,", 0), 0u);
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 2);
}

TEST(Report, WriteAnalysisWritesEveryFile) {
  const auto p = two_pieces();
  auto r = analysis::analyze(p);
  analysis::attach_history(r, {{0, 1e-4, 2e-4}, {10, 4, 6}, {0, 5, 1}, {0, 0.3, 0.5}});
  const auto dir = std::filesystem::temp_directory_path() / "sphfrac_report_test";
  std::filesystem::remove_all(dir);
  analysis::write_analysis(p, r, dir);
  for (const char* f :
       {"summary.json", "fragments.csv", "report.md", "fragment_sizes.png", "cumulative_mass.png",
        "speed_distribution.png", "fragments_by_label.png", "fragments_by_speed.png", "energy_partition.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream md(dir / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("damage >= 0.99"), std::string::npos);
  EXPECT_NE(text.find("t = 0.86 ms"), std::string::npos);
}

TEST(Report, TheSpeedPlotLeavesOutAFewFarFlyingParticlesAndSaysSo) {
  auto p = two_pieces();
  add_lattice(p, 40, 30, 0.002, {0, 0.1, 0}, {0, 60, 0}, 1.0);
  // 4 debris particles at 5,000 m/s among 1,322 at 0-80 m/s: the axis ends at the paper's 220 m/s.
  for (std::size_t i = 118; i < 122; ++i) p.v[i] = {5000, 0, 0};
  const auto r = analysis::analyze(p);
  const auto dir = std::filesystem::temp_directory_path() / "sphfrac_report_speed_test";
  std::filesystem::create_directories(dir);
  std::string caption;
  for (const auto& f : analysis::write_analysis_plots(p, r, dir))
    if (f.file == "speed_distribution.png") caption = f.caption;
  EXPECT_NE(caption.find("(4 particles faster than 220 m/s left out)"), std::string::npos) << caption;
  // Without them: nothing left out.
  const auto q = two_pieces();
  for (const auto& f : analysis::write_analysis_plots(q, analysis::analyze(q), dir)) {
    if (f.file == "speed_distribution.png") {
      EXPECT_EQ(f.caption.find("left out"), std::string::npos) << f.caption;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
