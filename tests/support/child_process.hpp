#pragma once
// Start the sphfrac binary as a child process (its output appended to a log) and wait for it:
// for the tests that kill, stop or race real runs.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace testing_support {

/// What a sphfrac command printed (stdout and stderr) and its exit code.
struct Result {
  int code = -1;
  std::string output;
};

/// s as one single-quoted shell word.
inline std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs `sphfrac args...` to its end in the folder `cwd` (the current one when empty).
inline Result sphfrac(const std::vector<std::string>& args, const std::filesystem::path& cwd = {}) {
  std::string cmd = cwd.empty() ? std::string() : "cd " + quote(cwd.string()) + " && ";
  cmd += quote(SPHFRAC_BINARY);
  for (const auto& a : args) cmd += ' ' + quote(a);
  cmd += " 2>&1 < /dev/null";
  Result r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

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
