#include "sim/build.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sim/geometry/lattice.hpp"
#include "sim/geometry/shapes.hpp"
#include "sim/neighbor/verlet_list.hpp"
#include "sim/terms/artificial_stress.hpp"
#include "sim/terms/artificial_viscosity.hpp"
#include "sim/terms/continuity.hpp"
#include "sim/terms/damage.hpp"
#include "sim/terms/elasticity.hpp"
#include "sim/terms/plate_contact.hpp"

namespace sim {

double flaw_volume(const FlawConfig& flaws, int dimension, double cell, double dx) {
  if (dimension == 3) return cell;
  // 2D: the particle stands for an area `cell` (about dx^2); give it a depth.
  return flaws.volume_rule_2d == "dx^2*depth" ? cell * flaws.depth : cell * dx;
}

template <int D>
Particles<D> make_particles(const Scene& scene) {
  Particles<D> p;
  std::size_t next = 0;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const BodyConfig& body = scene.bodies[b];
    const auto pts = fill_body(body, D, scene.spacing);
    if (pts.empty())
      throw SceneError(scene.source, fmt::format("bodies.{}", b), body.name, "body has no particles");
    const int mat = scene.material_index(body.material);
    const MaterialConfig& mc = scene.materials[mat];
    // Mass from the exact shape area so the body's total mass is right whatever the lattice.
    const double mass = mc.density * body_area(body, D) / pts.size();
    p.resize_core(next + pts.size());
    Vec<D> centre;
    for (int a = 0; a < D; ++a) centre[a] = body.center[a];
    for (std::size_t q = 0; q < pts.size(); ++q, ++next) {
      const std::size_t i = next;
      p.id[i] = static_cast<std::int64_t>(i);
      p.body[i] = static_cast<int>(b);
      p.material[i] = mat;
      p.x[i] = pts[q].head<D>();
      p.mass[i] = mass;
      p.rho[i] = mc.density;
      for (int a = 0; a < D; ++a) p.v[i][a] = body.velocity[a];
      const Vec<D> r = p.x[i] - centre;  // rigid rotation about z: v += omega x r
      p.v[i][0] += -body.angular_velocity * r[1];
      p.v[i][1] += body.angular_velocity * r[0];
      for (int a = 0; a < D; ++a)  // affine part: v += G (x - origin)
        for (int c = 0; c < D; ++c)
          p.v[i][a] += body.initial_velocity_gradient[a][c] * (p.x[i][c] - body.velocity_origin[c]);
      bool clamp = body.clamp_all;
      for (const auto& box : body.clamp) {
        bool inside = true;
        for (int a = 0; a < D; ++a) inside &= p.x[i][a] >= box.min[a] && p.x[i][a] <= box.max[a];
        clamp |= inside;
      }
      if (clamp) {
        p.clamped[i] = 1;
        p.v[i].setZero();
      }
    }
  }
  return p;
}

template <int D>
static std::unique_ptr<Term<D>> make_damage(const Scene& scene, const Particles<D>& p) {
  std::vector<DamageMaterial> mats;
  for (const auto& mc : scene.materials) {
    DamageMaterial dm;
    const Material m = Material::from(mc);
    if (mc.flaws) {
      dm.k_per_m3 = k_in_per_m3(mc.flaws->k, mc.flaws->k_unit);
      dm.m = mc.flaws->m;
    }
    dm.strain_modulus = scene.damage.strain_measure == "young" ? m.young() : m.p_wave_modulus();
    dm.crack_speed = scene.damage.crack_speed_factor * m.longitudinal_speed();
    dm.alpha = grady_kipp_alpha(dm.k_per_m3, dm.m, dm.crack_speed);
    mats.push_back(dm);
  }
  const std::size_t n = p.size();
  std::vector<std::vector<double>> flaws_of(n);
  // Group particles by body; each body gets its own flaw population and seed.
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    std::vector<std::size_t> members;
    double body_volume = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (p.body[i] == static_cast<int>(b)) members.push_back(i);
    if (members.empty()) continue;
    const MaterialConfig& mc = scene.materials[p.material[members[0]]];
    const FlawConfig& fc = *mc.flaws;
    const double k = k_in_per_m3(fc.k, fc.k_unit);
    for (std::size_t i : members) {
      const double v = flaw_volume(fc, D, p.mass[i] / mc.density, scene.spacing);
      body_volume += v;
      if (fc.mode == "threshold") flaws_of[i].push_back(weakest_flaw_strain(k, fc.m, v));
    }
    if (fc.mode == "weibull")
      assign_weibull_flaws(members, body_volume, k, fc.m, scene.seed * 1000003ULL + b, flaws_of);
  }
  FlawSet flaws = pack_flaws(std::move(flaws_of));
  bool any_list = false;
  for (const auto& mc : scene.materials) any_list |= mc.flaws && mc.flaws->mode == "weibull";
  if (!any_list) {  // threshold mode: one strain per particle, no flaw lists
    flaws.begin.clear();
    flaws.strain.clear();
  }
  std::vector<double> initial(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) initial[i] = scene.bodies[p.body[i]].initial_damage;
  return std::make_unique<Damage<D>>(scene.damage, std::move(mats), std::move(flaws), std::move(initial));
}

