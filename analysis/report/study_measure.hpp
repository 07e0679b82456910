#pragma once
// What a study measures in each case's run: converge's quantities (analysis/convergence/measure)
// plus the fragment statistics the study compares across shapes, and the fragments' sizes and
// speeds for the overlaid distributions.
#include <string>
#include <vector>

#include "analysis/convergence/study.hpp"
#include "analysis/report/analysis_options.hpp"

namespace analysis {

/// The scalar quantities of a study, in report order (keys as in docs/analysis.md where they
/// exist there).
const std::vector<convergence::QuantitySpec>& study_quantities();

/// One counted fragment: its equivalent diameter (m), speed (m/s) and share of the rock's mass.
struct FragmentPoint {
  double size = 0, speed = 0, mass_fraction = 0;
};

struct StudyMeasure {
  convergence::RunRecord record;  ///< scalars keyed by study_quantities(), spacing, seed, particles
  std::vector<FragmentPoint> fragments;
};

/// Analyses the run's last snapshot as `sphfrac analyze` does. Throws InputError.
StudyMeasure measure_study_run(const std::string& h5_path, const AnalysisOptions& options);

}  // namespace analysis
