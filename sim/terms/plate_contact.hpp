#pragma once
// A rigid flat plate as a penalty contact. A particle of radius r0 = dx/2 whose centre comes
// closer than r0 to the plate feels F_n = k (r0 - d) n with k = kappa (K + 4G/3) dx^(D-2), i.e. a
// spring as stiff as a particle-sized cell of the material; with the default kappa the overlap
// stays a few per cent of dx at 100 m/s. Frictionless by default; optional regularised Coulomb
// friction F_t = -mu F_n v_t / max(|v_t|, v_reg). Contact force, work and overlap are recorded.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "sim/core/reproducible_sum.hpp"
#include "sim/scene/scene.hpp"
#include "sim/terms/term.hpp"

namespace sim {

template <int D>
class PlateContact final : public Term<D> {
 public:
  PlateContact(const PlateConfig& cfg, double stiffness, double radius)
      : friction_(cfg.friction), k_(stiffness), r0_(radius) {
    for (int a = 0; a < D; ++a) {
      point_[a] = cfg.point[a];
      normal_[a] = cfg.normal[a];
    }
    normal_.normalize();
  }
  std::string name() const override { return "plate_contact"; }
  void allocate(Particles<D>& p) override { p.plate_force.assign(p.size(), Vec<D>::Zero()); }

