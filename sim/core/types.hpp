#pragma once
// Basic value types shared by the solver. Dimension D (2 or 3) is a compile-time parameter;
// stress is always a full 3x3 tensor so plane strain can carry sigma_zz.
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace sim {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;
template <int D>
using MatD = Eigen::Matrix<double, D, D>;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

/// Embed a D-vector in 3D (z = 0 in 2D): used for output and for 3x3 tensor algebra.
template <int D>
inline Vec3 to3(const Vec<D>& v) {
  Vec3 r = Vec3::Zero();
  r.template head<D>() = v;
  return r;
}

/// Loops over fewer particles run serially: below this the fork/join and barrier cost of an
/// OpenMP region (about 15 per step) outweighs the work (the paper disc's 2,029 particles still
/// gain 1.4x from a second core). Whether a step uses more than one thread at all is measured
/// (core/thread_tuner.hpp): on a loaded machine a descheduled thread stalls every barrier.
inline constexpr std::size_t kMinParallelParticles = 1024;

/// von Mises equivalent stress of a full 3x3 stress tensor.
inline double von_mises(const Mat3& s) {
  const Mat3 dev = s - Mat3::Identity() * (s.trace() / 3.0);
  return std::sqrt(1.5 * (dev.array() * dev.array()).sum());
}

}  // namespace sim
