// `sphfrac study` end to end on a tiny study (the paper disc at 200 particles for 0.1 ms, 2 speeds
// x 2 Weibull seeds): it runs every case, writes study.md/csv/json, reuses every case when invoked
// again, and runs again a case whose run has no end record (as a killed run leaves it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/child_process.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;

namespace {

using testing_support::sphfrac;

class CliStudy : public testing_support::TempDirTest {
 protected:
  CliStudy() : TempDirTest("sphfrac_study_") {}
  std::string study_file() const {
    return write("tiny.toml", std::string("base = \"") + SPHFRAC_SOURCE_DIR + R"(/cases/paper/disc.toml"
out = "out"
[[axes]]
key = "bodies.0.velocity"
label = "v"
values = [[0.0, -80.0], [0.0, -100.0]]
[[axes]]
key = "seed"
values = [1, 2]
[set]
target_count = 200
"materials.sandstone.flaws.mode" = "weibull"
"time.end" = 1.0e-4
"output.every" = 2.0e-5
"output.times" = []
)");
  }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(CliStudy, RunsWritesTheReportAndReusesEveryCase) {
  const std::string file = study_file();
  const auto dry = sphfrac({"study", file, "--dry-run"});
  ASSERT_EQ(dry.code, 0) << dry.output;
  EXPECT_NE(dry.output.find("v-0.0_-80.0_seed-1: "), std::string::npos) << dry.output;
  EXPECT_NE(dry.output.find("4 cases, 2 points"), std::string::npos) << dry.output;
  // Validating a case's scene creates its output folder (as `sphfrac run` checks it is writable),
  // but a dry run runs nothing.
  EXPECT_FALSE(fs::exists(dir_ / "out" / "cases" / "v-0.0_-80.0_seed-1" / "run.h5"));

  const auto first = sphfrac({"study", file, "--jobs", "2", "--no-plots"});
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("4 cases: 4 run, 0 reused, 0 stopped, 0 failed"), std::string::npos)
      << first.output;
  EXPECT_NE(first.output.find("4 done, 0 running, 0 failed, 4 total"), std::string::npos) << first.output;
  const fs::path out = dir_ / "out";
  for (const char* f : {"study.md", "study.csv", "study.json"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string csv = read_text(out / "study.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;  // header + 4 cases
  EXPECT_NE(csv.find("restitution_mean_speed"), std::string::npos);
  const std::string md = read_text(out / "study.md");
  EXPECT_NE(md.find("(n = 2)"), std::string::npos) << md;
  EXPECT_NE(md.find("v = [0.0, -80.0] → v = [0.0, -100.0]"), std::string::npos) << md;
  EXPECT_NE(md.find("4 complete (4 run now, 0 reused"), std::string::npos) << md;

  const auto again = sphfrac({"study", file, "--no-plots"});
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("4 cases: 0 run, 4 reused"), std::string::npos) << again.output;

  // A run without its end record and with restart data is what a kill leaves: that case (only)
  // runs again, and with --overwrite, or the restart data would make `sphfrac run` refuse it.
  const fs::path killed = out / "cases" / "v-0.0_-100.0_seed-2";
  fs::remove(killed / "run.end.h5");
  std::ofstream(killed / "run.restart.h5") << "left by a kill";
  const auto resumed = sphfrac({"study", file, "--no-plots", "-j", "1"});
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("4 cases: 1 run, 3 reused"), std::string::npos) << resumed.output;
  EXPECT_TRUE(fs::exists(killed / "run.end.h5"));
  EXPECT_FALSE(fs::exists(killed / "run.restart.h5"));
}

// A case the health checks stop (cases/stability/unstable_cfl.toml at its cfl = 2) is reported and
// left out, the others are reported; the stopped case is not run again by the same build.
TEST_F(CliStudy, AStoppedCaseIsReportedAndLeftOut) {
  const std::string file =
      write("cfl.toml", std::string("base = \"") + SPHFRAC_SOURCE_DIR +
                            "/cases/stability/unstable_cfl.toml\"\n[[axes]]\nkey = \"time.cfl\"\n"
                            "values = [0.3, 2.0]\n[set]\ntarget_count = 200\n");
  const auto r = sphfrac({"study", file, "--no-plots"});
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("2 cases: 1 run, 0 reused, 1 stopped, 0 failed"), std::string::npos) << r.output;
  const std::string md = read_text(dir_ / "cfl" / "study.md");
  EXPECT_NE(md.find("| cfl-2.0 | stopped |"), std::string::npos) << md;
  EXPECT_NE(md.find("energy_growth"), std::string::npos) << md;
  EXPECT_NE(md.find("1 stopped by the solver"), std::string::npos) << md;
  const std::string csv = read_text(dir_ / "cfl" / "study.csv");
  EXPECT_NE(csv.find("\"cfl-2.0\",\"cfl-2.0\",stopped,"), std::string::npos) << csv;

  const auto again = sphfrac({"study", file, "--no-plots"});
  EXPECT_EQ(again.code, 1) << again.output;
  EXPECT_NE(again.output.find("2 cases: 0 run, 1 reused, 1 stopped"), std::string::npos) << again.output;
}

TEST_F(CliStudy, BadStudyFileNamesFileAndKeyBeforeAnyRun) {
  const std::string file =
      write("bad.toml", "base = \"nowhere.toml\"\n[[axes]]\nkey = \"seed\"\nvalues = [1, 1]\n");
  const auto r = sphfrac({"study", file});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(file + ": axes[0].values: a value is given twice"), std::string::npos) << r.output;

  const std::string bad_scene =
      write("scene.toml", std::string("base = \"") + SPHFRAC_SOURCE_DIR +
                              "/cases/paper/disc.toml\"\n[[axes]]\nkey = \"bodies.0.radius\"\n"
                              "values = [0.05, -1.0]\n");
  const auto s = sphfrac({"study", bad_scene});
  EXPECT_EQ(s.code, 2) << s.output;
  EXPECT_NE(s.output.find("study case radius--1.0"), std::string::npos) << s.output;
  EXPECT_FALSE(fs::exists(dir_ / "scene" / "cases" / "radius-0.05" / "run.h5"));  // nothing ran
}

}  // namespace
