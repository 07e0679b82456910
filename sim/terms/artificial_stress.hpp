#pragma once
// Artificial stress against the tensile instability (Monaghan 2000; Gray et al. 2001 sec. 4):
// in the principal frame of the total stress, R'_aa = -eps sigma'_aa / rho^2 where sigma'_aa > 0,
// rotated back; the momentum equation gains  sum_j m_j f_ij^n (R_i + R_j) grad_i W_ij
// with f_ij = W(r_ij) / W(dx), dx the initial spacing. Only the in-plane block acts in 2D.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <variant>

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
  /// f^n in the usual n = 4: two squarings, no pow().
  struct Quartic {
    double operator()(double f) const {
      const double f2 = f * f;
      return f2 * f2;
    }
  };
  /// f^n for any other n.
  struct Power {
    double n;
    double operator()(double f) const { return std::pow(f, n); }
  };
  /// The pair function of the forces pass (terms/pair_pass.hpp), one type per form of f^n: the
  /// form is chosen once per pass (pair() returns a variant, compose() visits it). A test of n in
  /// every visit kept the whole pass from being scheduled as one loop: the paper disc's step took
  /// 4.3 % more instructions (docs/performance-notes.md, "Session of 2026-12-25 (second)").
  template <class Exponent>
  struct Pair {
    double w_dx;  ///< W(dx)
    Exponent power;
    struct Sum {
      Vec<D> acc = Vec<D>::Zero();
    };
    [[gnu::always_inline]] void add(const Particles<D>& p, std::size_t i, const PairView<D>& q,
                                    Sum& sum) const {
      const double f = power(q.w / w_dx);
      sum.acc += p.mass[q.j] * f * ((p.R[i] + p.R[q.j]) * q.grad_w);
    }
    void store(Particles<D>& p, std::size_t i, const Sum& sum) const { p.a[i] += sum.acc; }
  };
  std::variant<Pair<Quartic>, Pair<Power>> pair(StepContext<D>& c) const {
    const double w_dx = c.kernel.w(c.dx);
    if (cfg_.n == 4.0) return Pair<Quartic>{w_dx, {}};
    return Pair<Power>{w_dx, {cfg_.n}};
  }

 private:
  ArtificialStressConfig cfg_;
};

}  // namespace sim
