#pragma once
// Which way the cracks run: the orientation of the cracked (highly damaged) material in one
// snapshot, measured two ways so a reader can match it with the paper's words ("near vertical,
// about 20 deg", "vertical and horizontal", "diagonal through the contact vertex"):
//  - the major principal axis of the cracked mass (its second moment about its centroid), as an
//    angle to the impact axis, with its elongation (1: all on one line, 0: no preferred direction);
//  - the mass share of cracked material by the angle, seen from the contact point, between the
//    impact axis (pointing away from the plate) and the particle: 0 deg straight above the contact,
//    90 deg level with it. A crack running up from the contact shows as a peak at its angle.
#include <Eigen/Dense>
#include <array>
#include <optional>

#include "analysis/io/particle_set.hpp"

namespace analysis {

inline constexpr int kCrackAngleBins = 6;  ///< 15 deg bins over 0..90 deg

struct CrackOrientation {
  double damage_threshold = 0;
  std::size_t cracked_particles = 0;
  double cracked_mass_fraction = 0;
  std::optional<double> axis_angle_deg;                       ///< major axis to the impact axis, 0..90 deg
  double elongation = 0;                                      ///< 1 - minor / major second moment
  std::array<double, kCrackAngleBins> mass_share_by_angle{};  ///< seen from the contact point
  std::optional<double> median_angle_deg;                     ///< mass-weighted, seen from the contact point
};

/// `contact` is the first contact point; `impact_direction` points into the plate.
CrackOrientation crack_orientation(const ParticleSet& s, const Eigen::Vector3d& contact,
                                   const Eigen::Vector3d& impact_direction, double damage_threshold);

}  // namespace analysis
