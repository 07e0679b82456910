// The sphfrac command's guard rails (issue 19): the run's size is printed and a run that would not
// fit in memory refused before any work; unit slips and unwritable outputs are found before the run;
// analysis outputs land beside their input; times outside a run are errors; one exit-code rule and
// one output option name for every subcommand.
#include <gtest/gtest.h>
#include <sys/wait.h>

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

const std::string kDisc = std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml";

bool has(const Result& r, const std::string& part) { return r.output.find(part) != std::string::npos; }

class CliGuardRails : public testing_support::TempDirTest {
 protected:
  CliGuardRails() : TempDirTest("sphfrac_cli_guard_") {}
  // The paper disc for 2 us (contact at about 0.5 us), a frame every microsecond, into dir_/runs.
  Result short_run(std::vector<std::string> extra = {}) {
    std::vector<std::string> args{
        "run",   kDisc,           "--out", (dir_ / "runs").string(), "-q", "--checkpoint-every", "-1",
        "--set", "time.end=2e-6", "--set", "output.every=1e-6"};
    args.insert(args.end(), extra.begin(), extra.end());
    return sphfrac(args);
  }
};

TEST_F(CliGuardRails, RunPrintsParticlesSpacingMemoryAndStepsBeforeWork) {
  const Result r = short_run();
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r, "particles at spacing dx = ")) << r.output;
  EXPECT_TRUE(has(r, "(solved for target_count = 2029)")) << r.output;
  EXPECT_TRUE(has(r, "memory about")) << r.output;
  EXPECT_TRUE(has(r, "steps (Courant bound)")) << r.output;
  // The paper's scene is in threshold mode and sets no seed: no note.
  EXPECT_FALSE(has(r, "changes nothing")) << r.output;
  // A seed set in threshold mode is said to change nothing, once.
  const Result seeded = short_run({"--set", "seed=3"});
  ASSERT_EQ(seeded.code, 0) << seeded.output;
  EXPECT_TRUE(has(seeded, "note: seed = 3: changes nothing")) << seeded.output;
  EXPECT_EQ(seeded.output.find("seed = 3"), seeded.output.rfind("seed = 3")) << seeded.output;
  // The run summary calls the energy the solver lost what it is.
  EXPECT_TRUE(has(r, "energy dissipated (E_0 + W_contact - E_end)/E_0")) << r.output;
  EXPECT_FALSE(has(r, "energy drift")) << r.output;
}

TEST_F(CliGuardRails, ARunBeyondTheMemoryLimitIsRefusedBeforeAnyWork) {
  // The disc at dx = 0.1 mm: about 785,000 particles, 1 GB.
  const std::string runs = (dir_ / "runs").string();
  Result r = sphfrac({"run", kDisc, "-o", runs, "--set", "spacing=1e-4", "--memory-limit", "100MB"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "spacing = 0.0001 m")) << r.output;
  EXPECT_TRUE(has(r, "more than the 100 MB given by --memory-limit")) << r.output;
  EXPECT_TRUE(has(r, "--ignore-memory-estimate")) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "runs" / "disc.h5"));
  // The explicit override runs it anyway (here a run that fits, under a limit it exceeds).
  r = short_run({"--memory-limit", "1kB", "--ignore-memory-estimate"});
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST_F(CliGuardRails, UnitSlipsAreFoundBeforeTheRun) {
  // A rock starting inside the plate: exit 2 at load time, naming the overlap.
  Result r = short_run({"--set", "bodies.0.center=[0, 0.03]"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "bodies.0.center = [0, 0.03]: body \"disc\" starts overlapping the plate by"))
      << r.output;
  // Moduli in GPa: a warning naming the key and the unit (the run itself fails at its first steps).
  r = short_run({"--set", "materials.sandstone.bulk_modulus=12.2", "--set",
                 "materials.sandstone.shear_modulus=2.67", "--set", "time.end=1e-8"});
  EXPECT_TRUE(has(r, "warning: materials.sandstone.bulk_modulus = 12.2: outside")) << r.output;
  EXPECT_TRUE(has(r, "moduli are in Pa")) << r.output;
}

