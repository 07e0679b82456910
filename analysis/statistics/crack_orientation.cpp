#include "analysis/statistics/crack_orientation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace analysis {

CrackOrientation crack_orientation(const ParticleSet& s, const Eigen::Vector3d& contact,
                                   const Eigen::Vector3d& impact_direction, double damage_threshold) {
  CrackOrientation o;
  o.damage_threshold = damage_threshold;
  const Eigen::Vector3d up = -impact_direction.normalized();
  constexpr double kDeg = 180.0 / std::numbers::pi;
  double total = 0, cracked = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<std::pair<double, double>> angle_mass;  // angle from the contact point, mass
  for (std::size_t i = 0; i < s.size(); ++i) {
    total += s.mass[i];
    if (s.damage[i] < damage_threshold) continue;
    cracked += s.mass[i];
    centroid += s.mass[i] * s.x[i];
    const Eigen::Vector3d r = s.x[i] - contact;
    const double along = r.dot(up), across = (r - along * up).norm();
    const double angle = std::atan2(across, std::max(along, 0.0)) * kDeg;  // 0..90
    angle_mass.emplace_back(angle, s.mass[i]);
    ++o.cracked_particles;
  }
  if (total > 0) o.cracked_mass_fraction = cracked / total;
  if (!(cracked > 0)) return o;
  centroid /= cracked;

  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.damage[i] >= damage_threshold) {
      const Eigen::Vector3d d = s.x[i] - centroid;
      second += s.mass[i] * d * d.transpose();
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(second);
  const Eigen::Vector3d values = eig.eigenvalues();  // ascending
  const Eigen::Vector3d major = eig.eigenvectors().col(2);
  // In 2D the third (out-of-plane) moment is zero; the minor axis is the middle one.
  const double minor = s.dim == 2 ? values[1] : values[0];
  if (values[2] > 0) {
    o.elongation = 1.0 - minor / values[2];
    o.axis_angle_deg = std::acos(std::min(1.0, std::abs(major.dot(up)))) * kDeg;
  }

  for (const auto& [angle, m] : angle_mass)
    o.mass_share_by_angle[std::min(kCrackAngleBins - 1,
                                   static_cast<int>(angle / (90.0 / kCrackAngleBins)))] += m / cracked;
  std::sort(angle_mass.begin(), angle_mass.end());
  double acc = 0;
  for (const auto& [angle, m] : angle_mass) {
    acc += m;
    if (acc >= 0.5 * cracked) {
      o.median_angle_deg = angle;
      break;
    }
  }
  return o;
}

}  // namespace analysis
