#pragma once
// Continuity equation (Gray et al. 2001 eq. 2.6): d rho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij,
// with grad_i W_ij corrected to B_i^T grad_i W_ij when the elasticity term uses the corrected gradient
// (then d rho_i/dt = -rho_i tr(grad v)_i with the stress rate's own gradient, which the momentum
// equation's pressure work needs for energy consistency).
#include "sim/terms/term.hpp"

namespace sim {

template <int D>
class Continuity final : public Term<D> {
 public:
  std::string name() const override { return "continuity"; }
  void rates(StepContext<D>& c) override {
    auto& p = c.p;
    const auto& nl = c.pairs;
    const std::size_t n = p.size();
    const bool corrected = !p.gradient_correction.empty();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i) {
      MatD<D> sum = MatD<D>::Zero();  // sum_j m_j (v_i - v_j) (x) grad_i W_ij
      for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const std::uint32_t j = nl.j[k];
        sum.noalias() += p.mass[j] * (p.v[i] - p.v[j]) * nl.grad_w[k].transpose();
      }
      p.drho[i] = corrected ? (sum * p.gradient_correction[i]).trace() : sum.trace();
    }
    ++this->sweeps;
  }
};

}  // namespace sim
