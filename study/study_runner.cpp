#include "study/study_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "analysis/io/read_particles.hpp"
#include "sim/run.hpp"

extern char** environ;

namespace study {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path h5_of(const StudyFile& s, const Case& c) { return case_dir(s, c) / "run.h5"; }

double summary_wall(const fs::path& json) {
  try {
    std::ifstream in(json);
    return nlohmann::json::parse(in).at("wall_seconds").get<double>();
  } catch (const std::exception&) {
    return 0;
  }
}

std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \r\t") != std::string::npos) last = line;
  const auto cr = last.rfind('\r');
  return cr == std::string::npos ? last : last.substr(cr + 1);
}

pid_t start(const RunnerOptions& o, const StudyFile& s, const Case& c) {
  const fs::path dir = case_dir(s, c);
  fs::create_directories(dir);
  std::vector<std::string> args{o.binary.string(), "run", s.base.string()};
  for (const auto& ov : run_overrides(s, c)) args.insert(args.end(), {"--set", ov});
  args.insert(args.end(), {"-q", "--overwrite", "--summary-json", (dir / "summary.json").string()});
  // Parallel runs share the cores: one thread each, or they would fight over them.
  if (o.jobs > 1) args.insert(args.end(), {"--threads", "1"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (dir / "run.log").string();
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", args[0], std::strerror(err)));
  return pid;
}

// What a child's exit left behind.
CaseRun outcome(const fs::path& h5, int status) {
  CaseRun r;
  r.h5 = h5;
  r.wall_seconds = summary_wall(h5.parent_path() / "summary.json");
  analysis::RunEndRecord end;
  try {
    end = analysis::read_run_end(h5.string());
  } catch (const std::exception& e) {
    r.message = e.what();
  }
  if (end.completed()) {
    r.status = CaseStatus::kMade;
  } else if (end.recorded && end.status == "stopped") {
    r.status = CaseStatus::kStopped;
    r.message = end.summary();
  } else {
    r.status = CaseStatus::kFailed;
    const std::string code = WIFEXITED(status) ? fmt::format("exit code {}", WEXITSTATUS(status))
                                               : fmt::format("signal {}", WTERMSIG(status));
    r.message = fmt::format("{}: {}", code, last_line(h5.parent_path() / "run.log"));
  }
  return r;
}

std::string duration(double s) {
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.0f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

}  // namespace

const char* to_string(CaseStatus s) {
  switch (s) {
    case CaseStatus::kMade:
      return "made";
    case CaseStatus::kReused:
      return "reused";
    case CaseStatus::kStopped:
      return "stopped";
    case CaseStatus::kFailed:
      return "failed";
  }
  return "?";
}

std::optional<CaseRun> finished_run(const fs::path& h5, const sim::Scene& scene) {
  std::error_code ec;
  if (!fs::exists(h5, ec)) return std::nullopt;
  try {
    const auto meta = analysis::read_run_meta(h5.string(), false);
    // Same resolved scene and same code, as converge's reuse: another build may have other physics.
    if (meta.scene_toml != scene.toml_text || meta.version != sim::version_string()) return std::nullopt;
    const auto end = analysis::read_run_end(h5.string());
    if (!end.recorded || (end.status != "completed" && end.status != "stopped")) return std::nullopt;
    CaseRun r;
    r.h5 = h5;
    r.status = end.completed() ? CaseStatus::kReused : CaseStatus::kStopped;
    r.message = end.completed() ? "" : end.summary();
    r.wall_seconds = summary_wall(h5.parent_path() / "summary.json");
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable: run it again
  }
}

std::vector<CaseRun> run_cases(const StudyFile& s, const CasePlan& plan,
                               const std::vector<sim::Scene>& scenes, const RunnerOptions& o) {
  const std::size_t total = plan.cases.size();
  std::vector<CaseRun> runs(total);
  std::vector<std::size_t> todo;
  std::size_t done = 0, failed = 0;
  for (std::size_t i = 0; i < total; ++i)
    if (auto kept = finished_run(h5_of(s, plan.cases[i]), scenes[i])) {
      runs[i] = *kept;
      ++(kept->usable() ? done : failed);
    } else {
      todo.push_back(i);
    }
  auto say = [&](const std::string& line) {
    if (o.log) o.log(line);
  };
  if (done + failed > 0)
    say(fmt::format("{} of {} cases reused from earlier runs ({} of them stopped)", done + failed, total,
                    failed));
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  double made_seconds = 0;
  int made = 0;
  const int jobs = std::max(1, o.jobs);
  auto progress = [&](const std::string& what) {
    const std::size_t left = total - done - failed;
    const std::string eta =
        made > 0 ? "ETA " + duration(made_seconds / made * double(left) / jobs) : "ETA after the first case";
    say(fmt::format("{} done, {} running, {} failed, {} total; {}{}", done, running.size(), failed, total,
                    eta, what.empty() ? "" : " | " + what));
  };
  std::size_t next = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && running.size() < std::size_t(jobs)) {
      const std::size_t i = todo[next++];
      running[start(o, s, plan.cases[i])] = {i, Clock::now()};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not ours
    const auto [i, began] = it->second;
    running.erase(it);
    runs[i] = outcome(h5_of(s, plan.cases[i]), status);
    const double took = std::chrono::duration<double>(Clock::now() - began).count();
    made_seconds += took, ++made;
    ++(runs[i].usable() ? done : failed);
    progress(fmt::format("{} {} ({:.1f} s){}", plan.cases[i].name, to_string(runs[i].status), took,
                         runs[i].message.empty() ? "" : ": " + runs[i].message));
  }
  return runs;
}

}  // namespace study
