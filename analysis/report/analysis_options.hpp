#pragma once
// Everything a user can choose about an analysis, and what the report says about its inputs.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>

#include "analysis/energy/restitution.hpp"
#include "analysis/fragments/measure_fragments.hpp"
#include "analysis/graph/fragment_graph.hpp"
#include "analysis/statistics/rock_summary.hpp"

namespace analysis {

/// Default colour range of the speed pictures: the paper's fragment-speed scale (0-220 m/s).
inline constexpr double kPaperSpeedScale = 220.0;

struct AnalysisOptions {
  LinkOptions link;
  std::size_t min_fragment_particles = kDefaultMinFragmentParticles;
  Eigen::Vector3d impact_direction = kDefaultImpactDirection;
  int size_bins_per_decade = 5;
  std::optional<ImpactReference> reference;    ///< motion before impact; none: no restitution
  double speed_colour_max = kPaperSpeedScale;  ///< m/s, top of the speed picture's colour bar
};

/// Where the snapshot came from, for reproducible reports.
struct Provenance {
  std::string input;      ///< file path as given
  std::string selection;  ///< e.g. "last frame", "frame 12", "nearest to t = 0.00086 s"
  std::string scene_file;
  std::string version;  ///< version / commit of the code that wrote the run
  std::optional<std::uint64_t> seed;
  /// The stored scene's flaw mode: "threshold", "weibull", "mixed" (bodies differ) or "none" (no
  /// damage term); empty when the file holds no scene. The seed draws flaws only in "weibull".
  std::string flaw_mode;
  /// The stored scene's paper_case ("disc", "annulus", "square"); none for any other run.
  std::optional<std::string> paper_case;
  /// How the run ended (sphfrac runs only, from its end record): RunEndRecord::summary(), e.g.
  /// "completed at t = 1 ms (step 3021)" or "unfinished: no end record (...)"; empty otherwise.
  std::string run_end;
  /// Stopped by a health check, interrupted by a signal, or without an end record (killed or still
  /// running). A format-1 run file records nothing and counts as finished.
  bool run_unfinished = false;
};

}  // namespace analysis
