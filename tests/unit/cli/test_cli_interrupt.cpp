// `sphfrac run` stopped by SIGTERM or SIGINT ends cleanly: exit code 128 + signal and a run file
// that reads completely, its last frame at the time reached.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <vector>

#include "analysis/io/read_particles.hpp"

namespace fs = std::filesystem;

namespace {

// A run far longer than the test waits: a small disc in free flight for one second.
const char* kLongScene =
    "spacing = 0.005\nterms = [\"continuity\", \"elasticity\", \"artificial_viscosity\"]\n"
    "[materials.glass]\ndensity = 2500\nbulk_modulus = 40e9\nshear_modulus = 30e9\n"
    "[[bodies]]\nmaterial = \"glass\"\nshape = \"disc\"\nradius = 0.03\nvelocity = [0, -1]\n"
    "[time]\nend = 1.0\n[output]\nevery = 0.1\nfields = [\"velocity\", \"damage\"]\n";

void stop_run_with(int sig) {
  const fs::path dir = fs::temp_directory_path() /
                       ("sphfrac_interrupt_" + std::to_string(::getpid()) + "_" + std::to_string(sig));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = dir / "long.toml", h5 = dir / "out" / "long.h5";
  std::ofstream(scene) << kLongScene;
  const std::string out = (dir / "out").string(), log = (dir / "log.txt").string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    ::execl(SPHFRAC_BINARY, SPHFRAC_BINARY, "run", scene.c_str(), "-o", out.c_str(), "-q", nullptr);
    ::_exit(127);
  }
  // Wait for the first frame to be on disk (the run is then inside its step loop), then a little.
  for (int i = 0; i < 600 && !fs::exists(h5); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(::kill(pid, sig), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  std::ifstream in(log);
  const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << "\n" << output;
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig) << output;
  EXPECT_NE(output.find(sig == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM"), std::string::npos)
      << output;

  const auto meta = analysis::read_run_meta(h5.string());
  ASSERT_GE(meta.frames.size(), 2u);  // the initial frame and the one at the stop
  const double t_stop = meta.frames.back().time;
  EXPECT_GT(t_stop, 0.0);
  EXPECT_LT(t_stop, 1.0);
  const auto p = analysis::read_particles(h5.string());
  EXPECT_GT(p.size(), 100u);
  const auto ts = analysis::read_timeseries(h5.string());
  ASSERT_FALSE(ts.columns.at("time").empty());
  EXPECT_EQ(ts.columns.at("time").back(), t_stop);  // the last row is the stop state too
  fs::remove_all(dir);
}

// `sphfrac run` of the paper disc at 300 particles into a fresh `dir`, its output silenced and
// no restart data, with `extra` options; returns the child's pid (negative if fork failed).
pid_t start_small_disc_run(const fs::path& dir, const std::vector<std::string>& extra) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::string> args{SPHFRAC_BINARY,
                                "run",
                                std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml",
                                "-o",
                                dir.string(),
                                "-q",
                                "--set",
                                "target_count=300",
                                "--checkpoint-every",
                                "-1"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(SPHFRAC_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

TEST(CliInterrupt, SigtermEndsTheRunWithAValidFile) { stop_run_with(SIGTERM); }

// kill -9 at random moments of a run that writes a frame every few steps: the files it leaves always
// read, up to the last frame whose file was renamed into place (every file is written under a
// temporary name, fsync'ed and renamed, never modified afterwards). With the single run file of
// format 1, about 1 in 150 such kills left a file HDF5 could not open or whose reading crashed.
// SPHFRAC_KILL_TRIALS sets the number of kills (default 8; `ctest -L kill_long` makes 1,000).
TEST(CliInterrupt, KillDuringFrameWritesLeavesAReadableFile) {
  const fs::path dir = fs::temp_directory_path() / ("sphfrac_kill_frames_" + std::to_string(::getpid()));
  const char* env = std::getenv("SPHFRAC_KILL_TRIALS");
  const int trials = env ? std::max(1, std::atoi(env)) : 8;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> ms(100, 700);
  int killed = 0, with_frames = 0, unreadable = 0;
  for (int trial = 0; trial < trials; ++trial) {
    // 1 ms of physical time runs for well over a second (0.2 ms took 0.33 s on 2026-12-17, so
    // kills at up to 0.7 s had begun to land after the end): every kill falls mid-run.
    const pid_t pid = start_small_disc_run(dir, {"--set", "time.end=1e-3", "--set", "output.every=2e-6"});
    ASSERT_GE(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(ms(rng)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) ++killed;
    const std::string h5 = (dir / "disc.h5").string();
    if (!fs::exists(h5)) continue;  // killed before the head file was in place
    try {
      const auto meta = analysis::read_run_meta(h5);
      analysis::read_timeseries(h5);
      if (meta.frames.empty()) continue;
      ++with_frames;
      EXPECT_GT(analysis::read_particles(h5).size(), 100u) << "trial " << trial;
    } catch (const std::exception& e) {
      ++unreadable;
      ADD_FAILURE() << "trial " << trial << ": " << e.what();
    }
  }
  std::printf("%d trials, %d killed mid-run, %d left frames, %d unreadable\n", trials, killed, with_frames,
              unreadable);
  EXPECT_GT(killed, trials / 2);  // most trials really were killed mid-run
  fs::remove_all(dir);
}
// kill -9 the moment the run file appears (polled without pause): the file is created under a
// staging name and renamed once its header is on disk, so it reads even then. Before, 20 of 20
// such kills left a file with no HDF5 signature (and under ASan a random kill now and then did).
TEST(CliInterrupt, KillTheMomentTheRunFileAppearsLeavesAReadableFile) {
  const fs::path dir = fs::temp_directory_path() / ("sphfrac_kill_appear_" + std::to_string(::getpid()));
  const std::string h5 = (dir / "disc.h5").string();
  for (int trial = 0; trial < 4; ++trial) {
    const pid_t pid = start_small_disc_run(dir, {});
    ASSERT_GE(pid, 0);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(h5) && ::waitpid(pid, &status, WNOHANG) == 0 &&
           std::chrono::steady_clock::now() < deadline) {
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(fs::exists(h5)) << "trial " << trial << ": the run ended without a file";
    EXPECT_NO_THROW(analysis::read_run_meta(h5)) << "trial " << trial;
  }
  fs::remove_all(dir);
}

TEST(CliInterrupt, SigintEndsTheRunWithAValidFile) { stop_run_with(SIGINT); }