template <int D>
std::vector<std::unique_ptr<Term<D>>> make_terms(const Scene& scene, const Particles<D>& p) {
  std::vector<std::unique_ptr<Term<D>>> terms;
  // Phase order: damage must change the stress before the artificial stress reads it, and its
  // rate is computed before contact; the rest are independent sweeps.
  if (scene.has_term("damage")) terms.push_back(make_damage<D>(scene, p));
  if (scene.has_term("continuity")) terms.push_back(std::make_unique<Continuity<D>>());
  if (scene.has_term("elasticity"))
    terms.push_back(std::make_unique<Elasticity<D>>(scene.elasticity.velocity_gradient != "standard"));
  if (scene.has_term("artificial_viscosity"))
    terms.push_back(std::make_unique<ArtificialViscosity<D>>(scene.viscosity, scene.time.cfl));
  if (scene.has_term("artificial_stress"))
    terms.push_back(std::make_unique<ArtificialStress<D>>(scene.artificial_stress));
  if (scene.has_term("plate_contact")) {
    double modulus = 0;
    for (const auto& mc : scene.materials) modulus = std::max(modulus, Material::from(mc).p_wave_modulus());
    const double k = scene.plate.stiffness_factor * modulus * std::pow(scene.spacing, D - 2);
    terms.push_back(std::make_unique<PlateContact<D>>(scene.plate, k, 0.5 * scene.spacing));
  }
  return terms;
}

template <int D>
std::unique_ptr<Solver<D>> build_solver(const Scene& scene, std::unique_ptr<Halo<D>> halo) {
  Particles<D> p = make_particles<D>(scene);
  SolverSetup<D> setup;
  setup.kernel = Kernel<D>::make(scene.kernel, scene.smoothing_factor * scene.spacing);
  for (const auto& mc : scene.materials) setup.materials.push_back(Material::from(mc));
  setup.dx = scene.spacing;
  setup.time = scene.time;
  setup.health = scene.health;
  setup.escape_margin = scene.domain.escape_margin;
  for (int a = 0; a < D; ++a) {
    setup.box.periodic[a] = scene.domain.periodic[a];
    setup.box.min[a] = scene.domain.min[a];
    setup.box.max[a] = scene.domain.max[a];
  }
  auto terms = make_terms<D>(scene, p);
  auto search = std::make_unique<VerletList<D>>(setup.box);
  return std::make_unique<Solver<D>>(std::move(p), std::move(setup), std::move(terms), std::move(search),
                                     std::move(halo));
}

template Particles<2> make_particles<2>(const Scene&);
template Particles<3> make_particles<3>(const Scene&);
template std::vector<std::unique_ptr<Term<2>>> make_terms<2>(const Scene&, const Particles<2>&);
template std::vector<std::unique_ptr<Term<3>>> make_terms<3>(const Scene&, const Particles<3>&);
template std::unique_ptr<Solver<2>> build_solver<2>(const Scene&, std::unique_ptr<Halo<2>>);
template std::unique_ptr<Solver<3>> build_solver<3>(const Scene&, std::unique_ptr<Halo<3>>);

}  // namespace sim
