#pragma once
// The per-shape comparison: each run side by side, the paper's values beside the paper cases.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/report/analysis_result.hpp"
#include "analysis/report/load_snapshot.hpp"
#include "analysis/report/paper_values.hpp"
#include "analysis/statistics/crack_orientation.hpp"

namespace analysis {

struct ComparedRun {
  std::string name;  ///< file stem, for the tables (it selects nothing)
  AnalysisResult result;
  std::optional<CrackOrientation> cracks;  ///< at cracks_time
  double cracks_time = 0;                  ///< since contact (s)
  std::string cracks_when;                 ///< why that time, for the report
  std::optional<PaperCase> paper;          ///< the paper case the run's stored scene names (paper_case)
};

/// Loads and analyses one run for the comparison: the snapshot `read` selects, and the crack
/// orientation at the paper's primary-fracture snapshot time for a paper case (the scene's
/// paper_case; the last snapshot if the run ends before it), else at the end of elastic unloading
/// (else the analysed snapshot). Throws InputError.
ComparedRun load_compared_run(const std::string& path, const ReadOptions& read,
                              std::optional<double> initial_speed, const AnalysisOptions& options);

enum class Unit { kFraction, kNumber, kMilliseconds, kSpeed, kCount };

/// A value in its unit for the Markdown tables ("n/a" when unknown).
std::string show_value(const std::optional<double>& v, Unit u);

struct ComparisonRow {
  std::string key;         ///< stable name, e.g. "restitution_mean_speed" (docs/analysis.md)
  std::string label;       ///< for people
  std::string definition;  ///< how ours is computed
  Unit unit = Unit::kNumber;
  std::vector<std::optional<double>> ours;   ///< one per run
  std::vector<std::optional<double>> paper;  ///< one per run; empty optional if not a paper case
};

std::vector<ComparisonRow> comparison_rows(const std::vector<ComparedRun>& runs);

/// Writes comparison.md, comparison.csv and the overlaid time curves (with `plots`).
void write_comparison(const std::vector<ComparedRun>& runs, const std::filesystem::path& out_dir,
                      bool plots = true);

/// Writes the paper reproduction report (docs/paper-reproduction.md): ours beside the paper's
/// numbers with the differences, the crack orientation, and what we think causes each difference.
/// `figures_dir` holds the comparison's curves (linked relative to the report); `command` regenerates it.
void write_reproduction_report(const std::vector<ComparedRun>& runs, const std::filesystem::path& file,
                               const std::filesystem::path& figures_dir, const std::string& command);

}  // namespace analysis
