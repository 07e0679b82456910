// One writer per output and no lost work (issues 17 and 19): a second run of an output that is
// being written stops at once naming the holder; a lock left by a dead run is taken over with a
// note; rerunning a finished run says it replaces it; an unfinished run's restart data is never
// thrown away without --overwrite; --resume of a missing run file says so; output.name stays
// inside the output folder; runs side by side equal the run made alone; the end record says how
// each run ended.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "analysis/io/read_particles.hpp"
#include "sim/io/run_layout.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/run_files.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;

namespace {
using testing_support::spawn;
using testing_support::wait_for;

const std::string kScene = std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml";

std::vector<std::string> disc_args(const fs::path& out, const std::string& end = "2e-4") {
  return {"run",
          kScene,
          "-o",
          out.string(),
          "-q",
          "--set",
          "target_count=300",
          "--set",
          "time.end=" + end,
          "--checkpoint-every",
          "-1"};
}

struct Result {
  int code;
  std::string output;
};

Result run(const std::vector<std::string>& args, const fs::path& log) {
  std::ofstream(log, std::ios::trunc).close();
  const int code = wait_for(spawn(args, log));
  return {code, testing_support::read_bytes(log)};
}

// Waits until `path` exists (at most 60 s).
bool wait_for_file(const fs::path& path) {
  for (int i = 0; i < 6000 && !fs::exists(path); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return fs::exists(path);
}

class CliOutputGuard : public testing_support::TempDirTest {
 protected:
  CliOutputGuard() : TempDirTest("sphfrac_guard_") {}
};

}  // namespace

TEST_F(CliOutputGuard, ASecondRunOfTheSameOutputStopsAtOnceNamingTheHolder) {
  const fs::path out = dir_ / "out", log1 = dir_ / "first.txt", log2 = dir_ / "second.txt";
  const pid_t first = spawn(disc_args(out, "2e-2"), log1);  // runs far longer than this test
  ASSERT_TRUE(wait_for_file(out / "disc.frames" / "000000.h5")) << testing_support::read_bytes(log1);
  const auto frames_before = sim::io::list_frame_files(out / "disc.h5").size();
  const auto t0 = std::chrono::steady_clock::now();
  const Result second = run(disc_args(out), log2);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(second.code, 2) << second.output;
  EXPECT_NE(second.output.find("another run is writing this output"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("pid " + std::to_string(first)), std::string::npos) << second.output;
  EXPECT_LT(seconds, 5.0) << "the second run did work before it stopped";
  const Result resume = run({"run", "--resume", (out / "disc.h5").string(), "-q"}, log2);
  EXPECT_EQ(resume.code, 2) << resume.output;
  EXPECT_NE(resume.output.find("pid " + std::to_string(first)), std::string::npos) << resume.output;
  // The first run is unharmed: it goes on writing frames, and ends cleanly on SIGTERM.
  EXPECT_GE(sim::io::list_frame_files(out / "disc.h5").size(), frames_before);
  ::kill(first, SIGTERM);
  EXPECT_EQ(wait_for(first), 128 + SIGTERM) << testing_support::read_bytes(log1);
  EXPECT_FALSE(fs::exists(out / "disc.lock"));  // released and removed at the end
  const auto end = analysis::read_run_end((out / "disc.h5").string());
  EXPECT_TRUE(end.recorded);
  EXPECT_EQ(end.status, "interrupted");
  EXPECT_EQ(end.reason, "SIGTERM");
}

TEST_F(CliOutputGuard, ALockLeftByADeadRunIsTakenOverWithANote) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "disc.lock") << "pid 999999 on host gone\n";  // no process holds its flock
  const Result r = run(disc_args(out), dir_ / "log.txt");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("took over the lock"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pid 999999 on host gone"), std::string::npos) << r.output;
  EXPECT_TRUE(analysis::read_run_end((out / "disc.h5").string()).completed());
}

TEST_F(CliOutputGuard, RerunningAFinishedRunReplacesItAndSaysSoInOneLine) {
  const fs::path out = dir_ / "out";
  const Result first = run(disc_args(out, "2e-4"), dir_ / "log.txt");
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_EQ(first.output.find("replacing"), std::string::npos) << first.output;
  const auto frames_long = sim::io::list_frame_files(out / "disc.h5").size();
  const Result second = run(disc_args(out, "5e-5"), dir_ / "log.txt");  // a shorter run: fewer frames
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("note: replacing the earlier run in " + (out / "disc.h5").string()),
            std::string::npos)
      << second.output;
  const auto meta = analysis::read_run_meta((out / "disc.h5").string());
  EXPECT_LT(meta.frames.size(), frames_long);  // none of the old run's frames is left
  EXPECT_EQ(meta.frames.size(), sim::io::list_frame_files(out / "disc.h5").size());
  EXPECT_NEAR(meta.frames.back().time, 5e-5, 1e-12);
}

