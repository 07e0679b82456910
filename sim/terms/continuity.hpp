#pragma once
// Continuity equation (Gray et al. 2001 eq. 2.6): d rho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij.
// Always with the plain kernel gradient: the momentum equation's pressure part is its adjoint
// (see the momentum sweep in sim/solver.cpp), which keeps the pressure work energy-consistent.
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
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0;
      nl.for_each_neighbor(
          i, [&](const PairView<D>& q) { sum += p.mass[q.j] * (p.v[i] - p.v[q.j]).dot(q.grad_w); });
      p.drho[i] = sum;
    }
    ++this->sweeps;
  }
};

}  // namespace sim
