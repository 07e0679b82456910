// Basic physics checks of the elastic solver: rest, translation, rigid rotation, momentum,
// determinism, and that a term left out is neither allocated nor computed.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "sim/build.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/tolerance.hpp"

namespace {
using namespace testing_support;

double max_stress(const sim::Particles<2>& p) {
  double m = 0;
  for (const auto& s : p.stress) m = std::max(m, sim::Mat3(s).cwiseAbs().maxCoeff());
  return m;
}

TEST(ElasticSolver, BodyAtRestStaysAtRest) {
  auto scene = elastic_scene(0.002, kElasticTerms, {disc(0, 0, 0.02)});
  auto solver = sim::build_solver<2>(scene);
  for (int k = 0; k < 200; ++k) solver->step();
  double vmax = 0;
  for (const auto& v : solver->particles().v) vmax = std::max(vmax, v.norm());
  EXPECT_EQ(vmax, 0.0);
  EXPECT_EQ(max_stress(solver->particles()), 0.0);
}

TEST(ElasticSolver, UniformTranslationMakesNoStress) {
  auto body = disc(0, 0, 0.02);
  body.velocity = {35.0, -20.0, 0};
  auto solver = sim::build_solver<2>(elastic_scene(0.002, kElasticTerms, {body}));
  for (int k = 0; k < 200; ++k) solver->step();
  // v_i - v_j = 0 exactly: no strain rate, no stress; round-off only in the positions.
  EXPECT_EQ(max_stress(solver->particles()), 0.0);
  for (const auto& v : solver->particles().v) EXPECT_EQ((v - sim::Vec<2>(35.0, -20.0)).norm(), 0.0);
}

// Rigid rotation: with the corrected velocity gradient the stress stays at the physical
// centrifugal scale rho w^2 R^2 (the body is released stress-free, so it rings up to about twice
// that); the standard SPH gradient makes spurious shear at the free surface.
double rotation_stress(const std::string& gradient, double& centrifugal) {
  const double R = 0.02, c_l = 2618;
  const double omega = 0.01 * c_l / R;  // rim speed 1% of c_L
  auto body = disc(0, 0, R);
  body.angular_velocity = omega;
  auto scene = elastic_scene(0.001, {"continuity", "elasticity"}, {body});
  scene.elasticity.velocity_gradient = gradient;
  auto solver = sim::build_solver<2>(scene);
  while (solver->time() < 0.5 / omega) solver->step();  // half a radian
  centrifugal = 2300 * omega * omega * R * R;
  double smax = 0;
  for (const auto& s : solver->particles().S) smax = std::max(smax, sim::Mat3(s).norm());
  return smax;
}

TEST(ElasticSolver, RigidRotationMakesOnlyCentrifugalStress) {
  double centrifugal = 0;
  const double corrected = rotation_stress("corrected", centrifugal);
  const double standard = rotation_stress("standard", centrifugal);
  std::printf("rigid rotation, max |S| / (rho w^2 R^2): corrected %.3g, standard %.3g\n",
              corrected / centrifugal, standard / centrifugal);
  EXPECT_LT(corrected, 3.0 * centrifugal);
  EXPECT_GT(standard, corrected);  // documents why the correction is the default
}

TEST(ElasticSolver, MomentumConservedInFreeCollision) {
  auto a = disc(-0.0105, 0, 0.01), b = disc(0.0105, 0.003, 0.01);
  a.velocity = {50, 0, 0};
  b.velocity = {-30, 5, 0};
  auto solver = sim::build_solver<2>(elastic_scene(0.001, kElasticTerms, {a, b}));
  const sim::Vec<2> p0 = solver->momentum();
  double mv = 0;
  for (std::size_t i = 0; i < solver->particles().size(); ++i)
    mv += solver->particles().mass[i] * solver->particles().v[i].norm();
  for (int k = 0; k < 300; ++k) solver->step();
  EXPECT_LT((solver->momentum() - p0).norm(), 1e-12 * mv);
}

TEST(ElasticSolver, RunToRunAndThreadCountIdentical) {
  auto a = disc(-0.0105, 0, 0.01), b = disc(0.0105, 0.002, 0.01);
  a.velocity = {80, 0, 0};
  b.velocity = {-80, 0, 0};
  auto scene = elastic_scene(0.001, kElasticTerms, {a, b});
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    auto s = sim::build_solver<2>(scene);
    s->set_threads(threads);
    for (int k = 0; k < 100; ++k) s->step();
    return s->particles().x;
  };
  const auto x1 = run(1), x2 = run(2), x2b = run(2);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(x1.size(), x2.size());
  for (std::size_t i = 0; i < x1.size(); ++i) {
    EXPECT_EQ(x1[i], x2[i]) << "particle " << i;
    EXPECT_EQ(x2[i], x2b[i]) << "particle " << i;
  }
}

TEST(ElasticSolver, LeftOutTermIsNeitherAllocatedNorComputed) {
  auto with = sim::build_solver<2>(elastic_scene(0.002, kElasticTerms, {disc(0, 0, 0.02)}));
  auto without = sim::build_solver<2>(elastic_scene(0.002, {"continuity", "elasticity"}, {disc(0, 0, 0.02)}));
  with->step();
  without->step();
  EXPECT_FALSE(with->particles().R.empty());
  EXPECT_TRUE(without->particles().R.empty());
  EXPECT_TRUE(without->particles().damage.empty());
  EXPECT_EQ(without->term("artificial_stress"), nullptr);
  EXPECT_EQ(without->term("artificial_viscosity"), nullptr);
  ASSERT_NE(with->term("artificial_stress"), nullptr);
  EXPECT_GT(with->term("artificial_stress")->sweeps, 0u);
  EXPECT_LT(without->particles().bytes(), with->particles().bytes());
  // A fluid-like scene without elasticity carries no deviatoric stress at all.
  auto fluid = sim::build_solver<2>(elastic_scene(0.002, {"continuity"}, {disc(0, 0, 0.02)}));
  EXPECT_TRUE(fluid->particles().S.empty());
}

}  // namespace
