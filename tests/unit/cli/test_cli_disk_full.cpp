// A run whose output cannot grow (a full disk, simulated with RLIMIT_FSIZE: writes past the limit
// fail with EFBIG, as they fail with ENOSPC on a full disk) stops with exit code 2 and a message
// naming the file it could not write, and the run still reads, up to the last frame written before
// the failure. The limit (70 kB) holds the first frame file (one time-series row, about 57 kB) but
// not the second (a frame plus the few hundred rows since the first).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/io/read_particles.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;

namespace {

class CliDiskFull : public testing_support::TempDirTest {
 protected:
  CliDiskFull() : TempDirTest("sphfrac_disk_full_") {}
};

TEST_F(CliDiskFull, RunStopsWithThePathAndKeepsItsFrames) {
  const std::string scene = std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml";
  const fs::path log = dir_ / "log.txt", h5 = dir_ / "out" / "disc.h5";
  fs::create_directories(dir_ / "out");
  std::fflush(stdout);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG instead of killing
    const rlimit limit{70 * 1024, 70 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::execl(SPHFRAC_BINARY, SPHFRAC_BINARY, "run", scene.c_str(), "-o", (dir_ / "out").c_str(), "-q", "--set",
            "target_count=300", "--set", "time.end=2.5e-4", "--set", "output.every=1e-4",
            "--checkpoint-every", "-1", nullptr);
    ::_exit(127);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << "signal " << WTERMSIG(status) << "\n" << text;
  EXPECT_EQ(WEXITSTATUS(status), 2) << text;
  EXPECT_NE(text.find("output error"), std::string::npos) << text;
  EXPECT_NE(text.find((dir_ / "out" / "disc.frames" / "000001.h5").string()), std::string::npos) << text;
  EXPECT_NE(text.find("disk full"), std::string::npos) << text;
  // What was written before the failure reads back; nothing half-written is left.
  const auto meta = analysis::read_run_meta(h5.string());
  EXPECT_EQ(meta.frames.size(), 1u);
  for (const auto& entry : fs::directory_iterator(dir_ / "out" / "disc.frames"))
    EXPECT_EQ(entry.path().extension(), ".h5") << entry.path();
  EXPECT_GT(analysis::read_particles(h5.string()).size(), 100u);
  std::printf("disk full after %zu frames: %s", meta.frames.size(),
              text.substr(text.find("output error")).c_str());
}

}  // namespace
