// The 2D solver's S in 5 numbers (core/plane_strain_tensor.hpp): read and written as a Mat3 entry
// for entry, so that every result keeps the bits it had with a Mat3; and a saved state with an
// out-of-plane shear, which a plane-strain run cannot carry, is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "sim/build.hpp"
#include "sim/core/plane_strain_tensor.hpp"
#include "sim/scene/scene_toml.hpp"

namespace {

sim::Mat3 random_plane_strain(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1e8, 1e8);
  sim::Mat3 a = sim::Mat3::Zero();
  a(0, 0) = u(rng), a(0, 1) = u(rng), a(1, 0) = u(rng), a(1, 1) = u(rng), a(2, 2) = u(rng);
  return a;
}

TEST(PlaneStrainTensor, HoldsEveryEntryOfTheMat3ItIsMadeFrom) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const sim::Mat3 a = random_plane_strain(rng);
    const sim::PlaneStrainTensor t = a;
    const sim::Mat3 back = t;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back(r, c), a(r, c)) << r << c;
    EXPECT_EQ(sizeof(t), 5 * sizeof(double));
  }
  // S_xy and S_yx are kept apart (the stress rate rounds them apart).
  sim::Mat3 a = sim::Mat3::Zero();
  a(0, 1) = 1.0, a(1, 0) = std::nextafter(1.0, 2.0);
  const sim::Mat3 back = sim::PlaneStrainTensor(a);
  EXPECT_NE(back(0, 1), back(1, 0));
}

// The two ways the solver changes S and the stress with it (sim/solver.cpp, terms/elasticity.hpp):
// the same bits as the Mat3 arithmetic they replace.
TEST(PlaneStrainTensor, AddToAndAddScaledGiveTheMat3Sums) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const sim::Mat3 a = random_plane_strain(rng), b = random_plane_strain(rng);
    const double p = 1e6 * (trial - 50);
    sim::Mat3 stress = -p * sim::Mat3::Identity(), want = stress;
    sim::add_to(stress, sim::PlaneStrainTensor(a));
    want += a;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(stress(r, c), want(r, c)) << r << c;
        EXPECT_EQ(std::signbit(stress(r, c)), std::signbit(want(r, c))) << r << c;  // +0 out of plane
      }
    sim::PlaneStrainTensor t = a;
    sim::add_scaled(t, 1e-9, b);
    sim::Mat3 m = a;
    m += 1e-9 * b;
    EXPECT_TRUE(sim::Mat3(t) == m);
  }
}

TEST(PlaneStrainTensor, ASavedStateWithOutOfPlaneShearIsRefused) {
  const auto scene = sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml",
                                     {"target_count=200", "output.dir=\"/tmp\""});
  auto solver = sim::build_solver<2>(scene);
  solver->step();
  sim::io::RestartState state;
  solver->save_state(state);
  auto& s = state.arrays.at("particles.S");
  ASSERT_EQ(s.size(), 9 * solver->particles().size());  // the files hold 9 entries, as with a Mat3
  solver->load_state(state);                            // as saved: accepted
  s[9 * 3 + 2] = 1.0;                                   // particle 3's S_zx
  try {
    solver->load_state(state);
    FAIL() << "loaded an out-of-plane shear";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("field S: entry 3 "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out-of-plane shear"), std::string::npos) << e.what();
  }
}

}  // namespace
