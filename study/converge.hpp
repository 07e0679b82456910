#pragma once
// sphfrac converge: run one scene at several resolutions (and seeds), measure each run and write
// the convergence study (analysis/convergence). Every scene is loaded and validated before the
// first run, so bad input costs nothing.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "analysis/convergence/study.hpp"
#include "analysis/report/analysis_options.hpp"

namespace study {

struct ConvergeOptions {
  std::string scene;
  std::vector<double> spacings;               ///< either spacings (m) ...
  std::vector<long> counts;                   ///< ... or particle counts in the first body (target_count)
  std::vector<std::uint64_t> seeds;           ///< empty: the scene's own seed
  std::filesystem::path out = "convergence";  ///< the study; runs go to out/runs
  std::vector<std::string> overrides;         ///< --set key=value, applied to every run
  std::map<std::string, double> exact;        ///< exact answers by quantity key
  analysis::AnalysisOptions analysis;
  bool reuse = false;  ///< keep a run whose file and record match the scene it would run
  bool plots = true;
  std::string command;                          ///< the command line, for the report
  std::function<void(const std::string&)> log;  ///< one line per event; may be empty
};

struct ConvergeResult {
  analysis::convergence::Study study;
  std::filesystem::path report;  ///< out/convergence.md
  int runs_made = 0, runs_reused = 0, runs_failed = 0;
};

/// Throws std::invalid_argument for bad options and sim::SceneError for a bad scene, both before
/// any run. A run the solver stops is reported and left out; if none completes, throws
/// std::runtime_error.
ConvergeResult run_convergence(const ConvergeOptions& options);

}  // namespace study
