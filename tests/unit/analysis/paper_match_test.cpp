// A run is matched to a paper case by what its stored scene says (paper_case), never by its file
// name, and a run may match none (issue 19: the annulus copied to disc_like.h5 was compared with
// the paper's disc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "analysis/report/comparison.hpp"
#include "analysis/report/summary_json.hpp"
#include "sim/run.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;

namespace {

class PaperMatch : public testing_support::TempDirTest {
 protected:
  PaperMatch() : TempDirTest("sphfrac_paper_match_") {}
  // A small disc falling onto the plate for a few microseconds; `extra` goes at the top level.
  fs::path run(const std::string& name, const std::string& extra) {
    const std::string toml =
        extra +
        "\nspacing = 0.01\nseed = 4\nterms = [\"continuity\", \"elasticity\", \"artificial_viscosity\", "
        "\"damage\", \"plate_contact\"]\n"
        "[materials.rock]\ndensity = 2300\nbulk_modulus = 12.2e9\nshear_modulus = 2.67e9\n"
        "[materials.rock.flaws]\nk = 1e22\nm = 9\nk_unit = \"cm^-3\"\nmode = \"weibull\"\n"
        "[[bodies]]\nname = \"disc\"\nmaterial = \"rock\"\nshape = \"disc\"\ncenter = [0, 0.0502]\n"
        "radius = 0.05\nlattice = \"rings\"\nvelocity = [0, -100]\n[plate]\n"
        "[time]\nend = 2e-5\n[output]\nevery = 1e-5\nname = \"" +
        name + "\"\ndir = \"" + dir_.string() + "\"\n";
    sim::run_scene(sim::parse_scene(toml, name + ".toml"));
    return dir_ / (name + ".h5");
  }
};

TEST_F(PaperMatch, ByTheStoredSceneNeverTheFileName) {
  const analysis::AnalysisOptions options;
  // The scene says annulus; the file is called disc_like.h5 (the old rule read its stem as the disc).
  const fs::path annulus = run("disc_like", "paper_case = \"annulus\"");
  const auto a = analysis::load_compared_run(annulus.string(), {}, 100.0, options);
  ASSERT_TRUE(a.paper);
  EXPECT_EQ(a.paper->name, "annulus");
  // The run ends at 0.02 ms, before the paper's primary-fracture time: the crack rows say so.
  EXPECT_NE(a.cracks_when.find("the run ends before 0.11 ms"), std::string::npos) << a.cracks_when;

  // No paper_case: no paper values, whatever the file is called.
  const fs::path plain = run("disc", "");
  const auto d = analysis::load_compared_run(plain.string(), {}, 100.0, options);
  EXPECT_FALSE(d.paper);
  EXPECT_EQ(d.cracks_when.find("paper"), std::string::npos) << d.cracks_when;
  for (const auto& row : analysis::comparison_rows({a, d})) EXPECT_FALSE(row.paper[1]) << row.key;
  // comparison.md says which paper case each run is, and why, and where its crack rows come from.
  analysis::write_comparison({a, d}, dir_ / "cmp", false);
  std::ifstream md(dir_ / "cmp" / "comparison.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("the paper's annulus (its scene says paper_case = \"annulus\")"), std::string::npos)
      << text;
  EXPECT_NE(text.find("no paper case (its scene names none)"), std::string::npos) << text;
  EXPECT_NE(text.find("crack rows at the last snapshot"), std::string::npos) << text;
}

TEST_F(PaperMatch, SummaryRecordsTheFlawModeBesideTheSeed) {
  const fs::path h5 = run("weib", "");
  const auto loaded = analysis::load_snapshot(h5.string(), {}, 100.0, analysis::kDefaultImpactDirection);
  const auto j = analysis::summary_json(analysis::analyze_loaded(loaded, {}));
  EXPECT_EQ(j["input"]["seed"], 4);
  EXPECT_EQ(j["input"]["flaw_mode"], "weibull");
  EXPECT_TRUE(j["input"]["paper_case"].is_null());
}

}  // namespace
