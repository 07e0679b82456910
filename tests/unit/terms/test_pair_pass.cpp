// The fused passes (terms/pair_pass.hpp): walking the neighbours once for several terms gives
// every particle the same bits as one walk per term, in any order of composition that keeps the
// stores in order; and the forces pass conserves linear momentum (every pair function is
// antisymmetric in i and j), checked on a paper disc in mid-impact (damage, plate, stress waves).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <variant>

#include "sim/build.hpp"
#include "sim/core/thread_tuner.hpp"
#include "sim/scene/scene_toml.hpp"
#include "sim/terms/artificial_stress.hpp"
#include "sim/terms/artificial_viscosity.hpp"
#include "sim/terms/continuity.hpp"
#include "sim/terms/elasticity.hpp"
#include "sim/terms/momentum.hpp"
#include "sim/terms/pair_pass.hpp"

namespace {

struct DiscInImpact {
  sim::Scene scene;
  std::unique_ptr<sim::Solver<2>> solver;
  DiscInImpact() {
    scene = sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml",
                            {"target_count=1500", "output.dir=\"/tmp\""});
    solver = sim::build_solver<2>(scene);
    for (int k = 0; k < 60; ++k) solver->step();  // into contact: stress, damage, approaching pairs
  }
};

TEST(PairPass, FusedForcesEqualOneWalkPerTermBitForBit) {
  DiscInImpact d;
  sim::Particles<2> p = d.solver->particles();
  const auto& pairs = d.solver->pairs();
  const std::size_t n = p.size();
  sim::StepContext<2> ctx{p, pairs, d.solver->setup().kernel, d.solver->setup().materials, d.scene.spacing,
                          0, 0};
  std::vector<sim::MatD<2>> s(n);
  for (std::size_t i = 0; i < n; ++i)
    s[i] = sim::scaled_stress<2>(p.stress[i], p.rho[i], &p.gradient_correction[i]);
  sim::ArtificialViscosity<2> viscosity(d.scene.viscosity, d.scene.time.cfl);
  sim::ArtificialStress<2> stress(d.scene.artificial_stress);
  sim::MomentumPair<2> momentum{s.data()};

  viscosity.prepare(ctx);
  auto viscous = viscosity.pair(ctx);
  ASSERT_EQ(d.scene.artificial_stress.n, 4.0);  // the paper's n, two squarings (the Quartic form)
  auto tensile =
      std::get<sim::ArtificialStress<2>::Pair<sim::ArtificialStress<2>::Quartic>>(stress.pair(ctx));
  sim::gather<2>(pairs, p, n, momentum, viscous, tensile);
  const auto fused = p.a;

  sim::gather<2>(pairs, p, n, momentum);
  sim::gather<2>(pairs, p, n, viscous);
  sim::gather<2>(pairs, p, n, tensile);
  std::size_t moving = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(fused[i], p.a[i]) << "particle " << i;
    moving += fused[i].norm() > 0;
  }
  EXPECT_GT(moving, n / 2);

  // Linear momentum: sum_i m_i a_i vanishes to round-off against the sum of |m_i a_i|.
  sim::Vec<2> total = sim::Vec<2>::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += p.mass[i] * fused[i];
    scale += p.mass[i] * fused[i].norm();
  }
  EXPECT_LT(total.norm(), 1e-12 * scale);
}

