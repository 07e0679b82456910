#pragma once
// sphfrac study: read the study file, validate every case's scene, run the cases (reusing the
// finished ones), analyse each run and write the study report (analysis/report/study_report).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "study/study_cases.hpp"
#include "study/study_file.hpp"
#include "study/study_runner.hpp"

namespace study {

struct StudyOptions {
  std::filesystem::path file;                ///< the study file
  std::optional<std::filesystem::path> out;  ///< overrides the file's `out`
  std::filesystem::path binary;              ///< sphfrac executable for the runs
  int jobs = 1;
  bool dry_run = false;  ///< list the cases, run nothing
  bool plots = true;
  std::string command;                          ///< for the report
  std::function<void(const std::string&)> log;  ///< progress lines; may be empty
};

struct StudyOutcome {
  CasePlan plan;
  std::vector<CaseRun> runs;     ///< empty for a dry run
  std::filesystem::path report;  ///< out/study.md
  int made = 0, reused = 0, stopped = 0, failed = 0;
};

/// Throws StudyFileError or sim::SceneError before any run; std::runtime_error when no case
/// completes.
StudyOutcome run_study(const StudyOptions& options);

}  // namespace study
