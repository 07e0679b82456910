// Energy consistency of the elastic pair: with no dissipative term (no viscosity, no artificial
// stress) kinetic plus elastic energy of a vibrating free block must stay constant up to the
// leapfrog's bounded O(dt^2) oscillation. This holds only if the momentum equation, the continuity
// equation and the stress rate use one and the same discrete gradient (the momentum sweep must be
// the adjoint of the velocity gradient); each velocity-gradient choice is checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/build.hpp"
#include "tests/support/scenes.hpp"

namespace {
using namespace testing_support;

struct EnergyRange {
  double min = 1, max = 1;
};

/// Release a 20 mm x 20 mm sandstone block with a linear velocity field (stretch plus shear, peak
/// strain about 1e-4) and follow E/E_0 over about three periods of its lowest modes.
EnergyRange energy_range(const std::string& gradient) {
  const double a = 0.01, c_l = 2618, U = 1e-3 * c_l;
  auto scene = elastic_scene(0.001, {"continuity", "elasticity"}, {rectangle(0, 0, 2 * a, 2 * a)});
  scene.elasticity.velocity_gradient = gradient;
  auto solver = sim::build_solver<2>(scene);
  auto& p = solver->particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& x = p.x[i];
    p.v[i] = sim::Vec<2>(U * (x.x() + 0.5 * x.y()) / a, -U * x.y() / a);
  }
  solver->evaluate_forces();
  const double e0 = solver->energies().total();
  EnergyRange r;
  while (solver->time() < 3 * 4 * a / c_l * 2) {
    solver->step();
    const double e = solver->energies().total() / e0;
    r.min = std::min(r.min, e), r.max = std::max(r.max, e);
  }
  std::printf("%s gradient: E/E0 in [%.5f, %.5f] over %lld steps\n", gradient.c_str(), r.min, r.max,
              static_cast<long long>(solver->steps()));
  return r;
}

TEST(EnergyConsistency, CorrectedGradientConservesEnergyWithoutDissipation) {
  const EnergyRange r = energy_range("corrected");
  EXPECT_LT(r.max, 1.005);
  EXPECT_GT(r.min, 0.995);
}

TEST(EnergyConsistency, StandardGradientConservesEnergyWithoutDissipation) {
  const EnergyRange r = energy_range("standard");
  EXPECT_LT(r.max, 1.005);
  EXPECT_GT(r.min, 0.995);
}

}  // namespace
