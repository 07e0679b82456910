#pragma once
// A material as the solver uses it: moduli, derived wave speeds and the chosen EOS.
#include <cmath>
#include <variant>

#include "sim/material/eos.hpp"
#include "sim/scene/scene.hpp"

namespace sim {

struct Material {
  double rho0 = 0, bulk = 0, shear = 0;
  std::variant<LinearEos, MurnaghanEos> eos = LinearEos{0, 0};

  static Material from(const MaterialConfig& c) {
    Material m;
    m.rho0 = c.density;
    m.bulk = c.bulk_modulus;
    m.shear = c.shear_modulus;
    if (c.eos == "murnaghan")
      m.eos = MurnaghanEos{c.density, c.bulk_modulus, c.murnaghan_n};
    else
      m.eos = LinearEos{c.density, c.bulk_modulus};
    return m;
  }
  double p_wave_modulus() const { return bulk + 4.0 * shear / 3.0; }          ///< K + 4G/3
  double young() const { return 9.0 * bulk * shear / (3.0 * bulk + shear); }  ///< E
  double poisson() const { return (3.0 * bulk - 2.0 * shear) / (2.0 * (3.0 * bulk + shear)); }
  double longitudinal_speed() const { return std::sqrt(p_wave_modulus() / rho0); }  ///< c_L
  double pressure(double rho) const {
    return std::visit([&](const auto& e) { return e.pressure(rho); }, eos);
  }
  double sound_speed(double rho) const {
    return std::visit([&](const auto& e) { return e.sound_speed(rho); }, eos);
  }
  /// Volumetric energy per unit mass stored by a mean pressure p: the EOS energy u(rho*) at the
  /// density rho* whose EOS pressure is p. Using the pressure the particle carries (after damage)
  /// rather than its density keeps a damaged particle's released tension out of the energy; for
  /// small strains u = p^2 / (2 K rho0).
  double volumetric_energy(double p) const {
    return std::visit([&](const auto& e) { return e.energy(e.density(p)); }, eos);
  }
};

}  // namespace sim
