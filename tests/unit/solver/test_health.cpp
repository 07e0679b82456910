// The solver's health checks: each one fires on a scene built to trip it, names the check, the
// particle and the quantity, and a run that stops writes its last good state, never a NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include "analysis/io/read_particles.hpp"
#include "sim/build.hpp"
#include "sim/run.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/scenes.hpp"

namespace {
using namespace testing_support;
namespace fs = std::filesystem;

const std::vector<std::string> kPlateTerms{"continuity", "elasticity", "artificial_viscosity",
                                           "artificial_stress", "plate_contact"};

// Step until the solver throws or `end` is reached; returns the error (check "none" if none).
sim::SolverError run_until_error(sim::Solver<2>& solver, double end) {
  try {
    while (solver.time() < end) solver.step();
  } catch (const sim::SolverError& e) {
    return e;
  }
  return sim::SolverError("none", -1, "", solver.time(), solver.steps(), "no health check failed");
}

// A small disc dropped on the plate.
sim::Scene drop(double speed, double dx = 0.002, double radius = 0.02) {
  auto body = disc(0, radius, radius);
  body.velocity = {0, -speed, 0};
  auto scene = elastic_scene(dx, kPlateTerms, {body});
  scene.plate.enabled = true;
  scene.time.end = 40 * radius / 2618;
  return scene;
}

TEST(Health, UnstableCflIsCaughtBeforeAnyNaN) {
  // CFL 2 with the force criterion relaxed: leapfrog on the elastic waves is unstable (Gray et al.
  // 2001 run at 0.3); no plate, so the contact criterion does not rescue the step. A disc flying
  // into another exercises the pair forces.
  auto a = disc(-0.0105, 0, 0.01), b = disc(0.0105, 0, 0.01);
  a.velocity = {50, 0, 0};
  b.velocity = {-50, 0, 0};
  auto scene = elastic_scene(0.001, kElasticTerms, {a, b});
  scene.time.cfl = 2.0;
  scene.time.force_factor = 100.0;
  auto solver = sim::build_solver<2>(scene);
  const auto e = run_until_error(*solver, 2e-4);
  std::printf("unstable CFL: %s\n", e.what());
  EXPECT_EQ(e.check, "energy_growth");  // the growth is seen while the state is still finite
  EXPECT_GE(e.particle, 0);
  // The same scene at CFL 0.3 is healthy over twice the time it took to fail.
  scene.time.cfl = 0.3;
  auto stable = sim::build_solver<2>(scene);
  EXPECT_EQ(run_until_error(*stable, 2 * e.time).check, "none");
}

TEST(Health, WithoutTheEnergyBoundTheUnstableRunIsStillStopped) {
  auto a = disc(-0.0105, 0, 0.01), b = disc(0.0105, 0, 0.01);
  a.velocity = {50, 0, 0};
  b.velocity = {-50, 0, 0};
  auto scene = elastic_scene(0.001, kElasticTerms, {a, b});
  scene.time.cfl = 2.0;
  scene.time.force_factor = 100.0;
  scene.health.energy_growth = 1e300;  // effectively off: the other checks must catch it
  auto solver = sim::build_solver<2>(scene);
  const auto e = run_until_error(*solver, 2e-3);
  std::printf("unstable CFL, no energy bound: %s\n", e.what());
  EXPECT_TRUE(e.check == "non_finite" || e.check == "dt_floor" || e.check == "escape") << e.check;
}

TEST(Health, PenetrationOfASoftPlateIsNamed) {
  auto scene = drop(1000);
  scene.plate.stiffness_factor = 0.01;  // overlap ~ dx v / c_L / sqrt(0.01) = 3.8 dx
  auto solver = sim::build_solver<2>(scene);
  const auto e = run_until_error(*solver, scene.time.end);
  EXPECT_EQ(e.check, "penetration") << e.what();
  EXPECT_NE(std::string(e.what()).find("stiffness_factor"), std::string::npos);
  // The default stiffness at 100 m/s stays well inside the bound.
  auto ok = sim::build_solver<2>(drop(100));
  EXPECT_EQ(run_until_error(*ok, 2e-5).check, "none");
}

TEST(Health, EscapeFromTheBoundingRegion) {
  auto body = disc(0, 0, 0.01);
  body.velocity = {100, 0, 0};
  auto scene = elastic_scene(0.002, kElasticTerms, {body});
  scene.domain.escape_margin = 0.05;  // region: start box grown by 0.05 x 0.016 m = 0.8 mm
  auto solver = sim::build_solver<2>(scene);
  const auto e = run_until_error(*solver, 1e-4);  // 10 mm of flight
  EXPECT_EQ(e.check, "escape") << e.what();
  EXPECT_LT(e.time, 2e-5);
}

TEST(Health, TimeStepFloor) {
  // Murnaghan stiffens under compression, so the CFL step shrinks in a head-on collision; a floor
  // just under the first step must trip on it, the default floor (1e-3) must not.
  auto a = disc(-0.0105, 0, 0.01), b = disc(0.0105, 0, 0.01);
  a.velocity = {500, 0, 0};
  b.velocity = {-500, 0, 0};
  auto scene = elastic_scene(0.001, kElasticTerms, {a, b});
  scene.materials[0].eos = "murnaghan";
  scene.health.dt_floor = 0.99;
  auto solver = sim::build_solver<2>(scene);
  const auto e = run_until_error(*solver, 3e-5);
  EXPECT_EQ(e.check, "dt_floor") << e.what();
  scene.health.dt_floor = 1e-3;
  auto ok = sim::build_solver<2>(scene);
  EXPECT_EQ(run_until_error(*ok, 3e-5).check, "none");
}

TEST(Health, RestoreLastGoodPutsBackTheStateBeforeTheFailedStep) {
  auto body = disc(0, 0, 0.01);
  body.velocity = {100, 0, 0};
  auto scene = elastic_scene(0.002, kElasticTerms, {body});
  scene.domain.escape_margin = 0.05;
  auto solver = sim::build_solver<2>(scene);
  sim::Particles<2> before;
  double t_before = 0;
  try {
    for (;;) {
      before = solver->particles();
      t_before = solver->time();
      solver->step();
    }
  } catch (const sim::SolverError&) {
  }
  solver->restore_last_good();
  EXPECT_EQ(solver->time(), t_before);
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(solver->particles().x[i], before.x[i]);
}

// The last-good copy holds only the state proper; the rest is recomputed on restore. Rolling back
// a step of the paper disc, damage growing, must give every field back bit for bit but the rates
// of the step taken from it (drho, which the next step recomputes before reading them), and
// the run must go on exactly as one that never rolled back.
TEST(Health, RestoreLastGoodRecomputesEveryDerivedFieldBitForBit) {
  const auto scene =
      sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml", {"output.dir=\"/tmp\""});
  auto solver = sim::build_solver<2>(scene), straight = sim::build_solver<2>(scene);
  for (int k = 0; k < 300; ++k) solver->step(), straight->step();
  const sim::Particles<2> before = std::as_const(*solver).particles();
  const double t_before = solver->time();
  const auto steps_before = solver->steps();
  solver->step();
  solver->restore_last_good();
  EXPECT_EQ(solver->time(), t_before);
  EXPECT_EQ(solver->steps(), steps_before);
  double max_damage = 0;
  for (double d : before.damage) max_damage = std::max(max_damage, d);
  EXPECT_GT(max_damage, 0.0);  // the rollback covered damage growth, not just free flight
  int compared = 0;
  auto same = [&](const sim::Particles<2>& a, const sim::Particles<2>& b, const char* name, auto field) {
    ASSERT_EQ((a.*field).size(), (b.*field).size()) << name;
    ASSERT_FALSE((a.*field).empty()) << name;
    for (std::size_t i = 0; i < (b.*field).size(); ++i)
      ASSERT_TRUE((a.*field)[i] == (b.*field)[i]) << name << " of particle " << i;
    ++compared;
  };
  using P = sim::Particles<2>;
  auto every_field = [&](const P& a, const P& b) {
    same(a, b, "x", &P::x), same(a, b, "v", &P::v), same(a, b, "rho", &P::rho), same(a, b, "S", &P::S);
    same(a, b, "damage", &P::damage), same(a, b, "damage_root", &P::damage_root);
    same(a, b, "a", &P::a), same(a, b, "pressure", &P::pressure), same(a, b, "sound_speed", &P::sound_speed);
    same(a, b, "stress", &P::stress), same(a, b, "R", &P::R);
    same(a, b, "gradient_correction", &P::gradient_correction);
    same(a, b, "damage_root_rate", &P::damage_root_rate),
        same(a, b, "effective_strain", &P::effective_strain);
  };
  every_field(std::as_const(*solver).particles(), before);
  EXPECT_EQ(compared, 14);
  // Then on, as if the step had never been taken: all fields, rates included, and the diagnostics.
  const sim::StepInfo info = solver->step(), straight_info = straight->step();
  every_field(std::as_const(*solver).particles(), std::as_const(*straight).particles());
  same(std::as_const(*solver).particles(), std::as_const(*straight).particles(), "drho", &P::drho);
  EXPECT_EQ(solver->diagnostics(info), straight->diagnostics(straight_info));
}

