#pragma once
// Runs a study's cases: each as a child process `sphfrac run BASE --set ... -q --overwrite`
// writing into its own folder, up to `jobs` at once. A case whose run file holds the same resolved
// scene, was written by the same build and has an end record is reused, so a killed study goes on
// where it stopped (an unfinished run is started again).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"
#include "study/study_cases.hpp"

namespace study {

enum class CaseStatus { kMade, kReused, kStopped, kFailed };
const char* to_string(CaseStatus s);

struct CaseRun {
  CaseStatus status = CaseStatus::kFailed;
  double wall_seconds = 0;  ///< the run's own (from its summary), 0 when unknown
  std::string message;      ///< why a case stopped or failed
  std::filesystem::path h5;
  bool usable() const { return status == CaseStatus::kMade || status == CaseStatus::kReused; }
};

struct RunnerOptions {
  std::filesystem::path binary;                 ///< the sphfrac executable to start
  int jobs = 1;                                 ///< processes at once; above 1 each run gets --threads 1
  std::function<void(const std::string&)> log;  ///< one line per event, may be empty
};

/// A finished run of `scene` in `h5` made by this build, if there is one: kReused, or kStopped
/// when a health check ended it (running it again would stop it again).
std::optional<CaseRun> finished_run(const std::filesystem::path& h5, const sim::Scene& scene);

/// One entry per case, in plan order. Never throws for a case that fails: it is reported.
std::vector<CaseRun> run_cases(const StudyFile& study, const CasePlan& plan,
                               const std::vector<sim::Scene>& scenes, const RunnerOptions& options);

}  // namespace study
