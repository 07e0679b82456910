// The sphfrac command on bad input: exit code 2 and a message on stderr naming the file and the
// reason, for every subcommand that reads a file (README: "exit code 2").
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tests/support/child_process.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;

namespace {
using testing_support::Result;
using testing_support::sphfrac;

class CliBadInput : public testing_support::TempDirTest {
 protected:
  CliBadInput() : TempDirTest("sphfrac_cli_bad_") {}
  // Exit code 2, and the output names `file` and contains `reason`.
  void expect_bad_input(const std::vector<std::string>& args, const std::string& file,
                        const std::string& reason) {
    const Result r = sphfrac(args);
    std::string line;
    for (const auto& a : args) line += a + " ";
    EXPECT_EQ(r.code, 2) << line << "\n" << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << line << "\n" << r.output;
    EXPECT_NE(r.output.find(reason), std::string::npos) << line << "\nexpected '" << reason << "' in:\n"
                                                        << r.output;
  }
};

const char* kScene =
    "spacing = 0.01\nterms = [\"continuity\", \"elasticity\"]\n[materials.glass]\ndensity = 2500\n"
    "bulk_modulus = 40e9\nshear_modulus = 30e9\n[[bodies]]\nmaterial = \"glass\"\nshape = \"disc\"\n"
    "radius = 0.05\n[time]\nend = 1e-3\n";

}  // namespace

TEST_F(CliBadInput, AnalyzeRejectsBadSnapshots) {
  const std::string out = (dir_ / "out").string();
  const std::string csv = write("bad.csv", "x,y,vx,vy,mass\n0,0,0,0,1\n0,nan,0,0,1\n");
  expect_bad_input({"analyze", csv, "-o", out}, csv, "line 3: position (0, nan, 0) is not finite");
  const std::string trunc = write("trunc.csv", "x,y,vx,vy,mass\n0,0,0,0,1\n1,1,0");
  expect_bad_input({"analyze", trunc, "-o", out}, trunc, "line 3: expected 5 fields, found 3");
  const std::string dump = write("bad.lammpstrj", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n5\n");
  expect_bad_input({"analyze", dump, "-o", out}, dump, "no ITEM: ATOMS section");
  const std::string h5 = write("fake.h5", "\x89HDF\r\n\x1a\nthen nothing useful");
  expect_bad_input({"analyze", h5, "-o", out}, h5, "cannot open as HDF5");
  const std::string empty = write("empty.csv", "");
  expect_bad_input({"analyze", empty, "-o", out}, empty, "empty file");
  const std::string missing = (dir_ / "missing.csv").string();
  expect_bad_input({"analyze", missing, "-o", out}, missing, "No such file");
  expect_bad_input({"analyze", dir_.string(), "-o", out}, dir_.string(), "is a directory");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "report.md"));  // nothing written for bad input
}

TEST_F(CliBadInput, CompareAndSnapshotsRejectBadRuns) {
  const std::string csv = write("disc.csv", "x,y,vx,vy,mass\n0,0,0,0,-1\n");
  expect_bad_input({"compare", csv, "-o", (dir_ / "cmp").string()}, csv, "mass -1 is not positive");
  const std::string h5 = write("run.h5", "not an hdf5 file at all\n");
  expect_bad_input({"snapshots", h5, "-o", (dir_ / "snap").string()}, h5, "cannot open as HDF5");
}

TEST_F(CliBadInput, RunRejectsBadScenes) {
  const std::string out = (dir_ / "runs").string();
  const std::string nan = write("nan.toml", std::string(kScene) + "[output]\nevery = nan\n");
  expect_bad_input({"run", nan, "-o", out}, nan, "output.every = nan: must be a finite number");
  const std::string cut = write("cut.toml", std::string(kScene).substr(0, 60));
  expect_bad_input({"run", cut, "-o", out}, cut, "TOML syntax error");
  const std::string ok = write("ok.toml", kScene);
  expect_bad_input({"run", ok, "-o", out, "--set", "time.end=inf"}, ok,
                   "time.end = inf: must be a finite number");
  expect_bad_input({"run", ok, "-o", out, "--set", "spacing=1e-9"}, ok, "check spacing");
  expect_bad_input({"run", (dir_ / "none.toml").string()}, "none.toml", "does not exist");
  expect_bad_input({"converge", nan, "--spacings", "0.01,0.02", "-o", out}, nan, "must be a finite number");
  EXPECT_FALSE(fs::exists(dir_ / "runs" / "ok.h5"));  // stopped before any work
}

TEST_F(CliBadInput, RunOutputFolderMayHoldQuotesAndBackslashes) {  // -o goes through a TOML override
  const std::string ok = write("ok.toml", kScene);
  const fs::path out = dir_ / "a \"quoted\" \\ folder";
  const Result r = sphfrac({"run", ok, "-o", out.string(), "-q"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "ok.h5")) << r.output;
}
