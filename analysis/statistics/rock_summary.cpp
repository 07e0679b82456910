#include "analysis/statistics/rock_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace analysis {
namespace {

CumulativeMass cumulative_mass(const std::vector<const Fragment*>& counted) {
  std::vector<const Fragment*> by_size(counted);
  std::sort(by_size.begin(), by_size.end(), [](const Fragment* a, const Fragment* b) {
    return a->equivalent_diameter < b->equivalent_diameter;
  });
  double total = 0.0;
  for (const Fragment* f : by_size) total += f->mass;
  CumulativeMass c;
  double run = 0.0;
  for (const Fragment* f : by_size) {
    run += f->mass;
    c.size.push_back(f->equivalent_diameter);
    c.passing.push_back(total > 0.0 ? run / total : 0.0);
  }
  return c;
}

void direction_and_speed(const std::vector<const Fragment*>& counted, const Eigen::Vector3d& n,
                         RockSummary& s) {
  double along = 0.0, across = 0.0, mass = 0.0, mv = 0.0;
  for (const Fragment* f : counted) {
    const double vn = f->com_velocity.dot(n);
    along += f->mass * std::abs(vn);
    across += f->mass * (f->com_velocity - vn * n).norm();
    mass += f->mass;
    mv += f->mass * f->speed;
  }
  if (along + across > 0.0) s.direction_index = along / (along + across);
  if (mass > 0.0) s.mean_fragment_speed = mv / mass;
}

}  // namespace

RockSummary summarize_rock(const ParticleSet& p, const FragmentLabels& labels,
                           const std::vector<Fragment>& fragments, const RockOptions& options) {
  RockSummary s;
  s.particle_count = p.size();
  s.fragment_count_all = int(fragments.size());
  double debris = 0.0, dsum = 0.0, dmass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.total_mass += p.mass[i];
    dsum += p.damage[i];
    dmass += p.mass[i] * p.damage[i];
    if (labels.label[i] == kDebris) {
      debris += p.mass[i];
      s.max_debris_speed = std::max(s.max_debris_speed.value_or(0.0), p.v[i].norm());
    }
  }
  if (p.size() > 0) s.mean_damage = dsum / double(p.size());
  if (!(s.total_mass > 0.0)) return s;
  s.mean_damage_mass_weighted = dmass / s.total_mass;
  s.debris_mass_fraction = debris / s.total_mass;

  std::vector<const Fragment*> counted;
  double small = 0.0, largest = 0.0;
  for (const Fragment& f : fragments) {
    largest = std::max(largest, f.mass);
    if (f.count >= options.min_fragment_particles)
      counted.push_back(&f);
    else
      small += f.mass;
  }
  s.fragment_count = int(counted.size());
  s.largest_fragment_mass_fraction = largest / s.total_mass;
  s.small_fragment_mass_fraction = small / s.total_mass;
  direction_and_speed(counted, options.impact_direction.normalized(), s);

  std::vector<double> sizes, masses;
  for (const Fragment* f : counted) sizes.push_back(f->equivalent_diameter), masses.push_back(f->mass);
  s.size_histogram = log_histogram(sizes, masses, options.size_bins_per_decade);
  s.cumulative = cumulative_mass(counted);
  if (counted.size() >= kMinFragmentsForFit) {
    s.power_law = fit_cumulative_power_law(masses);
    s.rosin_rammler = fit_rosin_rammler(s.cumulative.size, s.cumulative.passing);
  }
  // Everything, the debris as one class of single particles.
  std::vector<std::pair<double, double>> classes;  // (size, mass)
  for (const Fragment& f : fragments) classes.emplace_back(f.equivalent_diameter, f.mass);
  if (debris > 0.0) {
    const double dx = labels.spacing, pi = 3.14159265358979323846;
    s.debris_class_size = p.dim == 3 ? std::cbrt(6.0 * dx * dx * dx / pi) : std::sqrt(4.0 * dx * dx / pi);
    classes.emplace_back(s.debris_class_size, debris);
  }
  std::sort(classes.begin(), classes.end());
  double run = 0.0;
  for (const auto& [size, mass] : classes) {
    run += mass;
    if (!s.cumulative_with_debris.size.empty() && s.cumulative_with_debris.size.back() == size)
      s.cumulative_with_debris.passing.back() = run / s.total_mass;
    else
      s.cumulative_with_debris.size.push_back(size),
          s.cumulative_with_debris.passing.push_back(run / s.total_mass);
  }
  return s;
}

}  // namespace analysis
