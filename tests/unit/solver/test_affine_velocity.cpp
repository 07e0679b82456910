// Affine initial velocity v = velocity + G (x - origin): the built body carries exactly that field,
// a uniform expansion G = e I gives the continuity rate -rho tr(G) inside, and a pure spin gives no
// strain rate anywhere (the corrected velocity gradient is exact for linear fields).
#include <gtest/gtest.h>

#include "sim/build.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/tolerance.hpp"

namespace {
using namespace testing_support;

constexpr double kDx = 0.001, kWidth = 0.03, kHeight = 0.02;

sim::BodyConfig affine_block(std::array<std::array<double, 3>, 3> G, std::array<double, 3> origin) {
  auto b = rectangle(0.002, -0.001, kWidth, kHeight);
  b.velocity = {1.5, -2.0, 0.0};
  b.initial_velocity_gradient = G;
  b.velocity_origin = origin;
  return b;
}

// Farther than the kernel support (2h = 3 dx) from every edge.
bool interior(const sim::Vec<2>& x) {
  return std::abs(x[0] - 0.002) < kWidth / 2 - 4 * kDx && std::abs(x[1] + 0.001) < kHeight / 2 - 4 * kDx;
}

TEST(AffineVelocity, BuiltBodyCarriesTheAffineFieldExactly) {
  const std::array<std::array<double, 3>, 3> G{{{3.0, -1.0, 0}, {0.5, 2.0, 0}, {0, 0, 0}}};
  auto scene = elastic_scene(kDx, {"continuity", "elasticity"}, {affine_block(G, {0.01, 0.02, 0})});
  scene.bodies[0].angular_velocity = 4.0;  // adds omega x (x - centre), as without a gradient
  const auto p = sim::make_particles<2>(scene);
  ASSERT_GT(p.size(), 500u);
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i][0] - 0.01, dy = p.x[i][1] - 0.02;
    const double rx = p.x[i][0] - 0.002, ry = p.x[i][1] + 0.001;
    const double vx = 1.5 + 3.0 * dx - 1.0 * dy - 4.0 * ry;
    const double vy = -2.0 + 0.5 * dx + 2.0 * dy + 4.0 * rx;
    worst = std::max({worst, std::abs(p.v[i][0] - vx), std::abs(p.v[i][1] - vy)});
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(AffineVelocity, UniformExpansionGivesContinuityRateMinusRhoTraceG) {
  const double e = 50.0;  // 1/s
  auto scene = elastic_scene(kDx, {"continuity", "elasticity"},
                             {affine_block({{{e, 0, 0}, {0, e, 0}, {0, 0, 0}}}, {0.002, -0.001, 0})});
  auto solver = sim::build_solver<2>(scene);
  solver->step();  // the first step's rates come from the initial field
  const auto& p = solver->particles();
  const double rho0 = scene.materials[0].density, expected = -rho0 * 2 * e;
  std::size_t checked = 0;
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (interior(p.x[i])) {
      worst = std::max(worst, std::abs(p.drho[i] - expected) / std::abs(expected));
      ++checked;
    }
  std::printf("uniform expansion: %zu interior particles, worst relative drho error %.2e\n", checked, worst);
  EXPECT_GT(checked, 100u);
  // The uncorrected continuity sum's kernel moment on a square lattice at h = 1.5 dx (0.3 %).
  EXPECT_LT(worst, 5e-3);
}

TEST(AffineVelocity, PureSpinGivesNoStrainRate) {
  const double w = 200.0;  // rad/s
  auto scene = elastic_scene(kDx, {"continuity", "elasticity"},
                             {affine_block({{{0, -w, 0}, {w, 0, 0}, {0, 0, 0}}}, {0.0, 0.0, 0})});
  auto solver = sim::build_solver<2>(scene);
  const double dt = solver->step().dt;
  const auto& p = solver->particles();
  const double G = scene.materials[0].shear_modulus;
  double worst_stress = 0, worst_drho = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    worst_stress =
        std::max(worst_stress, sim::Mat3(p.S[i]).norm() / dt / (2 * G * w));  // relative to a shear at rate w
    if (interior(p.x[i])) worst_drho = std::max(worst_drho, std::abs(p.drho[i]) / (p.rho[i] * w));
  }
  std::printf("pure spin: worst |dS/dt| / (2 G w) %.2e, interior |drho| / (rho w) %.2e\n", worst_stress,
              worst_drho);
  EXPECT_LT(worst_stress, 1e-10);  // everywhere, free edges included
  EXPECT_LT(worst_drho, 1e-10);
}

TEST(AffineVelocity, UniaxialStrainRateCaseGivesItsKnownContinuityRate) {
  const auto scene =
      sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/cases/validation/uniaxial_strain_rate.toml",
                      {"output.dir=" + ::testing::TempDir() + "sphfrac-uniaxial"});
  const double e = scene.bodies[0].initial_velocity_gradient[0][0];
  ASSERT_GT(e, 0.0);
  auto solver = sim::build_solver<2>(scene);
  solver->step();
  const auto& p = solver->particles();
  const double expected = -scene.materials[0].density * e, half_w = 0.02, half_h = 0.01,
               margin = 4 * scene.spacing;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(p.x[i][0]) < half_w - margin && std::abs(p.x[i][1]) < half_h - margin) {
      EXPECT_REL("drho/dt", p.drho[i], expected, 5e-3);
      ++checked;
    }
  EXPECT_GT(checked, 200u);
}

}  // namespace
