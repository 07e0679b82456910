#pragma once
// Artificial stress against the tensile instability (Monaghan 2000; Gray et al. 2001 sec. 4):
// in the principal frame of the total stress, R'_aa = -eps sigma'_aa / rho^2 where sigma'_aa > 0,
// rotated back; the momentum equation gains  sum_j m_j f_ij^n (R_i + R_j) grad_i W_ij
// with f_ij = W(r_ij) / W(dx), dx the initial spacing. Only the in-plane block acts in 2D.
#include <Eigen/Eigenvalues>
#include <cmath>

#include "sim/core/spectral2.hpp"
#include "sim/scene/scene.hpp"
#include "sim/terms/term.hpp"

namespace sim {

/// The artificial stress tensor of one particle: its D x D block, the only part that acts (in 2D
/// the in-plane principal stresses; sigma_zz does not enter). Pure: tested alone.
template <int D>
MatD<D> artificial_stress_tensor(const Mat3& stress, double rho, double epsilon) {
  if constexpr (D == 2) {
    return spectral_function_2x2(stress.topLeftCorner<2, 2>(), [epsilon, rho](double l) {
      return l > 0 ? -epsilon * l / (rho * rho) : 0.0;
    });
  } else {
    Eigen::SelfAdjointEigenSolver<Mat3> eig;
    eig.computeDirect(stress);  // closed form
    Eigen::Vector3d rp = eig.eigenvalues();
    for (int a = 0; a < 3; ++a) rp[a] = rp[a] > 0 ? -epsilon * rp[a] / (rho * rho) : 0.0;
    return eig.eigenvectors() * rp.asDiagonal() * eig.eigenvectors().transpose();
  }
}

template <int D>
class ArtificialStress final : public Term<D> {
 public:
  explicit ArtificialStress(const ArtificialStressConfig& c) : cfg_(c) {}
  std::string name() const override { return "artificial_stress"; }
  void allocate(Particles<D>& p) override { p.R.assign(p.size(), MatD<D>::Zero()); }
  void prepare(StepContext<D>& c) override {
    auto& p = c.p;
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i)
      p.R[i] = artificial_stress_tensor<D>(p.stress[i], p.rho[i], cfg_.epsilon);
    ++this->sweeps;
  }
  void forces(StepContext<D>& c) override {
    auto& p = c.p;
    const auto& nl = c.pairs;
    const double w_dx = c.kernel.w(c.dx);
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i) {
      Vec<D> acc = Vec<D>::Zero();
      nl.for_each_neighbor(i, [&](const PairView<D>& q) {
        const double f = power(q.w / w_dx);
        acc += p.mass[q.j] * f * ((p.R[i] + p.R[q.j]) * q.grad_w);
      });
      p.a[i] += acc;
    }
    ++this->sweeps;
  }

 private:
  /// f^n; the usual n = 4 without pow().
  double power(double f) const {
    if (cfg_.n == 4.0) {
      const double f2 = f * f;
      return f2 * f2;
    }
    return std::pow(f, cfg_.n);
  }
  ArtificialStressConfig cfg_;
};

}  // namespace sim