// energies() is computed once per state and shared by the health check and the time-series row:
// the value a caller gets must be the state's, after a step, a rollback and a change by hand.
TEST(Health, EnergiesFollowEveryChangeOfState) {
  auto body = rectangle(0, 0, 0.02, 0.02);
  body.velocity = {10, 0, 0};  // E_0 > 0: the health check computes energies() after every step
  auto solver = sim::build_solver<2>(elastic_scene(0.001, {"continuity", "elasticity"}, {body}));
  for (std::size_t i = 0; i < solver->particles().size(); ++i) {  // plus a stretch: strain energy grows
    const auto x = solver->particles().x[i];
    solver->particles().v[i] += sim::Vec<2>(100 * x.x(), -100 * x.y());
  }
  solver->evaluate_forces();
  auto fresh = [&] {  // computed anew: the non-const accessor drops the cache
    solver->particles();
    return solver->energies();
  };
  auto expect_current = [&](const char* when) {
    const sim::Energies cached = solver->energies(), now = fresh();
    EXPECT_EQ(cached.kinetic, now.kinetic) << when;
    EXPECT_EQ(cached.elastic, now.elastic) << when;
  };
  const sim::Energies start = solver->energies();
  solver->step();
  expect_current("after a step");
  EXPECT_NE(solver->energies().elastic, start.elastic);
  solver->restore_last_good();
  expect_current("after a rollback");
  EXPECT_EQ(solver->energies().elastic, start.elastic);
  EXPECT_EQ(solver->energies().kinetic, start.kinetic);
  for (auto& v : solver->particles().v) v *= 2.0;  // by hand, as a user's set-up does
  EXPECT_GT(solver->energies().kinetic, start.kinetic);
  expect_current("after a change by hand");
}

