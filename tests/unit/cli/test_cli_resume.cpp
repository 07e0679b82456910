// `sphfrac run --resume`: a run killed with SIGKILL at random moments (restart data written after
// every step, so many kills land inside a write), then resumed, possibly killed again, and resumed
// to the end, ends with the same final frame and time series, bit for bit, as the run that was
// never interrupted. The kill moments are drawn from a fixed seed, so the test is repeatable.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "analysis/io/read_particles.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/run_files.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;

namespace {
using testing_support::spawn;
using testing_support::wait_for;

const std::string kScene = std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml";

// The paper disc's full physics (damage, plate) at 300 particles through the first 0.25 ms.
std::vector<std::string> run_args(const fs::path& out, const std::string& checkpoint_every) {
  return {"run",
          kScene,
          "-o",
          out.string(),
          "-q",
          "--set",
          "target_count=300",
          "--set",
          "time.end=2.5e-4",
          "--checkpoint-every",
          checkpoint_every};
}

/// Run to the end; or, with a delay, kill -9 after it. Returns the exit code (or -9).
int run(const std::vector<std::string>& args, const fs::path& log, double kill_after_s = -1) {
  const pid_t pid = spawn(args, log);
  if (kill_after_s >= 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(kill_after_s));
    ::kill(pid, SIGKILL);
  }
  return wait_for(pid);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using testing_support::datasets;

/// The last frame file of the run RUN.h5, by name ("000012.h5"; "" if none).
std::string last_frame(const fs::path& run_h5) {
  return testing_support::last_frame_file(run_h5).filename().string();
}

/// The last frame's datasets, raw bytes.
std::vector<std::pair<std::string, std::vector<char>>> final_frame_data(const fs::path& run_h5) {
  return datasets(testing_support::last_frame_file(run_h5), "/");
}

/// The whole time series (concatenated over the frame files and the end record).
std::map<std::string, std::vector<double>> series(const fs::path& run_h5) {
  return analysis::read_timeseries(run_h5.string()).columns;
}

class CliResume : public testing_support::TempDirTest {
 protected:
  CliResume() : TempDirTest("sphfrac_resume_") {}
  const fs::path& dir() const { return dir_; }
};

TEST_F(CliResume, KilledAtRandomMomentsThenResumedEndsBitForBit) {
  const fs::path log = dir() / "log.txt";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(run_args(dir() / "ref", "-1"), log), 0) << read_text(log);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const fs::path ref = dir() / "ref" / "disc.h5";
  const std::string final_frame = last_frame(ref);
  const auto ref_frame = final_frame_data(ref);
  const auto ref_series = series(ref);
  ASSERT_FALSE(ref_frame.empty());
  ASSERT_FALSE(ref_series.at("time").empty());
  EXPECT_FALSE(fs::exists(dir() / "ref" / "disc.restart.h5"));  // a complete run leaves none

  std::mt19937 rng(20261215);
  // Checkpointing every step slows the run (a copy of the run file per step): kills up to 3x the
  // uninterrupted wall time still land inside it.
  std::uniform_real_distribution<double> moment(0.05 * wall, 3.0 * wall);
  for (int trial = 0; trial < 3; ++trial) {
    const fs::path out = dir() / ("cut" + std::to_string(trial)), h5 = out / "disc.h5";
    int code = run(run_args(out, "0"), log, moment(rng));
    int kills = code == -SIGKILL ? 1 : 0;
    // Resume (the first resume is killed too, at another random moment) until the run completes.
    for (int attempt = 0; code != 0 && attempt < 20; ++attempt) {
      if (!fs::exists(out / "disc.restart.h5")) {  // killed before the first checkpoint: start again
        code = run(run_args(out, "0"), log);
        continue;
      }
      code = run({"run", "--resume", h5.string(), "-q", "--checkpoint-every", "0"}, log,
                 kills == 1 ? moment(rng) : -1.0);
      if (code == -SIGKILL) ++kills;
    }
    ASSERT_EQ(code, 0) << "trial " << trial << "\n" << read_text(log);
    std::printf("trial %d: killed %d time(s)\n", trial, kills);
    EXPECT_EQ(last_frame(h5), final_frame);
    EXPECT_TRUE(final_frame_data(h5) == ref_frame) << "trial " << trial << ": final frame differs";
    EXPECT_TRUE(series(h5) == ref_series) << "trial " << trial << ": time series differs";
    EXPECT_FALSE(fs::exists(out / "disc.restart.h5"));
  }
}