// Artificial stress's pair function has one form per kind of exponent, chosen once per pass: two
// squarings for the usual n = 4, pow() for any other. Either form is the term's formula
// m_j f^n (R_i + R_j) grad_i W_ij, f = W(r) / W(dx), summed over every visit (against pow(f, n): exact
// for n = 3, within the squarings' rounding for n = 4); and compose() walks the form it holds.
TEST(PairPass, ArtificialStressIsItsFormulaForEveryExponent) {
  DiscInImpact d;
  for (const double exponent : {4.0, 3.0}) {
    sim::Particles<2> p = d.solver->particles();
    const auto& pairs = d.solver->pairs();
    const std::size_t n = p.size();
    sim::StepContext<2> ctx{p, pairs, d.solver->setup().kernel, d.solver->setup().materials, d.scene.spacing,
                            0, 0};
    sim::ArtificialStressConfig cfg = d.scene.artificial_stress;
    cfg.n = exponent;
    sim::ArtificialStress<2> stress(cfg);
    stress.prepare(ctx);
    const auto form = stress.pair(ctx);
    EXPECT_EQ(form.index(), exponent == 4.0 ? 0u : 1u) << "n = " << exponent;
    const double w_dx = d.solver->setup().kernel.w(d.scene.spacing);
    std::vector<sim::Vec<2>> want(n, sim::Vec<2>::Zero());
    double largest = 0;
    for (std::size_t i = 0; i < n; ++i) {
      pairs.for_each_neighbor(i, [&](const sim::PairView<2>& q) {
        want[i] += p.mass[q.j] * std::pow(q.w / w_dx, exponent) * ((p.R[i] + p.R[q.j]) * q.grad_w);
      });
      largest = std::max(largest, want[i].norm());
    }
    ASSERT_GT(largest, 0);
    for (auto& a : p.a) a.setZero();
    sim::compose([&](const auto&... pair) { sim::gather<2>(pairs, p, n, pair...); }, std::tuple<>(),
                 std::optional(form));
    for (std::size_t i = 0; i < n; ++i) {
      if (exponent == 3.0)
        ASSERT_EQ(p.a[i], want[i]) << "particle " << i;
      else
        ASSERT_LE((p.a[i] - want[i]).norm(), 1e-14 * largest) << "particle " << i;
    }
  }
}

// Viscosity forms each Pi_ij once, at the pair's lower index, and finds it again in a short ring
// from the other side (terms/artificial_viscosity.hpp), or, where the ring would be long, in an
// array by pair formed before the pass: every visit must see the bits of Monaghan's formula formed
// right there, on one thread, two and three (where a thread forms the rows before its own that it
// reaches back to; the threads' rows are cut by neighbour count, sim/core/balanced_range.hpp).
void expect_viscosity_is_pi_formed_at_every_visit(const sim::Solver<2>& solver, const sim::Scene& scene,
                                                  bool formed_before_pass) {
  sim::Particles<2> p = solver.particles();
  const auto& pairs = solver.pairs();
  const std::size_t n = p.size();
  ASSERT_GE(n, sim::kMinParallelParticles);
  const auto& cfg = scene.viscosity;
  const double h = solver.setup().kernel.h;
  std::vector<sim::Vec<2>> want(n, sim::Vec<2>::Zero());
  std::size_t approaching = 0;
  for (std::size_t i = 0; i < n; ++i)
    pairs.for_each_neighbor(i, [&](const sim::PairView<2>& q) {
      const double vr = (p.v[i] - p.v[q.j]).dot(q.dx);
      double pi = 0;
      if (vr < 0) {
        const double r = std::sqrt(q.dx.squaredNorm());
        const double mu = h * vr / (r * r + cfg.eta * cfg.eta * h * h);
        pi = (-cfg.alpha * (0.5 * (p.sound_speed[i] + p.sound_speed[q.j])) * mu + cfg.beta * mu * mu) /
             (0.5 * (p.rho[i] + p.rho[q.j]));
        ++approaching;
      }
      want[i] -= p.mass[q.j] * pi * q.grad_w;
    });
  EXPECT_GT(approaching, n / 4);
  sim::StepContext<2> ctx{p, pairs, solver.setup().kernel, solver.setup().materials, scene.spacing, 0, 0};
  for (int threads : {1, 2, 3}) {
    const sim::ScopedThreads scoped(threads);
    sim::ArtificialViscosity<2> viscosity(cfg, scene.time.cfl);
    viscosity.prepare(ctx);
    EXPECT_EQ(viscosity.formed_before_pass(), formed_before_pass);
    for (auto& a : p.a) a.setZero();
    sim::gather<2>(pairs, p, n, viscosity.pair(ctx));
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(p.a[i], want[i]) << "particle " << i << ", threads " << threads;
  }
}

