#pragma once
// Particle storage as a structure of arrays. Core fields always exist; optional fields are
// allocated only by the terms that need them (see sim/terms), so a scene that leaves a term
// out carries none of its arrays. Arrays may be reordered for locality; `id` is stable.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/plane_strain_tensor.hpp"
#include "sim/core/types.hpp"

namespace sim {

template <int D>
struct Particles {
  using V = Vec<D>;

  // Identity and bookkeeping.
  std::vector<std::int64_t> id;
  std::vector<int> body;              ///< index of the scene body the particle came from
  std::vector<int> material;          ///< index into the scene's material list
  std::vector<std::uint8_t> clamped;  ///< 1: position and velocity held fixed

  // Kinematics (always).
  std::vector<V> x, v, a;
  std::vector<double> mass;         ///< kg in 3D, kg per metre of depth in 2D
  std::vector<double> rho, drho;    ///< density and its rate
  std::vector<double> pressure;     ///< from the equation of state
  std::vector<double> sound_speed;  ///< EOS sound speed sqrt(dp/drho)
  std::vector<Mat3> stress;         ///< total stress carried (after damage), used by momentum

  // Optional: deviatoric stress ("elasticity"; advanced in place by its rate sweep).
  std::vector<StressTensor<D>> S;
  // Optional: kernel-gradient correction B_i, recomputed at every force evaluation ("corrected"
  // velocity gradient). The stress rate and the deviatoric part of the momentum sweep use it.
  std::vector<MatD<D>> gradient_correction;
  // Optional: artificial stress tensor ("artificial_stress"), its D x D block (the only part that acts).
  std::vector<MatD<D>> R;
  // Optional: damage ("damage"). We integrate D^(1/3) (eq. 1 of the paper) or D^(1/d) (Benz & Asphaug).
  std::vector<double> damage, damage_root, damage_root_rate;  // damage_root = D^(1/q), q from the growth law
  std::vector<double> strain_threshold;                       ///< activation strain eps_min per particle
  std::vector<std::uint32_t> flaw_begin;                      ///< CSR offsets into flaw_strain (weibull mode)
  std::vector<double> flaw_strain;       ///< sorted flaw activation strains (weibull mode)
  std::vector<double> effective_strain;  ///< eq. 3 effective tensile strain
  // Optional: the plate's force on the particle at the last force evaluation ("plate_contact": the
  // work over a step takes the forces at both ends). Kept with the particle, not by array
  // position, so that reordering or migrating particles carries it along.
  std::vector<V> plate_force;

  /// Ghost copies of other processes' particles, held after the owned ones (sim/parallel): passes
  /// sum over the owned particles [0, owned()) only; per-particle work may run over all. 0 alone.
  std::size_t ghosts = 0;

  std::size_t size() const { return x.size(); }
  std::size_t owned() const { return x.size() - ghosts; }

  /// Resize the always-present fields to n; optional fields are left to their terms.
  void resize_core(std::size_t n) {
    id.resize(n);
    body.resize(n, 0);
    material.resize(n, 0);
    clamped.resize(n, 0);
    x.resize(n, V::Zero());
    v.resize(n, V::Zero());
    a.resize(n, V::Zero());
    mass.resize(n, 0.0);
    rho.resize(n, 0.0);
    drho.resize(n, 0.0);
    pressure.resize(n, 0.0);
    sound_speed.resize(n, 0.0);
    stress.resize(n, Mat3::Zero());
  }

  /// Calls f(name, member) for every array with one value per particle (the optional ones too,
  /// empty when their term is not in the scene); the flaw lists (CSR) are not among them.
  template <class F>
  static void for_each_field(F&& f) {
    using P = Particles;
    f("id", &P::id), f("body", &P::body), f("material", &P::material), f("clamped", &P::clamped);
    f("x", &P::x), f("v", &P::v), f("a", &P::a), f("mass", &P::mass), f("rho", &P::rho);
    f("drho", &P::drho), f("pressure", &P::pressure), f("sound_speed", &P::sound_speed);
    f("stress", &P::stress), f("S", &P::S), f("gradient_correction", &P::gradient_correction), f("R", &P::R);
    f("damage", &P::damage), f("damage_root", &P::damage_root), f("damage_root_rate", &P::damage_root_rate);
    f("strain_threshold", &P::strain_threshold), f("effective_strain", &P::effective_strain);
    f("plate_force", &P::plate_force);
  }

  /// Bytes held by all arrays (for the memory report and the "left-out term costs nothing" test).
  std::size_t bytes() const {
    auto b = [](const auto& vec) {
      return vec.capacity() * sizeof(typename std::decay_t<decltype(vec)>::value_type);
    };
    std::size_t total = b(flaw_begin) + b(flaw_strain);
    for_each_field([&](const char*, auto field) { total += b(this->*field); });
    return total;
  }
};

/// The state a step starts from, by name, as a pointer to member: every other field a step changes
/// is recomputed from it by a force evaluation (acceleration, pressure, sound speed, stress,
/// artificial stress, effective strain, damage rate) or by the next step's rates before it is read
/// (drho). The solver's last-good copy and the restart data hold exactly these.
template <int D, class F>
void for_each_state_field(F&& f) {
  using P = Particles<D>;
  f("x", &P::x), f("v", &P::v), f("rho", &P::rho), f("S", &P::S);
  f("damage", &P::damage), f("damage_root", &P::damage_root);
}

}  // namespace sim
