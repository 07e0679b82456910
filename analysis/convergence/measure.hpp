#pragma once
// What a convergence study measures in one run file: the quantities of docs/convergence.md.
#include <map>
#include <string>
#include <vector>

#include "analysis/convergence/study.hpp"
#include "analysis/io/read_particles.hpp"
#include "analysis/report/analysis_options.hpp"
#include "analysis/report/analysis_result.hpp"

namespace analysis::convergence {

/// The quantities a study looks at, in report order, with their exact answers where one holds for
/// every scene (energy conservation of an elastic body). Scene-specific exact answers are added
/// with with_exact().
const std::vector<QuantitySpec>& standard_quantities();

/// `specs` with the given exact answers by key. Throws std::invalid_argument for an unknown key or
/// a curve (curves are compared with the finest run).
std::vector<QuantitySpec> with_exact(std::vector<QuantitySpec> specs,
                                     const std::map<std::string, double>& exact);

/// Analyses a sphfrac run file (last snapshot against the first, and the time series) and returns
/// its quantities. Fracture quantities are measured only in runs with damage, the energy error
/// only in runs without. Spacing, particles, seed and file are filled; wall time and steps are
/// the caller's. Throws InputError on a bad file.
RunRecord measure_run(const std::string& h5_path, const AnalysisOptions& options = {});

/// measure_run's quantities of a run already analysed (for callers that keep the result).
RunRecord record_of(const AnalysisResult& result, const RunMeta& meta, const RunTimeSeries& series,
                    const std::string& h5_path);

}  // namespace analysis::convergence
