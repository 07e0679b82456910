// The Verlet list gives bit for bit the cell list's neighbour list at every step while particles
// move, searches again only when some particle has moved half the skin relative to the common
// motion, and never misses a pair.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "sim/neighbor/verlet_list.hpp"

namespace {

template <int D>
void expect_identical(const sim::NeighborList<D>& a, const sim::NeighborList<D>& b) {
  ASSERT_EQ(a.offset, b.offset);
  ASSERT_EQ(a.j, b.j);
  EXPECT_EQ(a.w, b.w);
  EXPECT_EQ(a.dw_over_r, b.dw_over_r);
}

// Random walk of a random cloud, all of it also drifting by `drift` a step: compare with a fresh
// cell-list search at every step.
template <int D>
std::int64_t walk(const sim::PeriodicBox<D>& box, double step, int steps, double drift = 0,
                  std::size_t count = 600) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1), du(-1, 1);
  std::vector<sim::Vec<D>> x(count);
  for (auto& p : x)
    for (int a = 0; a < D; ++a) p[a] = u(rng);
  const auto kernel = sim::Kernel<D>::make("wendland_c2", D == 2 ? 0.03 : 0.06);
  sim::VerletList<D> verlet(box);
  sim::CellList<D> cells(box);
  sim::NeighborList<D> a, b;
  for (int s = 0; s < steps; ++s) {
    verlet.build(x, kernel, a);
    cells.build(x, kernel, b);
    expect_identical(a, b);
    if (::testing::Test::HasFatalFailure()) return -1;
    for (auto& p : x) {
      for (int a = 0; a < D; ++a) p[a] += step * du(rng) + drift;
      p = box.fold(p);
    }
  }
  return verlet.searches();
}

TEST(VerletList, SameAsCellListWhileParticlesMove2D) {
  // Steps of up to 0.002 against a skin of 0.15 * 0.06 = 0.009: a search every few steps.
  const auto searches = walk<2>({}, 0.002, 40);
  EXPECT_GT(searches, 1);
  EXPECT_LT(searches, 40);
}

TEST(VerletList, SameAsCellListAcrossPeriodicBoundaries) {
  sim::PeriodicBox<2> box;
  box.periodic = {true, false};
  box.max = {1.0, 1.0};
  walk<2>(box, 0.002, 30);
}

TEST(VerletList, SameAsCellList3D) { walk<3>({}, 0.004, 20); }

TEST(VerletList, SameAsCellListAndSearchedAsOftenOnThreads) {
  // 2,000 particles, above the threads' threshold: the rebuild rule's loops and the filter's passes
  // run on the threads (cut by candidates); the lists and the decisions are those of one thread.
  std::vector<std::int64_t> searches;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    searches.push_back(walk<2>({}, 0.002, 30, 0.0, 2000));
    if (::testing::Test::HasFatalFailure()) break;
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GT(searches[0], 1);
  EXPECT_EQ(searches, std::vector<std::int64_t>(searches.size(), searches[0]));
}

TEST(VerletList, NoParticlesAreSearchedEveryTime) {
  sim::VerletList<2> verlet;
  sim::NeighborList<2> list;
  const std::vector<sim::Vec<2>> none;
  for (int s = 0; s < 3; ++s) verlet.build(none, sim::Kernel<2>::make("wendland_c2", 0.03), list);
  EXPECT_EQ(verlet.searches(), 3);
  EXPECT_EQ(list.particles(), 0u);
}

TEST(VerletList, StillParticlesAreSearchedOnce) { EXPECT_EQ(walk<2>({}, 0.0, 10), 1); }

TEST(VerletList, ABodyInFlightIsSearchedOnce) {
  // Each step moves the whole cloud by 1.1 skins (0.01 against 0.009): only relative motion counts.
  EXPECT_EQ(walk<2>({}, 0.0, 10, 0.01), 1);
  EXPECT_EQ(walk<3>({}, 0.0, 10, 0.01), 1);
}

TEST(VerletList, RelativeMotionOfADriftingCloudStillSearchesAgain) {
  // The random walk of SameAsCellListWhileParticlesMove2D on top of a drift of 0.01 a step, also
  // across a periodic boundary: the lists stay the cell list's, and the walk still needs searches.
  EXPECT_GT(walk<2>({}, 0.002, 40, 0.01), 1);
  sim::PeriodicBox<2> box;
  box.periodic = {true, true};
  box.max = {1.0, 1.0};
  EXPECT_GT(walk<2>(box, 0.002, 30, 0.01), 1);
}

}  // namespace