TEST_F(CliOutputGuard, AnUnfinishedRunIsNotThrownAway) {
  const fs::path out = dir_ / "out", log = dir_ / "log.txt";
  const pid_t pid = spawn(disc_args(out, "2e-2"), log);
  ASSERT_TRUE(wait_for_file(out / "disc.frames" / "000001.h5")) << testing_support::read_bytes(log);
  ::kill(pid, SIGTERM);
  ASSERT_EQ(wait_for(pid), 128 + SIGTERM) << testing_support::read_bytes(log);
  ASSERT_TRUE(fs::exists(out / "disc.restart.h5"));
  const auto restart_bytes = testing_support::read_bytes(out / "disc.restart.h5");
  const Result again = run(disc_args(out), log);
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("unfinished run"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_EQ(testing_support::read_bytes(out / "disc.restart.h5"), restart_bytes);       // untouched
  EXPECT_EQ(analysis::read_run_end((out / "disc.h5").string()).status, "interrupted");  // the run too
  auto args = disc_args(out);
  args.push_back("--overwrite");
  const Result overwritten = run(args, log);
  EXPECT_EQ(overwritten.code, 0) << overwritten.output;
  EXPECT_FALSE(fs::exists(out / "disc.restart.h5"));
  EXPECT_TRUE(analysis::read_run_end((out / "disc.h5").string()).completed());
}

TEST_F(CliOutputGuard, ResumeOfAMissingRunFileSaysTheRunFileIsMissing) {
  const Result r = run({"run", "--resume", (dir_ / "nowhere" / "disc.h5").string()}, dir_ / "log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("the run file is missing"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((dir_ / "nowhere" / "disc.h5").string()), std::string::npos) << r.output;
}

TEST_F(CliOutputGuard, OutputNameIsAFileStem) {
  const fs::path out = dir_ / "inner" / "out";
  for (const std::string name : {"../escaped", "sub/run", "..", "a\\\\b"}) {
    auto args = disc_args(out);
    args.insert(args.end(), {"--set", "output.name=\"" + name + "\""});
    const Result r = run(args, dir_ / "log.txt");
    EXPECT_EQ(r.code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find("output.name"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("file stem"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "inner" / "escaped.h5"));
  EXPECT_FALSE(fs::exists(out / "sub"));
}

TEST_F(CliOutputGuard, TheEndRecordSaysARunCompleted) {
  const fs::path out = dir_ / "out";
  const Result r = run(disc_args(out), dir_ / "log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto end = analysis::read_run_end((out / "disc.h5").string());
  EXPECT_TRUE(end.completed());
  EXPECT_NEAR(end.time, 2e-4, 1e-12);
  EXPECT_NE(end.summary().find("completed"), std::string::npos);
  // Removing it is what a kill leaves: the run then counts as unfinished.
  fs::remove(sim::io::end_record_path(out / "disc.h5"));
  const auto none = analysis::read_run_end((out / "disc.h5").string());
  EXPECT_FALSE(none.recorded);
  EXPECT_NE(none.summary().find("unfinished"), std::string::npos);
}

// Runs started at once, each into its own folder, each equal the same run made alone, bit for bit
// (frames and time series). SPHFRAC_CONCURRENT_RUNS sets how many (default 2; `ctest -L load`: 8),
// SPHFRAC_CONCURRENT_PARTICLES the disc's particles (default 300; `ctest -L load`: the paper's
// 2,029, where the thread tuner chooses between 1 and 2 threads step by step).
TEST(CliConcurrent, RunsAtOnceEqualTheRunAlone) {
  const fs::path dir = fs::temp_directory_path() / ("sphfrac_concurrent_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const char* env = std::getenv("SPHFRAC_CONCURRENT_RUNS");
  const int n = env ? std::max(2, std::atoi(env)) : 2;
  const char* particles = std::getenv("SPHFRAC_CONCURRENT_PARTICLES");
  auto args = [&](const fs::path& out) {
    auto a = disc_args(out, "1.5e-4");
    a[6] = std::string("target_count=") + (particles ? particles : "300");
    a.insert(a.end(), {"--threads", "0"});
    return a;
  };
  ASSERT_EQ(run(args(dir / "alone"), dir / "alone.txt").code, 0)
      << testing_support::read_bytes(dir / "alone.txt");
  const fs::path ref = dir / "alone" / "disc.h5";
  std::vector<pid_t> pids;
  for (int k = 0; k < n; ++k) pids.push_back(spawn(args(dir / ("run" + std::to_string(k))), dir / "log.txt"));
  for (int k = 0; k < n; ++k) EXPECT_EQ(wait_for(pids[k]), 0) << "run " << k;
  const auto ref_frames = sim::io::list_frame_files(ref);
  const auto ref_series = analysis::read_timeseries(ref.string()).columns;
  for (int k = 0; k < n; ++k) {
    const fs::path h5 = dir / ("run" + std::to_string(k)) / "disc.h5";
    const auto frames = sim::io::list_frame_files(h5);
    ASSERT_EQ(frames.size(), ref_frames.size()) << "run " << k;
    for (std::size_t f = 0; f < frames.size(); ++f)
      EXPECT_TRUE(testing_support::datasets(frames[f].second, "/") ==
                  testing_support::datasets(ref_frames[f].second, "/"))
          << "run " << k << " frame " << f;
    EXPECT_TRUE(analysis::read_timeseries(h5.string()).columns == ref_series) << "run " << k;
  }
  fs::remove_all(dir);
}

// How the run ended heads analyze's output, report.md and summary.json; compare refuses a run that
// did not complete unless --allow-unfinished, and marks it.
TEST_F(CliOutputGuard, ReportsSayHowTheRunEndedAndCompareRefusesAnUnfinishedRun) {
  const fs::path out = dir_ / "out", log = dir_ / "log.txt", h5 = out / "disc.h5";
  const pid_t pid = spawn(disc_args(out, "2e-2"), log);
  ASSERT_TRUE(wait_for_file(out / "disc.frames" / "000002.h5")) << testing_support::read_bytes(log);
  ::kill(pid, SIGTERM);
  ASSERT_EQ(wait_for(pid), 128 + SIGTERM) << testing_support::read_bytes(log);

  const Result analyze = run({"analyze", h5.string(), "-o", (dir_ / "an").string(), "--no-plots"}, log);
  ASSERT_EQ(analyze.code, 0) << analyze.output;
  EXPECT_EQ(
      analyze.output.find("sphfrac analyze: " + h5.string() + ": how the run ended: interrupted by SIGTERM"),
      0u)
      << analyze.output;
  const std::string report = testing_support::read_bytes(dir_ / "an" / "report.md");
  EXPECT_NE(report.find("**The run did not complete.** How the run ended: interrupted by SIGTERM"),
            std::string::npos)
      << report.substr(0, 400);
  const std::string summary = testing_support::read_bytes(dir_ / "an" / "summary.json");
  EXPECT_NE(summary.find("\"run_end\""), std::string::npos);
  EXPECT_NE(summary.find("interrupted by SIGTERM"), std::string::npos);

  const Result refused = run({"compare", h5.string(), "-o", (dir_ / "cmp").string(), "--no-plots"}, log);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("did not complete"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--allow-unfinished"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(dir_ / "cmp" / "comparison.md"));
  const Result allowed =
      run({"compare", h5.string(), "-o", (dir_ / "cmp").string(), "--no-plots", "--allow-unfinished"}, log);
  EXPECT_EQ(allowed.code, 0) << allowed.output;
  EXPECT_NE(testing_support::read_bytes(dir_ / "cmp" / "comparison.md").find("**unfinished**"),
            std::string::npos);
}
