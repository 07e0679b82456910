#pragma once
// Monaghan artificial viscosity (Monaghan 1992; Gray et al. 2001 eq. 2.14):
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  when v_ij . x_ij < 0, else 0,
//   mu_ij = h v_ij . x_ij / (r_ij^2 + eta^2 h^2),
// added to the momentum equation as  dv_i/dt -= sum_j m_j Pi_ij grad_i W_ij.
#include <algorithm>

#include "sim/scene/scene.hpp"
#include "sim/terms/term.hpp"

namespace sim {

template <int D>
class ArtificialViscosity final : public Term<D> {
 public:
  ArtificialViscosity(const ArtificialViscosityConfig& c, double cfl) : cfg_(c), cfl_(cfl) {}
  std::string name() const override { return "artificial_viscosity"; }
  /// The pair function of the forces pass (terms/pair_pass.hpp). Pi_ij is formed from the pair
  /// itself on both sides of the pair, not stored: every factor is symmetric in i and j bit for bit
  /// (dx and v_ij both change sign, c_ij and rho_ij are commutative sums), so Pi_ij = Pi_ji exactly.
  struct Pair {
    Particles<D>* p;
    double alpha, beta, h, eta2h2;
    double* mu_max;  ///< the term's, for its time-step bound
    struct Sum {
      Vec<D> acc = Vec<D>::Zero();
      double mu_max = 0;
    };
    struct Totals {
      double mu_max = 0;
    };
    void add(std::size_t i, const PairView<D>& q, Sum& sum) const {
      // Receding pairs (v_ij . x_ij >= 0) get mu = 0, hence Pi_ij = 0 and a zero contribution:
      // no branch, which the approach/recede pattern would mispredict.
      const double r = std::sqrt(q.dx.squaredNorm());  // as the search computed r (r * r != |dx|^2)
      const double vr = std::min((p->v[i] - p->v[q.j]).dot(q.dx), 0.0);
      const double mu = h * vr / (r * r + eta2h2);
      const double c_ij = 0.5 * (p->sound_speed[i] + p->sound_speed[q.j]);
      const double rho_ij = 0.5 * (p->rho[i] + p->rho[q.j]);
      const double pi = (-alpha * c_ij * mu + beta * mu * mu) / rho_ij;
      sum.acc -= p->mass[q.j] * pi * q.grad_w;
      sum.mu_max = std::max(sum.mu_max, -mu);
    }
    void store(std::size_t i, const Sum& sum, Totals& t) const {
      p->a[i] += sum.acc;
      t.mu_max = std::max(t.mu_max, sum.mu_max);
    }
    void merge(const Totals& t) const { *mu_max = std::max(*mu_max, t.mu_max); }
  };
  Pair pair(StepContext<D>& c) {
    mu_max_ = 0;
    ++this->sweeps;
    const double h = c.kernel.h;
    return {&c.p, cfg_.alpha, cfg_.beta, h, cfg_.eta * cfg_.eta * h * h, &mu_max_};
  }
  /// Monaghan's viscous Courant condition: dt <= C h / (c + 0.6 (alpha c + beta mu_max)).
  TimeStepLimit time_step(const StepContext<D>& c) const override {
    double cmax = 0;
    for (double s : c.p.sound_speed) cmax = std::max(cmax, s);
    const double denom = cmax + 0.6 * (cfg_.alpha * cmax + cfg_.beta * mu_max_);
    return {denom > 0 ? cfl_ * c.kernel.h / denom : TimeStepLimit{}.dt, "viscosity"};
  }

 private:
  ArtificialViscosityConfig cfg_;
  double cfl_;
  double mu_max_ = 0;
};

}  // namespace sim
