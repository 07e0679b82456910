#pragma once
// Whole-rock statistics: how many pieces, how big, which way they fly.
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "analysis/fragments/fragment.hpp"
#include "analysis/graph/fragment_graph.hpp"
#include "analysis/statistics/fits.hpp"
#include "analysis/statistics/histogram.hpp"

namespace analysis {

/// Default size cut: a fragment needs this many particles to be counted; a lone intact particle
/// has no resolved shape and behaves like debris.
inline constexpr std::size_t kDefaultMinFragmentParticles = 2;

/// Fits of the size distribution need at least this many counted fragments; with fewer none is
/// made (the report says why). A two-parameter least-squares fit to a handful of points has an
/// exponent whose uncertainty is of the order of the exponent itself (the cumulative points are not
/// independent either), and a smaller rock breaking into a few pieces has no distribution to speak of.
inline constexpr std::size_t kMinFragmentsForFit = 10;

struct RockOptions {
  std::size_t min_fragment_particles = kDefaultMinFragmentParticles;
  Eigen::Vector3d impact_direction{0.0, -1.0, 0.0};
  int size_bins_per_decade = 5;
};

/// Points of the cumulative mass distribution of counted fragments, by size ascending.
struct CumulativeMass {
  std::vector<double> size;     ///< equivalent diameter (m)
  std::vector<double> passing;  ///< mass fraction of counted fragments with size <= d
};

struct RockSummary {
  std::size_t particle_count = 0;
  double total_mass = 0.0;
  int fragment_count = 0;                       ///< fragments with >= min_fragment_particles
  int fragment_count_all = 0;                   ///< every fragment, one particle and up
  double largest_fragment_mass_fraction = 0.0;  ///< of the total mass
  double debris_mass_fraction = 0.0;            ///< fully damaged particles, of the total mass
  double small_fragment_mass_fraction = 0.0;    ///< fragments below the size cut
  double mean_damage = 0.0;                     ///< arithmetic mean over particles
  double mean_damage_mass_weighted = 0.0;
  /// Mass-weighted share of counted fragments' momentum along the impact axis:
  /// sum M |v.n| / (sum M |v.n| + sum M |v - (v.n) n|); 1 all vertical, 0 all sideways.
  std::optional<double> direction_index;
  std::optional<double> mean_fragment_speed;  ///< mass-weighted over counted fragments (m/s)
  std::optional<double> max_debris_speed;     ///< m/s
  CumulativeMass cumulative;
  /// The passing curve comminution uses: all the material, fragments below the size cut at their
  /// own sizes and the debris as the finest class, at one particle's equivalent diameter
  /// (debris_class_size); fractions of the total mass.
  CumulativeMass cumulative_with_debris;
  double debris_class_size = 0.0;  ///< m; 0 when there is no debris
  Histogram size_histogram;        ///< counted fragments by equivalent diameter (m), weights = mass
  std::optional<PowerLawFit>
      power_law;  ///< N(>= m) of counted fragment masses; none below kMinFragmentsForFit
  std::optional<RosinRammlerFit> rosin_rammler;  ///< on `cumulative`; none below kMinFragmentsForFit
};

RockSummary summarize_rock(const ParticleSet& p, const FragmentLabels& labels,
                           const std::vector<Fragment>& fragments, const RockOptions& options = {});

}  // namespace analysis