TEST_F(CliGuardRails, AnUnwritableSummaryJsonIsFoundBeforeTheRun) {
  const std::string bad = (dir_ / "no" / "such" / "folder" / "summary.json").string();
  const Result r = short_run({"--summary-json", bad});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--summary-json " + bad + ": cannot be written")) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "runs" / "disc.h5")) << r.output;
}

TEST_F(CliGuardRails, AnalysisOutputsLandBesideTheirInputAndTimesOutsideTheRunAreErrors) {
  ASSERT_EQ(short_run().code, 0);
  const std::string h5 = (dir_ / "runs" / "disc.h5").string();
  fs::create_directories(dir_ / "elsewhere");
  // Default output folders beside the run, not in the current folder.
  Result r = sphfrac({"analyze", h5, "--no-plots"}, dir_ / "elsewhere");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "runs" / "disc-analysis" / "summary.json")) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere" / "disc-analysis")) << r.output;
  EXPECT_TRUE(has(r, "1 fragment,")) << r.output;  // the undamaged disc: one piece, singular
  r = sphfrac({"snapshots", h5}, dir_ / "elsewhere");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "runs" / "disc-snapshots")) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere" / "disc-snapshots")) << r.output;

  // Times outside the run (frames at about -0.5, 0.5 and 1.5 us since contact) are errors.
  r = sphfrac({"analyze", h5, "--time", "5", "--output", (dir_ / "a5").string()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "time 5 s is outside the file's snapshots")) << r.output;
  r = sphfrac({"snapshots", h5, "--times", "5", "-o", (dir_ / "s5").string()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "time 5 s is outside the file's snapshots")) << r.output;
  r = sphfrac({"analyze", h5, "--time", "1e-6", "--no-plots", "-o", (dir_ / "a1").string()});
  EXPECT_EQ(r.code, 0) << r.output;  // inside: fine

  // Output folders that cannot be written: exit 2 with the path and the reason.
  const std::string file = (dir_ / "plain-file").string();
  std::ofstream(file) << "x\n";
  for (const auto& cmd : std::vector<std::vector<std::string>>{{"analyze", h5, "--out", file + "/a"},
                                                               {"snapshots", h5, "--out", file + "/s"},
                                                               {"compare", h5, "--output", file + "/c"}}) {
    r = sphfrac(cmd);
    EXPECT_EQ(r.code, 2) << cmd[0] << "\n" << r.output;
    EXPECT_TRUE(has(r, "output folder " + file + "/")) << cmd[0] << "\n" << r.output;
    EXPECT_TRUE(has(r, "cannot create the folder")) << cmd[0] << "\n" << r.output;
  }
}

TEST_F(CliGuardRails, ALammpsDumpWithoutMassesTakesThemFromOptionsTheErrorNames) {
  const std::string dump =
      write("peri.lammpstrj",
            "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n"
            "-0.5 0.5\nITEM: ATOMS id type x y z vx vy vz\n1 1 0.1 0.2 0 1 2 0\n"
            "2 2 0.3 0.4 0 3 4 0\n");
  const std::string out = (dir_ / "a").string();
  Result r = sphfrac({"analyze", dump, "-o", out, "--no-plots"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "give --mass VALUE (kg, every atom), --type-mass TYPE=VALUE for each atom type"))
      << r.output;
  r = sphfrac({"analyze", dump, "-o", out, "--no-plots", "--type-mass", "1=2e-3"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "atom type 2 has no mass")) << r.output;
  r = sphfrac({"analyze", dump, "-o", out, "--no-plots", "--type-mass", "1:2e-3"});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--type-mass 1:2e-3: expected TYPE=VALUE")) << r.output;
  r = sphfrac({"analyze", dump, "-o", out, "--no-plots", "--type-mass", "1=2e-3", "--type-mass", "2=3e-3"});
  EXPECT_EQ(r.code, 0) << r.output;
  r = sphfrac({"analyze", dump, "-o", out, "--no-plots", "--mass", "2e-3"});
  EXPECT_EQ(r.code, 0) << r.output;
}

}  // namespace