TEST(Health, StoppedRunWritesTheLastGoodFrameAndNoNaN) {
  const fs::path dir = fs::temp_directory_path() / "sphfrac-health-test";
  fs::remove_all(dir);
  auto a = disc(-0.0105, 0, 0.01), b = disc(0.0105, 0, 0.01);
  a.velocity = {50, 0, 0};
  b.velocity = {-50, 0, 0};
  auto scene = elastic_scene(0.001, kElasticTerms, {a, b});
  scene.time.cfl = 2.0;
  scene.time.force_factor = 100.0;
  scene.health.energy_growth = 1e300;  // run on to a non-finite state or a collapse
  scene.time.end = 2e-3;
  scene.output.dir = dir.string();
  scene.output.name = "unstable";
  scene.output.every = 0;  // start and end only: frame times would clip the step and hide the CFL
  scene.source = "unstable.toml";
  sim::RunOptions opt;
  opt.return_on_stop = true;
  const auto s = sim::run_scene(scene, opt);
  ASSERT_TRUE(s.stopped);
  EXPECT_GE(s.stopped->particle, 0);
  // Throwing mode (the CLI's) gives the same error.
  EXPECT_THROW(sim::run_scene(scene), sim::SolverError);

  const auto meta = analysis::read_run_meta((dir / "unstable.h5").string());
  ASSERT_FALSE(meta.frames.empty());
  EXPECT_LE(meta.frames.back().time, s.stopped->time);
  EXPECT_EQ(meta.frames.back().step, s.steps);  // the last good state, one step before the stop
  for (int f = 0; f < static_cast<int>(meta.frames.size()); ++f) {
    analysis::ReadOptions ro;
    ro.frame = f;
    const auto ps = analysis::read_particles((dir / "unstable.h5").string(), ro);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ASSERT_TRUE(ps.x[i].allFinite()) << "frame " << f;
      ASSERT_TRUE(ps.v[i].allFinite()) << "frame " << f;
      if (!ps.von_mises.empty()) {
        ASSERT_TRUE(std::isfinite(ps.von_mises[i])) << "frame " << f;
      }
    }
  }
  const auto ts = analysis::read_timeseries((dir / "unstable.h5").string());
  for (const auto& [name, col] : ts.columns)
    for (double v : col) ASSERT_TRUE(std::isfinite(v)) << name;
  // The end record names the check that stopped the run.
  const auto end = analysis::read_run_end((dir / "unstable.h5").string());
  EXPECT_TRUE(end.recorded);
  EXPECT_EQ(end.status, "stopped");
  EXPECT_EQ(end.reason, s.stopped->check);
  EXPECT_NE(end.summary().find("stopped by the health check '" + s.stopped->check + "'"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Health, SceneKeysAreParsedStrictly) {
  const std::string base = R"(spacing = 0.002
terms = ["continuity", "elasticity"]
[materials.rock]
density = 2300.0
bulk_modulus = 12.2e9
shear_modulus = 2.67e9
[[bodies]]
material = "rock"
shape = "disc"
radius = 0.01
[time]
end = 1e-5
[output]
dir = ")" + (fs::temp_directory_path() / "sphfrac-health-keys").string() +
                           "\"\n";
  const auto s =
      sim::parse_scene(base + "[health]\ndt_floor = 1e-4\nenergy_growth = 0.1\npenetration = 0.25\n", "h");
  EXPECT_EQ(s.health.dt_floor, 1e-4);
  EXPECT_EQ(s.health.energy_growth, 0.1);
  EXPECT_EQ(s.health.penetration, 0.25);
  auto message = [&](const std::string& extra) {
    try {
      sim::parse_scene(base + extra, "h");
    } catch (const sim::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[health]\ndt_floor = 1.5\n").find("health.dt_floor = 1.5: must lie in (0, 1)"),
            std::string::npos);
  EXPECT_NE(message("[health]\nenergy_growth = 0\n").find("health.energy_growth = 0: must be > 0"),
            std::string::npos);
  EXPECT_NE(message("[health]\nnan_check = true\n").find("health.nan_check = true: unknown key"),
            std::string::npos);
  EXPECT_NE(message("").find("no error"), std::string::npos);
  // initial_damage: in [0, 1], and only with the damage term.
  EXPECT_EQ(sim::parse_scene(base, "h", {"bodies.0.initial_damage=0"}).bodies[0].initial_damage, 0.0);
  try {
    sim::parse_scene(base, "h", {"bodies.0.initial_damage=1.0"});
    ADD_FAILURE() << "initial_damage without the damage term accepted";
  } catch (const sim::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("needs the \"damage\" term"), std::string::npos) << e.what();
  }
  try {
    sim::parse_scene(base, "h", {"bodies.0.initial_damage=1.5"});
    ADD_FAILURE() << "initial_damage 1.5 accepted";
  } catch (const sim::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("must lie in [0, 1]"), std::string::npos) << e.what();
  }
}

}  // namespace
