#pragma once
// Equations of state p(rho) for the volumetric response (Gray et al. 2001 use the linear one).
#include <algorithm>
#include <cmath>

namespace sim {

/// Below this density ratio no state is meaningful; the inverse EOS clamps to it (energies only).
inline constexpr double kMinDensityRatio = 1e-3;

/// p = c0^2 (rho - rho0), c0^2 = K / rho0.
struct LinearEos {
  double rho0, bulk;
  double pressure(double rho) const { return bulk / rho0 * (rho - rho0); }
  double sound_speed(double /*rho*/) const { return std::sqrt(bulk / rho0); }
  /// The density at which the EOS gives pressure p.
  double density(double p) const { return std::max(rho0 + p * rho0 / bulk, kMinDensityRatio * rho0); }
  /// Stored energy per unit mass, u(rho) = int_rho0^rho p / rho'^2 drho' = c0^2 (ln r + 1/r - 1), r =
  /// rho/rho0.
  double energy(double rho) const {
    const double r = rho / rho0;
    return bulk / rho0 * (std::log(r) + 1.0 / r - 1.0);
  }
};

/// Murnaghan: p = K/n ((rho/rho0)^n - 1); stiffens under compression, for high-speed impacts.
struct MurnaghanEos {
  double rho0, bulk, n;
  double pressure(double rho) const { return bulk / n * (std::pow(rho / rho0, n) - 1.0); }
  double sound_speed(double rho) const { return std::sqrt(bulk / rho0 * std::pow(rho / rho0, n - 1.0)); }
  double density(double p) const {
    return rho0 * std::max(std::pow(std::max(1.0 + n * p / bulk, 0.0), 1.0 / n), kMinDensityRatio);
  }
  /// u(rho) = int p / rho'^2 drho' = K / (n rho0) ((r^(n-1) - 1) / (n - 1) + 1/r - 1) (n = 1: the linear
  /// EOS).
  double energy(double rho) const {
    const double r = rho / rho0;
    const double a = std::abs(n - 1.0) < 1e-12 ? std::log(r) : (std::pow(r, n - 1.0) - 1.0) / (n - 1.0);
    return bulk / (n * rho0) * (a + 1.0 / r - 1.0);
  }
};

}  // namespace sim
