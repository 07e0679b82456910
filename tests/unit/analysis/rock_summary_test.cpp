#include "analysis/statistics/rock_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/energy/kinetic_split.hpp"
#include "analysis/energy/restitution.hpp"
#include "analysis/fragments/measure_fragments.hpp"
#include "tests/support/tolerance.hpp"
#include "tests/unit/analysis/synthetic.hpp"

namespace {

using test_analysis::add_lattice;
using test_analysis::empty_set;

// A 10x10 block moving up, a 5x2 block moving sideways, 20 debris particles and a lone particle.
analysis::ParticleSet scene() {
  const double dx = 0.001;
  auto p = empty_set(dx);
  add_lattice(p, 10, 10, dx, {0, 0, 0}, {0, 30, 0}, 1.0);
  add_lattice(p, 5, 2, dx, {0.05, 0, 0}, {40, 0, 0}, 1.0);
  add_lattice(p, 10, 2, dx, {0.1, 0, 0}, {0, 0, 0}, 1.0, /*damage=*/1.0);
  add_lattice(p, 1, 1, dx, {0.2, 0, 0}, {0, -10, 0}, 1.0);
  return p;
}

TEST(RockSummary, FractionsCountsAndDirectionIndex) {
  const auto p = scene();
  const auto labels = analysis::label_fragments(p);
  const auto f = analysis::measure_fragments(p, labels);
  const auto s = analysis::summarize_rock(p, labels, f);
  EXPECT_EQ(s.fragment_count_all, 3);
  EXPECT_EQ(s.fragment_count, 2);  // the lone particle is below the size cut
  EXPECT_REL("total mass", s.total_mass, 131.0, 1e-12);
  EXPECT_REL("largest fraction", s.largest_fragment_mass_fraction, 100.0 / 131.0, 1e-12);
  EXPECT_REL("debris fraction", s.debris_mass_fraction, 20.0 / 131.0, 1e-12);
  EXPECT_REL("small fraction", s.small_fragment_mass_fraction, 1.0 / 131.0, 1e-12);
  ASSERT_TRUE(s.direction_index);
  EXPECT_REL("direction index", *s.direction_index, 3000.0 / (3000.0 + 400.0), 1e-12);
  EXPECT_REL("mean fragment speed", *s.mean_fragment_speed, (3000.0 + 400.0) / 110.0, 1e-12);
  EXPECT_EQ(s.cumulative.size.size(), 2u);
  EXPECT_REL("cumulative ends at 1", s.cumulative.passing.back(), 1.0, 1e-12);
  EXPECT_REL("mean damage", s.mean_damage, 20.0 / 131.0, 1e-12);
}

TEST(RockSummary, FitsNeedTenFragmentsAndTheDebrisIsTheFinestClass) {
  // Two counted fragments: no power law, no Rosin-Rammler (issue 19: a fit to 9 fragments without a word).
  const auto p = scene();
  const auto labels = analysis::label_fragments(p);
  const auto s = analysis::summarize_rock(p, labels, analysis::measure_fragments(p, labels));
  EXPECT_FALSE(s.power_law);
  EXPECT_FALSE(s.rosin_rammler);
  // With the debris (20 particles) as the finest class at one particle's equivalent diameter, then the
  // lone particle (the same size: one class), the 10-particle and the 100-particle fragments.
  ASSERT_EQ(s.cumulative_with_debris.size.size(), 3u);
  EXPECT_REL("debris class size", s.debris_class_size, std::sqrt(4.0 * 1e-6 / 3.14159265358979), 1e-9);
  EXPECT_REL("finest", s.cumulative_with_debris.passing[0], 21.0 / 131.0, 1e-12);
  EXPECT_REL("middle", s.cumulative_with_debris.passing[1], 31.0 / 131.0, 1e-12);
  EXPECT_REL("all", s.cumulative_with_debris.passing[2], 1.0, 1e-12);

  // Twelve separate 2x2 fragments of growing spacing: fitted, on all twelve.
  auto q = empty_set(0.001);
  for (int k = 0; k < 12; ++k) add_lattice(q, 2 + k, 2, 0.001, {0.01 * k * k, 0, 0}, {0, 0, 0}, 1.0);
  const auto lq = analysis::label_fragments(q);
  const auto t = analysis::summarize_rock(q, lq, analysis::measure_fragments(q, lq));
  ASSERT_EQ(t.fragment_count, 12);
  ASSERT_TRUE(t.power_law);
  EXPECT_EQ(t.power_law->n, 12u);
  ASSERT_TRUE(t.rosin_rammler);
  EXPECT_EQ(t.rosin_rammler->n, 11u);  // the largest has F = 1
  EXPECT_REL("fit from the smallest", t.rosin_rammler->x_min, t.cumulative.size.front(), 1e-12);
  EXPECT_REL("to the last with F < 1", t.rosin_rammler->x_max, t.cumulative.size[10], 1e-12);
}

TEST(KineticSplit, TranslationRotationAndDebris) {
  auto p = scene();
  p.v[100 + 10] = {0, 0, 0};  // a debris particle at rest
  p.v[100 + 11] = {3, 4, 0};  // and one moving
  const auto labels = analysis::label_fragments(p);
  const auto f = analysis::measure_fragments(p, labels);
  const auto k = analysis::split_kinetic_energy(p, labels, f);
  EXPECT_REL("total", k.total, 0.5 * (100 * 900 + 10 * 1600 + 25 + 100), 1e-12);
  EXPECT_REL("translation", k.fragment_translation, 0.5 * (100 * 900 + 10 * 1600 + 100), 1e-12);
  EXPECT_REL_ABS("rotation", k.fragment_rotation, 0.0, 0.0, 1e-9);
  EXPECT_REL("debris", k.debris, 12.5, 1e-12);
}

TEST(Restitution, MeanSpeedAndCentreOfMassDefinitions) {
  auto before = empty_set(0.001);
  add_lattice(before, 4, 4, 0.001, {0, 0, 0}, {0, -100, 0}, 1.0);
  auto after = before;
  for (std::size_t i = 0; i < after.size(); ++i)
    after.v[i] = i < 8 ? Eigen::Vector3d(60, 80, 0) : Eigen::Vector3d(-60, 80, 0);
  const Eigen::Vector3d n(0, -1, 0);
  const auto r = analysis::restitution(after, analysis::reference_from_snapshot(before), n);
  EXPECT_REL("mean speed ratio", *r.mean_speed_ratio, 1.0, 1e-12);  // every particle at 100 m/s
  EXPECT_REL("com ratio", *r.com_ratio, 0.8, 1e-12);                // sideways parts cancel
  const auto s = analysis::restitution(after, analysis::reference_from_speed(200.0, n), n);
  EXPECT_REL("stated speed", *s.mean_speed_ratio, 0.5, 1e-12);
  EXPECT_REL("stated speed com", *s.com_ratio, 0.4, 1e-12);
}

}  // namespace
