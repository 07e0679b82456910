#pragma once
// Hypoelastic Hooke's law with the Jaumann rate (Gray et al. 2001 eq. 2.10):
//   dS/dt = 2G (eps_dot - tr(eps_dot)/3 I) + S Omega^T + Omega S,
// eps_dot and Omega the symmetric and antisymmetric parts of the SPH velocity gradient (Gray eq. 2.11)
//   (grad v)_i = (1/rho_i) sum_j m_j (v_j - v_i) (x) grad_i W_ij.
// S is 3x3: in plane strain eps_dot_zz = 0 yet S_zz evolves through the trace term.
// Optional kernel-gradient correction (Bonet & Lok 1999; Randles & Libersky 1996): grad_i W_ij becomes
// B_i^T grad_i W_ij with B_i = ((1/rho_i) sum_j m_j (x_j - x_i) (x) grad_i W_ij)^-1, which makes grad v
// exact for linear velocity fields (rigid rotation gives no strain rate even at free surfaces).
// Energy consistency needs the adjoint of this gradient in the momentum equation's deviatoric
// part (S_i B_i^T / rho_i^2 + S_j B_j^T / rho_j^2; the stress power is S : grad v, S traceless);
// the pressure part stays paired with the plain continuity equation (sim/solver.cpp). This term
// computes B_i at each force evaluation and the momentum sweep reads it. The momentum pair stays
// antisymmetric, so linear momentum is still conserved exactly.
#include <omp.h>

#include <Eigen/Eigenvalues>

#include "sim/terms/term.hpp"

