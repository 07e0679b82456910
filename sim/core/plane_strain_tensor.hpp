#pragma once
// A 3x3 tensor of plane strain's form, as the 2D solver carries S: an in-plane block and the zz
// entry, every out-of-plane shear zero. It stores those 5 numbers: 40 B instead of a Mat3's 72 B
// for S and for its last-good copy, 64 B a particle in all (docs/performance-notes.md, "Session
// of 2026-12-18 (sixth)"). The in-plane block is kept whole, not as its symmetric part: the stress
// rate rounds S_xy and S_yx apart (terms/elasticity.hpp). It is read and written as a Mat3, entry
// for entry, with +0 out of plane, which is what a plane-strain run carried in a Mat3 (a finite
// out-of-plane rate is w S_xz = +-0, and +0 + -0 = +0): so every result is the same bits as with
// a Mat3. A Mat3 with out-of-plane shear cannot be stored (checked in debug builds, where a
// non-finite one passes to the solver's health check; a restart file is checked on reading,
// sim/solver.cpp). The carried stress stays a Mat3: converting it in every per-particle loop that
// reads it cost 4 % of a step.
#include <cassert>
#include <type_traits>

#include "sim/core/types.hpp"

namespace sim {

struct PlaneStrainTensor {
  double xx = 0, yx = 0, xy = 0, yy = 0, zz = 0;

  PlaneStrainTensor() = default;
  /// From a Mat3 or any 3x3 Eigen expression (evaluated once), as a Mat3 would be assigned it.
  template <class Derived>
  PlaneStrainTensor(const Eigen::MatrixBase<Derived>& m) {  // NOLINT(google-explicit-constructor)
    const Mat3 a = m;
    assert(is_plane_strain(a) || !a.allFinite());
    xx = a(0, 0), yx = a(1, 0), xy = a(0, 1), yy = a(1, 1), zz = a(2, 2);
  }
  operator Mat3() const { return full(); }  // NOLINT(google-explicit-constructor)
  Mat3 full() const {
    Mat3 a;
    a << xx, xy, 0.0, yx, yy, 0.0, 0.0, 0.0, zz;
    return a;
  }
  bool operator==(const PlaneStrainTensor&) const = default;

  /// Whether a Mat3 has the form (out-of-plane shear zero, of either sign).
  static bool is_plane_strain(const Mat3& a) {
    return a(0, 2) == 0 && a(1, 2) == 0 && a(2, 0) == 0 && a(2, 1) == 0;
  }
};

/// The type the particles store S in: the plane-strain form in 2D, a Mat3 in 3D.
template <int D>
using StressTensor = std::conditional_t<D == 2, PlaneStrainTensor, Mat3>;

// m += t and t += dt r entry for entry in scalar arithmetic (the same sums as Mat3's): through a
// Mat3 temporary, the vector loads of what was just stored entry by entry stalled the store
// buffer, and the EOS loop that adds S to the stress took twice as long.
inline void add_to(Mat3& m, const Mat3& t) { m += t; }
inline void add_to(Mat3& m, const PlaneStrainTensor& t) {
  m(0, 0) += t.xx, m(1, 0) += t.yx, m(2, 0) += 0.0;
  m(0, 1) += t.xy, m(1, 1) += t.yy, m(2, 1) += 0.0;
  m(0, 2) += 0.0, m(1, 2) += 0.0, m(2, 2) += t.zz;
}
inline void add_scaled(Mat3& t, double dt, const Mat3& r) { t += dt * r; }
inline void add_scaled(PlaneStrainTensor& t, double dt, const Mat3& r) {
  assert(PlaneStrainTensor::is_plane_strain(r) || !r.allFinite());
  t.xx += dt * r(0, 0), t.yx += dt * r(1, 0), t.xy += dt * r(0, 1), t.yy += dt * r(1, 1),
      t.zz += dt * r(2, 2);
}

}  // namespace sim
