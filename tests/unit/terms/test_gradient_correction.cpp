// The kernel-gradient correction B_i: exact velocity gradients for linear fields everywhere a
// particle has a two-dimensional neighbourhood (inside, at edges, at corners), the identity where it
// has not, and the closed-form smallest singular value that decides between the two.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/build.hpp"
#include "sim/terms/elasticity.hpp"
#include "tests/support/scenes.hpp"

namespace {
using namespace testing_support;

/// Worst relative error of the stress rate 2G A over all particles of a block released with the
/// linear, traceless velocity field v = A x (the first step's rates use exactly that field).
double worst_stress_rate_error(const std::string& gradient) {
  auto scene = elastic_scene(0.001, {"continuity", "elasticity"}, {rectangle(0, 0, 0.02, 0.01)});
  scene.elasticity.velocity_gradient = gradient;
  auto solver = sim::build_solver<2>(scene);
  sim::MatD<2> A;
  A << 3.0, 1.5, 1.5, -3.0;  // 1/s
  auto& p = solver->particles();
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = A * p.x[i];
  const double dt = solver->step().dt;  // S starts at zero: after the step S = dt dS/dt
  const double G = 2.67e9;
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    worst = std::max(worst,
                     (sim::Mat3(p.S[i]).topLeftCorner<2, 2>() / dt - 2 * G * A).norm() / (2 * G * A.norm()));
  return worst;
}

TEST(GradientCorrection, ExactForLinearFieldsAtEdgesAndCorners) {
  const double corrected = worst_stress_rate_error("corrected");
  const double standard = worst_stress_rate_error("standard");
  std::printf("worst stress-rate error, linear field: corrected %.2e, standard %.2f\n", corrected, standard);
  EXPECT_LT(corrected, 1e-10);
  EXPECT_GT(standard, 0.1);  // the free edges of the uncorrected sum (why the correction exists)
}

TEST(GradientCorrection, MomentMatrixOnALatticeInsideAtEdgesAndCorners) {
  // The values the B_i = I threshold (kMinCorrectionSingularValue) is chosen against: the moment
  // matrix's smallest singular value is about 1 inside, 1/2 at a straight edge, 1/4 at a corner.
  auto scene = elastic_scene(0.001, {"continuity", "elasticity"}, {rectangle(0, 0, 0.02, 0.02)});
  auto solver = sim::build_solver<2>(scene);
  const auto& p = solver->particles();
  auto smin_at = [&](double x, double y) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if ((p.x[i] - sim::Vec<2>(x, y)).norm() < (p.x[best] - sim::Vec<2>(x, y)).norm()) best = i;
    return sim::smallest_singular_value<2>(p.gradient_correction[best].inverse());
  };
  const double inside = smin_at(0, 0), edge = smin_at(0, -0.01), corner = smin_at(-0.01, -0.01);
  std::printf("moment matrix smallest singular value: inside %.3f, edge %.3f, corner %.3f\n", inside, edge,
              corner);
  EXPECT_NEAR(inside, 1.0, 0.02);
  EXPECT_NEAR(edge, 0.5, 0.02);
  EXPECT_NEAR(corner, 0.25, 0.02);
  EXPECT_GT(corner, sim::kMinCorrectionSingularValue);  // corners are still corrected
}

TEST(GradientCorrection, IdentityForACollinearNeighbourhood) {
  // A single row of particles: the moment matrix has rank one, so B would blow up.
  auto scene = elastic_scene(0.001, {"continuity", "elasticity"}, {rectangle(0, 0, 0.02, 0.001)});
  auto solver = sim::build_solver<2>(scene);
  const auto& p = solver->particles();
  ASSERT_FALSE(p.gradient_correction.empty());
  for (const auto& B : p.gradient_correction) EXPECT_EQ(B, sim::MatD<2>::Identity());
}

TEST(GradientCorrection, SmallestSingularValueClosedForm) {
  sim::MatD<2> m;
  m << 0.743, 0.2, -0.1, 0.499;
  const double svd = Eigen::JacobiSVD<sim::MatD<2>>(m).singularValues()[1];
  EXPECT_NEAR(sim::smallest_singular_value<2>(m), svd, 1e-14);
  EXPECT_NEAR(sim::smallest_singular_value<2>(sim::MatD<2>::Identity() * 0.5), 0.5, 1e-15);
  sim::MatD<2> rank1;
  rank1 << 1, 2, 2, 4;
  EXPECT_NEAR(sim::smallest_singular_value<2>(rank1), 0.0, 1e-7);
  sim::MatD<3> m3;
  m3 << 1.0, 0.2, 0.0, -0.3, 0.5, 0.1, 0.0, 0.4, 0.8;
  EXPECT_NEAR(sim::smallest_singular_value<3>(m3), Eigen::JacobiSVD<sim::MatD<3>>(m3).singularValues()[2],
              1e-12);
}

}  // namespace