namespace sim {

/// The stress rate for a given velocity gradient L (3x3, L_ab = dv_a/dx_b). Pure: tested alone.
inline Mat3 jaumann_stress_rate(const Mat3& S, const Mat3& L, double shear_modulus) {
  const Mat3 eps_dot = 0.5 * (L + L.transpose());
  const Mat3 omega = 0.5 * (L - L.transpose());
  return 2.0 * shear_modulus * (eps_dot - Mat3::Identity() * (eps_dot.trace() / 3.0)) +
         S * omega.transpose() + omega * S;
}

/// The same rate in plane strain, from the in-plane velocity gradient (every out-of-plane entry of
/// L zero): only the products that can be non-zero, each entry summed in the order of the 3x3 form
/// above, whose other terms are then exact zeros. So every finite entry has the 3x3 form's value (a
/// zero may differ in sign) at a fifth of its arithmetic (Jaumann.PlaneStrainFormEqualsTheGeneralOne),
/// in the portable build: a native build contracts a * b + c into fused multiply-adds where it
/// likes, differently in the two forms.
/// S_xy and S_yx are not made equal: they round as the 3x3 form rounds them.
inline Mat3 plane_strain_jaumann_rate(const Mat3& S, const Eigen::Matrix2d& L, double shear_modulus) {
  const double two_g = 2.0 * shear_modulus;
  const double exx = 0.5 * (L(0, 0) + L(0, 0)), eyy = 0.5 * (L(1, 1) + L(1, 1));
  const double exy = 0.5 * (L(0, 1) + L(1, 0));
  const double w = 0.5 * (L(0, 1) - L(1, 0));  // omega_xy; omega_yx = -w exactly
  const double third = (exx + eyy) / 3.0;      // tr(eps_dot) / 3, eps_zz = 0
  Mat3 rate = Mat3::Zero();
  rate(0, 0) = (two_g * (exx - third) + S(0, 1) * w) + w * S(1, 0);
  rate(0, 1) = (two_g * exy + S(0, 0) * -w) + w * S(1, 1);
  rate(1, 0) = (two_g * exy + S(1, 1) * w) + -w * S(0, 0);
  rate(1, 1) = (two_g * (eyy - third) + S(1, 0) * -w) + -w * S(0, 1);
  rate(2, 2) = two_g * (0.0 - third);
  // Out of plane only through out-of-plane shear of S a scene set (the rate keeps zeros zero).
  rate(0, 2) = w * S(1, 2);
  rate(1, 2) = -w * S(0, 2);
  rate(2, 0) = S(2, 1) * w;
  rate(2, 1) = S(2, 0) * -w;
  return rate;
}

/// Where B_i stays the identity (any B field keeps the scheme energy-consistent, as long as the
/// three equations share it):
/// - the moment matrix's smallest singular value is below this: a collinear or one-sided
///   neighbourhood (splash, a fragment of a few particles). On a lattice (h = 1.5 dx) it is 1.0
///   inside, 0.50 at a straight free edge, 0.25 at a square corner
///   (GradientCorrection.MomentMatrixOnALatticeInsideAtEdgesAndCorners).
inline constexpr double kMinCorrectionSingularValue = 0.2;
/// - the particle is fully cracked: its neighbourhood spans an open crack, across which the field
///   is not linear. Correcting there fed energy into the debris of the paper disc late in the run
///   (+22 % E_0 in one step at 0.96 ms), and not correcting there removed it.
inline constexpr double kMaxCorrectedDamage = 0.99;

/// Smallest singular value of a D x D matrix (closed form in 2D, from M^T M in 3D).
template <int D>
double smallest_singular_value(const MatD<D>& m) {
  if constexpr (D == 2) {
    const double f2 = m.squaredNorm(), det = m.determinant();
    return std::sqrt(std::max(0.0, 0.5 * (f2 - std::sqrt(std::max(0.0, f2 * f2 - 4 * det * det)))));
  } else {
    Eigen::SelfAdjointEigenSolver<MatD<D>> eig;
    eig.computeDirect(m.transpose() * m, Eigen::EigenvaluesOnly);  // ascending
    return std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
  }
}

/// B_i of particle i on the current pairs (the identity where the rules above say so).
template <int D>
MatD<D> gradient_correction(const Particles<D>& p, const NeighborList<D>& nl, std::size_t i) {
  if (nl.neighbors(i) <= static_cast<std::uint32_t>(2 * D)) return MatD<D>::Identity();
  if (!p.damage.empty() && p.damage[i] > kMaxCorrectedDamage) return MatD<D>::Identity();
  MatD<D> moment = MatD<D>::Zero();
  nl.for_each_neighbor(
      i, [&](const PairView<D>& q) { moment.noalias() -= p.mass[q.j] * q.dx * q.grad_w.transpose(); });
  moment /= p.rho[i];
  if (smallest_singular_value(moment) < kMinCorrectionSingularValue) return MatD<D>::Identity();
  return moment.inverse();
}

template <int D>
class Elasticity final : public Term<D> {
 public:
  explicit Elasticity(bool corrected = true) : corrected_(corrected) {}
  std::string name() const override { return "elasticity"; }
  bool corrected() const { return corrected_; }
  void allocate(Particles<D>& p) override { p.S.assign(p.size(), StressTensor<D>(Mat3::Zero())); }
  void prepare(StepContext<D>& c) override {
    if (!corrected_) return;
    auto& p = c.p;
    const auto& nl = c.pairs;
    // Over the owned particles: a ghost's neighbours are not all here (its owner's B_i is copied).
    const std::size_t n = p.owned();
    p.gradient_correction.resize(p.size());
#pragma omp parallel if (n >= kMinParallelParticles)
    {
      const auto [first, last] = nl.rows_of(omp_get_thread_num(), omp_get_num_threads(), n);
      for (std::size_t i = first; i < last; ++i) p.gradient_correction[i] = gradient_correction(p, nl, i);
    }
  }
  /// The pair function of the rates pass (terms/pair_pass.hpp): the velocity gradient and, in its
  /// store, S += dt dS/dt. No pair function of that pass reads another particle's S, so S_i is
  /// advanced in place and the rate is never stored.
  struct Pair {
    const std::vector<Material>* materials;
    double dt;
    bool corrected;
    struct Sum {
      MatD<D> grad = MatD<D>::Zero();
    };
    [[gnu::always_inline]] void add(const Particles<D>& p, std::size_t i, const PairView<D>& q,
                                    Sum& sum) const {
      sum.grad.noalias() += p.mass[q.j] * (p.v[q.j] - p.v[i]) * q.grad_w.transpose();
    }
    void store(Particles<D>& p, std::size_t i, const Sum& sum) const {
      MatD<D> grad = sum.grad / p.rho[i];
      if (corrected) grad = grad * p.gradient_correction[i];
      const double shear = (*materials)[p.material[i]].shear;
      if constexpr (D == 2) {
        add_scaled(p.S[i], dt, plane_strain_jaumann_rate(p.S[i], grad, shear));
      } else {
        add_scaled(p.S[i], dt, jaumann_stress_rate(p.S[i], grad, shear));
      }
    }
  };
  Pair pair(StepContext<D>& c) {
    ++this->sweeps;
    return {&c.materials, c.dt, corrected_};
  }

 private:
  bool corrected_;
};

}  // namespace sim