TEST_F(CliResume, MissingRestartDataIsAClearErrorWithExitCode2) {
  const fs::path log = dir() / "log.txt";
  ASSERT_EQ(run(run_args(dir(), "-1"), log), 0) << read_text(log);
  std::ofstream(log, std::ios::trunc).close();
  EXPECT_EQ(run({"run", "--resume", (dir() / "disc.h5").string()}, log), 2);
  const std::string text = read_text(log);
  EXPECT_NE(text.find("disc.restart.h5"), std::string::npos) << text;
  EXPECT_NE(text.find("no such file"), std::string::npos) << text;
}

// A run stopped by SIGTERM (restart data only at the stop), for the two tests below.
int stop_with_sigterm(const fs::path& dir, const fs::path& log) {
  auto args = run_args(dir, "-1");  // no periodic checkpoints: only the stop's
  args[8] = "time.end=2e-3";        // long enough to be running when the signal comes
  const pid_t pid = spawn(args, log);
  for (int i = 0; i < 400 && !fs::exists(dir / "disc.h5"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(pid, SIGTERM);
  return wait_for(pid);
}

TEST_F(CliResume, SigtermStopThenResumeEndsBitForBit) {
  const fs::path log = dir() / "log.txt";
  auto ref_args = run_args(dir() / "ref", "-1");
  ref_args[8] = "time.end=2e-3";
  ASSERT_EQ(run(ref_args, log), 0) << read_text(log);
  const fs::path ref = dir() / "ref" / "disc.h5";
  const int code = stop_with_sigterm(dir(), log);
  ASSERT_EQ(code, 128 + SIGTERM) << read_text(log);
  ASSERT_TRUE(fs::exists(dir() / "disc.restart.h5"));
  EXPECT_EQ(run({"run", "--resume", (dir() / "disc.h5").string(), "-q"}, log), 0) << read_text(log);
  const std::string resumed = read_text(log);
  EXPECT_NE(resumed.find("resumed from its restart data"), std::string::npos);
  // Its throughput counts the steps it made, not the steps before the stop: "N steps (M of them in
  // this run)" with 0 < M < N.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(resumed, m, std::regex(R"((\d+) steps \((\d+) of them in this run\))")))
      << resumed;
  const long total = std::stol(m[1]), made = std::stol(m[2]);
  EXPECT_GT(made, 0);
  EXPECT_LT(made, total);
  // The stop wrote an extra row and frame for the user; the resumed run replaced them.
  const std::string final_frame = last_frame(ref);
  EXPECT_EQ(last_frame(dir() / "disc.h5"), final_frame);
  EXPECT_TRUE(final_frame_data(dir() / "disc.h5") == final_frame_data(ref));
  EXPECT_TRUE(series(dir() / "disc.h5") == series(ref));
}

TEST_F(CliResume, DamagedRestartDataIsRefusedAndTheRunFileKept) {
  const fs::path log = dir() / "log.txt", h5 = dir() / "disc.h5", restart = dir() / "disc.restart.h5";
  ASSERT_EQ(stop_with_sigterm(dir(), log), 128 + SIGTERM) << read_text(log);
  const std::string frame_before = last_frame(h5);
  // solver.time becomes an array of four values: a reader that trusts the shape writes past one double.
  {
    const hid_t f = H5Fopen(restart.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t g = H5Gopen2(f, "/restart", H5P_DEFAULT);
    H5Adelete(g, "solver.time");
    const hsize_t four = 4;
    const double values[4] = {1, 2, 3, 4};
    const hid_t space = H5Screate_simple(1, &four, nullptr);
    const hid_t a = H5Acreate2(g, "solver.time", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, values);
    H5Aclose(a), H5Sclose(space), H5Gclose(g), H5Fclose(f);
  }
  std::ofstream(log, std::ios::trunc).close();
  EXPECT_EQ(run({"run", "--resume", h5.string(), "-q"}, log), 2);
  EXPECT_NE(read_text(log).find("solver.time is not a single value"), std::string::npos) << read_text(log);
  EXPECT_EQ(last_frame(h5), frame_before);  // the run file was not touched
  // A restart file written by another build is refused as well.
  {
    const hid_t f = H5Fopen(restart.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gopen2(f, "/restart", H5P_DEFAULT);
    H5Adelete(g, "solver.time");
    const hid_t space = H5Screate(H5S_SCALAR);
    const double t = 1e-4;
    const hid_t a = H5Acreate2(g, "solver.time", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, &t);
    H5Aclose(a);
    H5Adelete(g, "run.version");
    H5Sclose(space), H5Gclose(g), H5Fclose(f);
  }
  std::ofstream(log, std::ios::trunc).close();
  EXPECT_EQ(run({"run", "--resume", h5.string(), "-q"}, log), 2);
  EXPECT_NE(read_text(log).find("resume with the build that started the run"), std::string::npos)
      << read_text(log);
  EXPECT_EQ(last_frame(h5), frame_before);
}

}  // namespace
