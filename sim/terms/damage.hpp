#pragma once
// Grady-Kipp damage (paper eqs. 1-3) driven by the effective tensile strain of the undamaged
// (trial) stress, applied to the stress the particle transmits by the scene's policy.
//  prepare(): eps = sigma_max / M (M = K + 4G/3, eq. 3; or E), then stress <- damaged_stress(stress, D)
//  finish():  rate of D^(1/q): eq. 1 (q = 3) or Benz & Asphaug n_active C_g / R_s (q = d)
//  update():  integrate, capped at D = 1 (Benz & Asphaug: at n_active / n_flaws)
#include <algorithm>
#include <cmath>

#include "sim/core/reproducible_sum.hpp"
#include "sim/material/damage_model.hpp"
#include "sim/material/flaws.hpp"
#include "sim/scene/scene.hpp"
#include "sim/terms/term.hpp"

namespace sim {

/// Per-material constants of the damage law.
struct DamageMaterial {
  double k_per_m3 = 0, m = 0;
  double strain_modulus = 0;  ///< K + 4G/3 (melosh) or E (young)
  double crack_speed = 0;     ///< C_g
  double alpha = 0;           ///< eq. 2
};

template <int D>
class Damage final : public Term<D> {
 public:
  /// `initial`: damage each particle starts with (empty: all zero), from bodies.initial_damage.
  Damage(const DamageConfig& cfg, std::vector<DamageMaterial> mats, FlawSet flaws,
         std::vector<double> initial = {})
      : policy_(damage_policy_from(cfg.policy)),
        benz_asphaug_(cfg.growth_law == "benz_asphaug"),
        max_increment_(cfg.max_increment),
        mats_(std::move(mats)),
        flaws_(std::move(flaws)),
        initial_(std::move(initial)) {}
  std::string name() const override { return "damage"; }
  /// Exponent q of the integrated variable D^(1/q).
  double root() const { return benz_asphaug_ ? D : 3.0; }

  void allocate(Particles<D>& p) override {
    const std::size_t n = p.size();
    p.damage.assign(n, 0.0);
    p.damage_root.assign(n, 0.0);
    for (std::size_t i = 0; i < n && i < initial_.size(); ++i) {
      p.damage[i] = initial_[i];
      p.damage_root[i] = std::pow(initial_[i], 1.0 / root());
    }
    p.damage_root_rate.assign(n, 0.0);
    p.effective_strain.assign(n, 0.0);
    p.strain_threshold = std::move(flaws_.threshold);
    p.flaw_begin = std::move(flaws_.begin);
    p.flaw_strain = std::move(flaws_.strain);
  }

  void prepare(StepContext<D>& c) override {
    auto& p = c.p;
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i) {
      const DamageMaterial& dm = mats_[p.material[i]];
      p.effective_strain[i] = std::max(max_principal(p.stress[i]), 0.0) / dm.strain_modulus;
      p.stress[i] = damaged_stress(p.stress[i], p.damage[i], policy_);
    }
    ++this->sweeps;
  }

  void finish(StepContext<D>& c) override {
    auto& p = c.p;
    const std::size_t n = p.size(), owned = p.owned();
    // The volume-weighted mean damage of this state, for the time series (reproducible sums: the
    // same answer on any thread or process count), from V_i and V_i D_i, interleaved, filled in the
    // rates' loop. Derived here, so a rollback or a restart needs nothing kept.
    auto& volumes = c.sum_scratch();
    fit(volumes, 2 * owned);
    double rate_max = 0;
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles) reduction(max : rate_max)
    for (std::size_t i = 0; i < n; ++i) {
      if (i < owned) {
        volumes[2 * i] = p.mass[i] / p.rho[i];
        volumes[2 * i + 1] = volumes[2 * i] * p.damage[i];
      }
      const DamageMaterial& dm = mats_[p.material[i]];
      const double eps = p.effective_strain[i];
      double rate = 0;
      if (benz_asphaug_) {
        const int active = active_flaws(p, i, eps);
        const double size = std::pow(p.mass[i] / p.rho[i], 1.0 / D);
        rate = benz_asphaug_rate(active, dm.crack_speed, size);
      } else {
        rate = grady_kipp_rate(eps, p.strain_threshold[i], dm.alpha, dm.m);
      }
      if (p.damage_root[i] >= cap(p, i, eps)) rate = 0;  // fully damaged: nothing left to grow
      p.damage_root_rate[i] = rate;
      rate_max = std::max(rate_max, rate);
    }
    rate_max_ = rate_max;
    const auto sums = reproducible_sums<2>(volumes.data(), owned, c.reduce);
    const double volume = sums[0], damaged = sums[1];
    mean_damage_ = volume > 0 ? damaged / volume : 0;
    ++this->sweeps;
  }

  void update(Particles<D>& p, double dt) override {
    const std::size_t n = p.size();
    const double q = root();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
    for (std::size_t i = 0; i < n; ++i) {
      if (p.damage_root_rate[i] == 0) continue;
      const double limit = cap(p, i, p.effective_strain[i]);
      p.damage_root[i] =
          std::clamp(p.damage_root[i] + dt * p.damage_root_rate[i], 0.0, std::max(limit, p.damage_root[i]));
      p.damage[i] = std::min(1.0, std::pow(p.damage_root[i], q));
    }
  }

  /// Benz & Asphaug style: D^(1/q) may change by at most max_increment in one step.
  TimeStepLimit time_step(const StepContext<D>&) const override {
    return {rate_max_ > 0 ? max_increment_ / rate_max_ : TimeStepLimit{}.dt, "damage"};
  }

  void record(io::TimeSeriesRow& row) const override { row.emplace_back("mean_damage", mean_damage_); }

 private:
  int active_flaws(const Particles<D>& p, std::size_t i, double eps) const {
    if (p.flaw_begin.empty()) return eps > p.strain_threshold[i] ? 1 : 0;
    const auto b = p.flaw_strain.begin() + p.flaw_begin[i], e = p.flaw_strain.begin() + p.flaw_begin[i + 1];
    return static_cast<int>(std::lower_bound(b, e, eps) - b);
  }
  /// Upper bound of D^(1/q): 1, or (n_active / n_flaws)^(1/q) for Benz & Asphaug with flaw lists.
  double cap(const Particles<D>& p, std::size_t i, double eps) const {
    if (!benz_asphaug_ || p.flaw_begin.empty()) return 1.0;
    const double total = p.flaw_begin[i + 1] - p.flaw_begin[i];
    return std::pow(active_flaws(p, i, eps) / total, 1.0 / root());
  }

  DamagePolicy policy_;
  bool benz_asphaug_;
  double max_increment_;
  std::vector<DamageMaterial> mats_;
  FlawSet flaws_;
  std::vector<double> initial_;
  double rate_max_ = 0, mean_damage_ = 0;
};

}  // namespace sim
