#pragma once
// The outputs of `sphfrac study`: study.md (for people: what it rests on, the means with their
// seed intervals, the differences and whether they exceed the scatter, the resolution error),
// study.csv (one row per case, every quantity), study.json and the plots in figures/.
#include <filesystem>
#include <ostream>
#include <vector>

#include "analysis/report/study_statistics.hpp"

namespace analysis {

void write_study_markdown(std::ostream& out, const StudyInputs& in, const StudyStatistics& st,
                          const std::vector<std::filesystem::path>& figures);
void write_study_csv(std::ostream& out, const StudyInputs& in);
void write_study_json(std::ostream& out, const StudyInputs& in, const StudyStatistics& st);

/// Quantities against each numeric axis with error bars, and the overlaid cumulative mass and
/// fragment speed distributions per point, into `dir` (created); returns the files written.
std::vector<std::filesystem::path> write_study_plots(const std::filesystem::path& dir, const StudyInputs& in,
                                                     const StudyStatistics& st);

/// All of the above into `out`: study.md, study.csv, study.json, figures/ (with `plots`).
/// Throws std::runtime_error when a file cannot be written.
void write_study(const std::filesystem::path& out, const StudyInputs& in, bool plots = true);

}  // namespace analysis