TEST(PairPass, ViscosityFromItsRingEqualsPiFormedAtEveryVisit) {
  DiscInImpact d;
  expect_viscosity_is_pi_formed_at_every_visit(*d.solver, d.scene, false);
}

// Periodic in x: the slab's two ends collide through the face. They are near each other in the
// particle order (the cells are binned row by row along x), so the ring serves.
TEST(PairPass, ViscosityAcrossAPeriodicFaceEqualsPiFormedAtEveryVisit) {
  const sim::Scene scene =
      sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/tests/parallel/periodic_slab.toml",
                      {"spacing=0.001", "output.dir=\"/tmp\""});
  auto solver = sim::build_solver<2>(scene);
  for (int k = 0; k < 5; ++k) solver->step();
  expect_viscosity_is_pi_formed_at_every_visit(*solver, scene, false);
}

// Periodic in y instead, and compressed along x: the neighbours through the face are the first and
// the last rows of cells, as far apart in the order as can be. A ring would be as long as the pairs
// on every thread: every Pi_ij is formed before the pass instead.
TEST(PairPass, ViscosityWithNeighboursFarApartInTheOrderEqualsPiFormedAtEveryVisit) {
  const sim::Scene scene =
      sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/tests/parallel/periodic_slab.toml",
                      {"spacing=0.001", "output.dir=\"/tmp\"", "domain.periodic=[false, true]",
                       "bodies.0.initial_velocity_gradient=[[-1000.0, 0.0], [0.0, 0.0]]",
                       "domain.min=[-0.1, 0.0]", "domain.max=[0.2, 0.02]"});
  auto solver = sim::build_solver<2>(scene);
  for (int k = 0; k < 5; ++k) solver->step();
  expect_viscosity_is_pi_formed_at_every_visit(*solver, scene, true);
}

TEST(PairPass, FusedRatesEqualOneWalkPerTermBitForBit) {
  DiscInImpact d;
  sim::Particles<2> fused = d.solver->particles(), alone = fused;
  const auto& pairs = d.solver->pairs();
  const std::size_t n = fused.size();
  const double dt = 1e-8;
  const auto& kernel = d.solver->setup().kernel;
  const auto& materials = d.solver->setup().materials;
  sim::StepContext<2> cf{fused, pairs, kernel, materials, d.scene.spacing, 0, dt};
  sim::StepContext<2> ca{alone, pairs, kernel, materials, d.scene.spacing, 0, dt};
  sim::Continuity<2> continuity;
  sim::Elasticity<2> elasticity(true);
  auto c1 = continuity.pair(cf);
  auto e1 = elasticity.pair(cf);
  sim::gather<2>(pairs, fused, n, c1, e1);
  auto c2 = continuity.pair(ca);
  auto e2 = elasticity.pair(ca);
  sim::gather<2>(pairs, alone, n, e2);  // the other order: the two terms touch different fields
  sim::gather<2>(pairs, alone, n, c2);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(fused.drho[i], alone.drho[i]) << "particle " << i;
    ASSERT_EQ(fused.S[i], alone.S[i]) << "particle " << i;
    changed += fused.S[i] != d.solver->particles().S[i];
  }
  EXPECT_GT(changed, n / 2);
}

TEST(PairPass, ComposeKeepsOnlyTheChosenTermsInOrder) {
  std::string order;
  struct Named {
    char c;
  };
  std::optional<Named> a = Named{'a'}, none, b = Named{'b'};
  sim::compose(
      [&](auto&... t) {
        order.clear();
        ((order += t.c), ...);
      },
      std::tuple<Named>(Named{'m'}), a, none, b);
  EXPECT_EQ(order, "mab");
}

}  // namespace