  void finish(StepContext<D>& c) override {
    auto& p = c.p;
    const std::size_t n = p.size(), owned = p.owned();
    // Each particle's normal force and power, interleaved; the sums below run over them.
    auto& fp = c.sum_scratch();
    fit(fp, 2 * n);
    double* force = fp.data();
    double* power = fp.data() + 1;
    auto& previous = p.plate_force;  // the force at the start of the step, x_n
    double overlap = 0, min_mass = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles) reduction(max        \
                                                                                    : overlap) \
    reduction(min                                                                              \
              : min_mass)
    for (std::size_t i = 0; i < n; ++i) {
      min_mass = std::min(min_mass, p.mass[i]);
      const double fn = normal_force(p, i);
      if (i < owned && fn > 0) overlap = std::max(overlap, fn / k_);  // a ghost's is its owner's
      if (fn == 0) {
        force[2 * i] = 0.0;
        power[2 * i] = 0.5 * previous[i].dot(p.v[i]);  // leaving contact during the step
        previous[i].setZero();
        continue;
      }
      Vec<D> f = fn * normal_;
      if (friction_ > 0) {
        const Vec<D> vt = p.v[i] - p.v[i].dot(normal_) * normal_;
        // Smooth stick-slip below v_reg: a ten-thousandth of the contact spring's velocity scale
        // dx sqrt(k/m) (about the wave speed), so the force stays bounded as v_t -> 0.
        const double v_reg = 1e-4 * c.dx * std::sqrt(k_ / p.mass[i]);
        f -= friction_ * fn * vt / std::max(vt.norm(), v_reg);
      }
      p.a[i] += f / p.mass[i];
      force[2 * i] = fn;
      // Work over the step just taken, x_n -> x_{n+1} = x_n + dt v_{n+1/2}, by the mean of the
      // forces at both ends: exact for the linear spring, so an elastic bounce returns W = 0.
      // (F(x_{n+1}) . v_{n+1/2} alone overcounts by k |dx|^2 every step.)
      power[2 * i] = 0.5 * (previous[i] + f).dot(p.v[i]);
      previous[i] = f;
    }
    totals_.max_overlap = std::max(totals_.max_overlap, overlap);
    // The same totals on any thread or process count.
    const auto totals = reproducible_sums<2>(force, owned, c.reduce);  // force and power interleaved
    total_force_ = totals[0];
    total_power_ = totals[1];
    totals_.max_overlap = c.reduce.max(totals_.max_overlap);
    if (total_force_ > 0 && !totals_.first_contact) totals_.first_contact = c.time;
    min_mass_ = min_mass;  // infinite with none held: no bound from here
    ++this->sweeps;
  }
  void after_step(const StepContext<D>&, double dt) override { totals_.work += total_power_ * dt; }
  // plate_force needs no saving: finish() sets it from the positions alone.
  void save_state(io::RestartState& s) const override {
    s.scalars["plate_contact.work"] = totals_.work;
    s.scalars["plate_contact.max_overlap"] = totals_.max_overlap;
    s.scalars["plate_contact.first_contact"] = totals_.first_contact ? *totals_.first_contact : -1.0;
  }
  void keep_last_good() override { last_good_ = totals_; }
  void restore_last_good() override { totals_ = last_good_; }
  void load_state(const io::RestartState& s) override {
    totals_.work = s.scalars.at("plate_contact.work");
    totals_.max_overlap = s.scalars.at("plate_contact.max_overlap");
    const double t = s.scalars.at("plate_contact.first_contact");
    totals_.first_contact = t >= 0 ? std::optional<double>(t) : std::nullopt;
  }
  /// Resolve the contact spring: omega dt <= 0.6 (well inside leapfrog's stability bound of 2).
  TimeStepLimit time_step(const StepContext<D>&) const override {
    return {min_mass_ > 0 ? 0.6 * std::sqrt(min_mass_ / k_) : TimeStepLimit{}.dt, "contact"};
  }
  void record(io::TimeSeriesRow& row) const override {
    row.emplace_back("contact_force", total_force_);
    row.emplace_back("contact_work", totals_.work);
    row.emplace_back("max_penetration", totals_.max_overlap);
  }
  double external_work() const override { return totals_.work; }
  /// Penetration check: a particle deeper than `penetration` dx into the plate went through the
  /// penalty spring, i.e. the spring is too soft for the approach speed.
  std::optional<HealthIssue> health(const StepContext<D>& c, const HealthConfig& h) const override {
    const double bound = h.penetration * c.dx;
    std::size_t worst = 0;
    double most = 0;
    for (std::size_t i = 0; i < c.p.owned(); ++i) {  // ghosts are their owners' to check
      const double fn = normal_force(c.p, i);
      if (fn > most) worst = i, most = fn;
    }
    if (!(most / k_ > bound)) return std::nullopt;
    const double vn = -c.p.v[worst].dot(normal_);
    return HealthIssue{
        "penetration", worst,
        fmt::format("plate overlap {:.3g} dx (bound health.penetration = {} dx)", most / k_ / c.dx,
                    h.penetration),
        fmt::format(
            "the penalty spring is too soft for the approach speed ({:.4g} m/s into the plate now): a "
            "particle reaching speed v overlaps by about dx v / c_L / sqrt(plate.stiffness_factor); raise "
            "plate.stiffness_factor (the contact time step shrinks as 1/sqrt of it)",
            vn)};
  }
  std::optional<double> first_contact() const { return totals_.first_contact; }
  /// The spring's normal force on particle i at its position now (0 out of contact or clamped):
  /// the force of the last evaluation, as the particles have not moved since.
  double normal_force(const Particles<D>& p, std::size_t i) const {
    const double overlap = r0_ - (p.x[i] - point_).dot(normal_);
    return overlap <= 0 || p.clamped[i] ? 0.0 : k_ * overlap;
  }
  double max_overlap() const { return totals_.max_overlap; }
  double work() const {
    return totals_.work;
  }  ///< work done by the plate on the particles so far (J, per metre in 2D)

 private:
  Vec<D> point_ = Vec<D>::Zero(), normal_ = Vec<D>::Zero();
  double friction_, k_, r0_;
  double total_force_ = 0, total_power_ = 0, min_mass_ = 0;
  /// What accumulates over the run (not derivable from the state): restart data and rollback.
  struct Totals {
    double work = 0, max_overlap = 0;
    std::optional<double> first_contact;
  } totals_, last_good_;
};

}  // namespace sim
