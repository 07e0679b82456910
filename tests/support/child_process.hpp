#pragma once
// Start the sphfrac binary as a child process (its output appended to a log) and wait for it:
// for the tests that kill, stop or race real runs.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace testing_support {

/// Starts `sphfrac args...` with stdout and stderr appended to `log`; returns its pid.
inline pid_t spawn(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::fflush(stdout);  // or the child flushes the parent's buffered lines a second time
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(log.c_str(), "a", stdout);
    std::freopen(log.c_str(), "a", stderr);
    std::vector<char*> argv{const_cast<char*>(SPHFRAC_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(SPHFRAC_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Exit code, or -signal if killed.
inline int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

}  // namespace testing_support
