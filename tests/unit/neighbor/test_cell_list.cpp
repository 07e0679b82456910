// The cell list finds exactly the brute-force neighbours in the same order, with the same pair
// data, also across periodic boundaries and with fewer than three cells on a periodic axis. Its
// half list shows every particle all its neighbours, ascending, with the i -> j geometry bit for
// bit, and the list and its transpose do not depend on the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "sim/neighbor/cell_list.hpp"

namespace {

template <int D>
void compare(const std::vector<sim::Vec<D>>& x, const sim::Kernel<D>& k, const sim::PeriodicBox<D>& box) {
  sim::NeighborList<D> a, b;
  sim::CellList<D>(box).build(x, k, a);
  sim::brute_force_neighbors<D>(x, k, box, b);
  ASSERT_EQ(a.offset, b.offset);
  // Same neighbours in the same (ascending) order, with the same pair data.
  ASSERT_EQ(a.j, b.j);
  for (std::size_t q = 0; q < a.j.size(); ++q) {
    EXPECT_NEAR(a.w[q], b.w[q], 1e-12 * std::abs(b.w[q]) + 1e-300);
    EXPECT_NEAR(a.dw_over_r[q], b.dw_over_r[q], 1e-12 * std::abs(b.dw_over_r[q]) + 1e-300);
  }
}

TEST(CellList, MatchesBruteForceRandom2D) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sim::Vec<2>> x(500);
  for (auto& p : x) p = {u(rng), 0.5 * u(rng)};
  compare<2>(x, sim::Kernel<2>::make("wendland_c2", 0.03), {});
}

TEST(CellList, MatchesBruteForcePeriodic2D) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sim::Vec<2>> x(400);
  for (auto& p : x) p = {u(rng), u(rng)};
  sim::PeriodicBox<2> box;
  box.periodic = {true, true};
  box.max = {1.0, 1.0};
  compare<2>(x, sim::Kernel<2>::make("cubic_spline", 0.04), box);
  // Narrow periodic axis (two cells): fewer than three cells must not double count.
  sim::PeriodicBox<2> thin = box;
  thin.max = {1.0, 0.15};
  for (auto& p : x) p[1] *= 0.15;
  compare<2>(x, sim::Kernel<2>::make("cubic_spline", 0.035), thin);
  // Narrower than two supports: minimum image would miss copies, so it is refused.
  sim::NeighborList<2> out;
  EXPECT_THROW(sim::CellList<2>(thin).build(x, sim::Kernel<2>::make("cubic_spline", 0.04), out),
               std::invalid_argument);
}

TEST(CellList, MatchesBruteForce3D) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sim::Vec<3>> x(400);
  for (auto& p : x) p = {u(rng), u(rng), u(rng)};
  compare<3>(x, sim::Kernel<3>::make("wendland_c2", 0.06), {});
}

// Every neighbour through for_each_neighbor, against a plain double loop over all particles:
// the same j in ascending order, dx = x_i - x_j and grad W = dW/dr dx / r exactly as computed
// for that direction (so sums over the half list equal sums over a full list bit for bit).
template <int D>
void expect_full_view(const std::vector<sim::Vec<D>>& x, const sim::Kernel<D>& k,
                      const sim::PeriodicBox<D>& box) {
  sim::NeighborList<D> nl;
  sim::CellList<D>(box).build(x, k, nl);
  const double support2 = k.support() * k.support();
  std::size_t seen_pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<sim::PairView<D>> got;
    nl.for_each_neighbor(i, [&](const sim::PairView<D>& q) { got.push_back(q); });
    std::size_t at = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      const sim::Vec<D> d = box.wrap(x[i] - x[j]);
      if (j == i || d.squaredNorm() >= support2) continue;
      ASSERT_LT(at, got.size()) << "particle " << i << " misses neighbour " << j;
      const auto& q = got[at++];
      ASSERT_EQ(q.j, j) << "particle " << i;
      double w, dw_over_r;
      k.w_and_dw_over_r(std::sqrt(d.squaredNorm()), w, dw_over_r);
      EXPECT_EQ(q.dx, d);
      EXPECT_EQ(q.w, w);
      EXPECT_EQ(q.grad_w, sim::Vec<D>(d * dw_over_r));
    }
    EXPECT_EQ(at, got.size()) << "particle " << i << " has extra neighbours";
    // The row alone (for per-pair values): the neighbours j > i, in order, with the same k and dx.
    std::vector<sim::PairView<D>> row;
    nl.for_each_row_pair(i, [&](std::uint32_t j, std::uint32_t k, const sim::Vec<D>& d) {
      row.push_back({j, k, d, 0.0, sim::Vec<D>::Zero()});
    });
    std::size_t r = 0;
    for (const auto& q : got) {
      if (q.j < i) continue;
      ASSERT_LT(r, row.size()) << "particle " << i;
      EXPECT_EQ(row[r].j, q.j);
      EXPECT_EQ(row[r].k, q.k);
      EXPECT_EQ(row[r].dx, q.dx);
      ++r;
    }
    EXPECT_EQ(r, row.size()) << "particle " << i;
    EXPECT_EQ(nl.neighbors(i), got.size());
    seen_pairs += got.size();
  }
  EXPECT_EQ(nl.pairs(), seen_pairs);
}

TEST(CellList, HalfListShowsEveryNeighbourWithItsOwnGeometry) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sim::Vec<2>> x(500);
  for (auto& p : x) p = {u(rng), u(rng)};
  expect_full_view<2>(x, sim::Kernel<2>::make("wendland_c2", 0.03), {});
  sim::PeriodicBox<2> box;
  box.periodic = {true, false};
  box.max = {1.0, 1.0};
  expect_full_view<2>(x, sim::Kernel<2>::make("cubic_spline", 0.04), box);
  std::vector<sim::Vec<3>> y(300);
  for (auto& p : y) p = {u(rng), u(rng), u(rng)};
  expect_full_view<3>(y, sim::Kernel<3>::make("wendland_c2", 0.07), {});
}

TEST(CellList, ListAndTransposeAreTheSameOnOneAndTwoThreads) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sim::Vec<2>> x(5000);  // above kMinParallelParticles: the transpose runs in blocks
  for (auto& p : x) p = {u(rng), u(rng)};
  const auto k = sim::Kernel<2>::make("wendland_c2", 0.02);
  const int before = omp_get_max_threads();
  sim::NeighborList<2> one, two;
  omp_set_num_threads(1);
  sim::CellList<2>().build(x, k, one);
  omp_set_num_threads(2);
  sim::CellList<2>().build(x, k, two);
  omp_set_num_threads(before);
  ASSERT_GT(one.j.size(), 5 * x.size());  // about 12 pairs a particle
  // The rows too: the filter's passes are cut by candidates, its kernel loop runs by blocks.
  EXPECT_EQ(one.offset, two.offset);
  EXPECT_EQ(one.j, two.j);
  EXPECT_EQ(one.w, two.w);
  EXPECT_EQ(one.dw_over_r, two.dw_over_r);
  EXPECT_EQ(one.lower_offset, two.lower_offset);
  EXPECT_EQ(one.lower_i, two.lower_i);
  EXPECT_EQ(one.lower_pair, two.lower_pair);
  // Three blocks of unequal size (built in parallel, checked against the plain double loop).
  omp_set_num_threads(3);
  expect_full_view<2>(x, k, {});
  omp_set_num_threads(before);
}

}  // namespace
