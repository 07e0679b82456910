// What the solver's bookkeeping rests on: the health references are those of the state the first
// step starts from (also when the state was set by hand after construction), every dt_limiter code
// names a criterion (the first row's too), and a neighbour search that cannot hold the particles
// stops the run as a health check does (so the run ends with its last good state), never with an
// exception the run loop does not expect or with pair offsets that wrap.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "sim/build.hpp"
#include "sim/neighbor/neighbor_search.hpp"
#include "tests/support/scenes.hpp"

namespace {
using namespace testing_support;

std::unique_ptr<sim::Solver<2>> disc_at_rest() {
  auto scene = elastic_scene(0.002, kElasticTerms, {disc(0, 0, 0.02)});
  return sim::build_solver<2>(scene);
}

TEST(StepReferences, EnergyReferenceIsTheStateTheFirstStepStartsFrom) {
  auto solver = disc_at_rest();
  EXPECT_EQ(solver->initial_energy(), 0.0);  // built at rest, unstressed
  auto& p = solver->particles();
  double mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.v[i] = sim::Vec<2>(3.0, -4.0);  // 5 m/s, set by hand as solver.hpp allows
    mass += p.mass[i];
  }
  solver->evaluate_forces();
  solver->step();
  // Without this, E_0 stayed 0 and the energy-growth check (which needs E_0 > 0) was silently off.
  EXPECT_NEAR(solver->initial_energy(), 0.5 * mass * 25.0, 1e-12 * mass * 25.0);
}

TEST(StepReferences, EveryLimiterCodeNamesACriterionFirstRowIncluded) {
  auto solver = disc_at_rest();
  const auto names = solver->limiter_names();
  auto code_of = [&](const sim::io::TimeSeriesRow& row) {
    for (const auto& [name, value] : row)
      if (name == "dt_limiter") return value;
    return -1.0;
  };
  const double first = code_of(solver->diagnostics(sim::StepInfo{0, "none"}));  // the run's row 0
  ASSERT_GE(first, 0.0);
  ASSERT_LT(first, double(names.size()));
  EXPECT_EQ(names[std::size_t(first)], "none");
  const auto info = solver->step();
  const double later = code_of(solver->diagnostics(info));
  ASSERT_LT(later, double(names.size()));
  EXPECT_EQ(names[std::size_t(later)], info.limiter);
}

TEST(StepReferences, AGridTooLargeIsAHealthStop) {
  auto solver = disc_at_rest();
  solver->particles().x[0] = sim::Vec<2>(1e5, 0);  // a particle 100 km away: a grid of 10^15 cells
  try {
    solver->evaluate_forces();
    FAIL() << "no stop";
  } catch (const sim::SolverError& e) {
    EXPECT_EQ(e.check, "neighbour_search");
    EXPECT_NE(std::string(e.what()).find("neighbour grid too large"), std::string::npos) << e.what();
  }
}

TEST(StepReferences, PairCountsBeyond32BitsAreRefusedNotWrapped) {
  const std::uint32_t big = 3'000'000'000u;
  std::vector<std::uint32_t> fits{0, big, std::numeric_limits<std::uint32_t>::max() - big};
  sim::counts_to_offsets(fits);
  EXPECT_EQ(fits.back(), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint32_t> wraps{0, big, big};
  EXPECT_THROW(sim::counts_to_offsets(wraps), sim::NeighborSearchError);
}

}  // namespace
