#pragma once
// Monaghan artificial viscosity (Monaghan 1992; Gray et al. 2001 eq. 2.14):
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  when v_ij . x_ij < 0, else 0,
//   mu_ij = h v_ij . x_ij / (r_ij^2 + eta^2 h^2),
// added to the momentum equation as  dv_i/dt -= sum_j m_j Pi_ij grad_i W_ij.
#include <omp.h>

#include <algorithm>
#include <bit>

#include "sim/scene/scene.hpp"
#include "sim/terms/pair_pass.hpp"
#include "sim/terms/term.hpp"

namespace sim {

template <int D>
class ArtificialViscosity final : public Term<D> {
 public:
  ArtificialViscosity(const ArtificialViscosityConfig& c, double cfl) : cfg_(c), cfl_(cfl) {}
  std::string name() const override { return "artificial_viscosity"; }
  /// Pi_ij = Pi_ji (the same numbers in either order), so it is formed once per pair: in the
  /// forces pass, for a block of rows just before the block's neighbours are walked, into a ring
  /// of the last pairs the thread formed, where the visit from j > i finds it again. A thread
  /// first forms the rows before its own that its particles reach back to. So no array of one
  /// Pi_ij a pair (106 B a particle in 2D, docs/performance-notes.md, "Session of 2026-12-18
  /// (sixth)"), and no pass of its own. The ring is short where a particle's lower neighbours are
  /// near it in the particle order, as in a body binned cell by cell. Where they are not (a
  /// periodic axis, bodies far apart in the order coming into contact), or with ghosts (a run over
  /// processes, whose rows are in id order, not the walk's), every Pi_ij is formed before the pass
  /// into one array by pair, as the ring would otherwise grow to as much on every thread.
  void prepare(StepContext<D>& c) override {
    const auto& nl = c.pairs;
    const std::size_t n = nl.particles();
    rings_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    mu_max_of_thread_.assign(rings_.size(), 0.0);
    mu_max_before_ = 0;
    by_pair_.clear();
    if (c.p.ghosts == 0) {
      std::size_t span = 0;  // pairs from a particle's first lower neighbour's row to its row's end
#pragma omp parallel for schedule(static) reduction(max : span) if (n >= kMinParallelParticles)
      for (std::size_t j = 0; j < n; ++j)
        if (nl.lower_offset[j] != nl.lower_offset[j + 1])
          span = std::max<std::size_t>(span, nl.offset[j + 1] - nl.offset[nl.lower_i[nl.lower_offset[j]]]);
      if (span <= nl.j.size() / kShortRing) return;
    }
    fit(by_pair_, nl.j.size());
    double mu_max = 0;
#pragma omp parallel if (n >= kMinParallelParticles) reduction(max : mu_max)
    {
      Pair former = make_pair(c);
      former.pairs = &nl, former.ring = by_pair_.data(), former.mask = ~std::uint32_t{0};
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)  // the ghosts' rows too: a pair of two ghosts is owned elsewhere
        former.before_rows(c.p, i, i + 1);
      mu_max = former.mu_max;
    }
    mu_max_before_ = mu_max;
  }
  /// Whether the last prepare() formed every Pi_ij before the pass (no ring).
  bool formed_before_pass() const { return !by_pair_.empty(); }
  /// The pair function of the forces pass (terms/pair_pass.hpp); each thread walks with a copy.
  struct Pair {
    double h, eta2h2, alpha, beta;
    ArtificialViscosity* term;
    // The walking thread's:
    const NeighborList<D>* pairs = nullptr;
    double* ring = nullptr;  ///< Pi_ij of pair k at ring[k & mask]
    std::uint32_t mask = 0;
    bool formed = false;  ///< every Pi_ij formed before the pass (prepare)
    double mu_max = 0;    ///< max -mu_ij over the pairs the thread formed
    struct Sum {
      Vec<D> acc = Vec<D>::Zero();
    };
    void begin(const NeighborList<D>& nl, int thread, std::size_t first, std::size_t last,
               const Particles<D>& p) {
      pairs = &nl;
      if (!term->by_pair_.empty()) {
        ring = term->by_pair_.data(), mask = ~std::uint32_t{0}, formed = true;
        return;
      }
      // While block [b, e) is walked the ring holds the pairs of the rows up to e - 1: the
      // block's own rows, and back to the first row any particle of the block has a lower
      // neighbour in.
      std::size_t reach = first, held = 1, reaching = first;  // [first, reaching): reach back past first
      for (std::size_t b = first; b < last; b += kRowBlock) {
        const std::size_t e = std::min(last, b + kRowBlock);
        std::size_t from = b;
        for (std::size_t j = b; j < e; ++j) {
          if (nl.lower_offset[j] == nl.lower_offset[j + 1]) continue;
          const std::size_t lowest = nl.lower_i[nl.lower_offset[j]];  // ascending: the first
          from = std::min(from, lowest);
          if (lowest < first) reaching = j + 1;
        }
        reach = std::min(reach, from);
        held = std::max<std::size_t>(held, nl.offset[e] - nl.offset[from]);
      }
      auto& r = term->rings_.at(static_cast<std::size_t>(thread));
      r.resize(std::bit_ceil(held));
      ring = r.data();
      mask = static_cast<std::uint32_t>(r.size() - 1);
      // The pairs of the thread's particles with rows before `first` (the other thread forms them
      // too: the same values, and the same maximum), from the upper side: the same bits.
      for (std::size_t j = first; j < reaching; ++j)
        nl.for_each_lower_pair(j, [&](std::uint32_t i, std::uint32_t k, const Vec<D>& dx) {
          if (i < first) ring[k & mask] = form(p, j, i, dx);
        });
    }
    void before_rows(const Particles<D>& p, std::size_t b, std::size_t e) {
      if (formed) return;
      // On a local copy: a store into the ring (doubles) could otherwise alias this object's
      // doubles (h, alpha, beta, mu_max), which the compiler then loaded and stored again for
      // every pair.
      Pair local = *this;
      for (std::size_t i = b; i < e; ++i)
        local.pairs->for_each_row_pair(
            i, [&](std::uint32_t j, std::uint32_t k, const Vec<D>& dx)
                   __attribute__((always_inline)) { local.ring[k & local.mask] = local.form(p, i, j, dx); });
      mu_max = local.mu_max;
    }
    void end(int thread) { term->mu_max_of_thread_.at(static_cast<std::size_t>(thread)) = mu_max; }
    [[gnu::always_inline]] void add(const Particles<D>& p, std::size_t, const PairView<D>& q,
                                    Sum& sum) const {
      sum.acc -= p.mass[q.j] * ring[q.k & mask] * q.grad_w;
    }
    void store(Particles<D>& p, std::size_t i, const Sum& sum) const { p.a[i] += sum.acc; }
    /// Pi_ij from either side: x_ji = -x_ij and v_ji = -v_ij exactly, and the means commute.
    [[gnu::always_inline]] double form(const Particles<D>& p, std::size_t i, std::uint32_t j,
                                       const Vec<D>& dx) {
      // Receding pairs (v_ij . x_ij >= 0) have Pi_ij = +0 exactly (mu = 0): skip the square root
      // and the two divisions (docs/performance.md, roofline).
      const double vr = (p.v[i] - p.v[j]).dot(dx);
      if (vr >= 0) return 0.0;
      const double r = std::sqrt(dx.squaredNorm());  // as the search computed r (r * r != |dx|^2)
      const double mu = h * vr / (r * r + eta2h2);
      const double c_ij = 0.5 * (p.sound_speed[i] + p.sound_speed[j]);
      const double rho_ij = 0.5 * (p.rho[i] + p.rho[j]);
      mu_max = std::max(mu_max, -mu);
      return (-alpha * c_ij * mu + beta * mu * mu) / rho_ij;
    }
  };
  Pair pair(StepContext<D>& c) {
    ++this->sweeps;
    return make_pair(c);
  }
  /// Monaghan's viscous Courant condition: dt <= C h / (c + 0.6 (alpha c + beta mu_max)).
  TimeStepLimit time_step(const StepContext<D>& c) const override {
    double cmax = 0;
    for (double s : c.p.sound_speed) cmax = std::max(cmax, s);
    double mu_max = mu_max_before_;
    for (double mu : mu_max_of_thread_) mu_max = std::max(mu_max, mu);
    const double denom = cmax + 0.6 * (cfg_.alpha * cmax + cfg_.beta * mu_max);
    return {denom > 0 ? cfl_ * c.kernel.h / denom : TimeStepLimit{}.dt, "viscosity"};
  }

 private:
  /// The ring is used while a particle's lower neighbours reach back at most this fraction of the
  /// pairs: on a body binned cell by cell, a few rows of cells (the paper disc and a slab periodic
  /// along its cell rows use the ring, a slab periodic across them the array: test_pair_pass.cpp).
  static constexpr std::size_t kShortRing = 2;
  Pair make_pair(const StepContext<D>& c) {
    const double h = c.kernel.h;
    return {h, cfg_.eta * cfg_.eta * h * h, cfg_.alpha, cfg_.beta, this};
  }
  ArtificialViscosityConfig cfg_;
  double cfl_;
  std::vector<std::vector<double>> rings_;  ///< one a thread (scratch, kept between steps)
  std::vector<double> mu_max_of_thread_;    ///< of the last forces pass
  std::vector<double> by_pair_;             ///< with ghosts: Pi_ij of every pair (prepare)
  double mu_max_before_ = 0;                ///< with ghosts: of prepare's pairs
};

}  // namespace sim
