// partition_rcb on every rank at once: each test builds one global set of points, hands each rank
// its share, and checks the assignment gathered from all ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <random>

#include "sim/parallel/communicator.hpp"
#include "sim/parallel/partition.hpp"
#include "tests/parallel/bytes.hpp"

using sim::parallel::Communicator;
using sim::parallel::partition_rcb;
using Point = std::array<double, 3>;

namespace {

struct Cloud {
  std::vector<Point> xyz;
  std::vector<double> weights;
};

// Uniform random points in the unit cube (the same on every rank: a fixed seed), off any lattice.
Cloud random_cloud(std::size_t n, std::function<double(const Point&)> weight) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.xyz.push_back({u(rng), u(rng), u(rng)});
    c.weights.push_back(weight(c.xyz.back()));
  }
  return c;
}

// A lattice, like the particles of a scene: many points share each coordinate.
Cloud lattice_cloud(int per_axis) {
  Cloud c;
  for (int i = 0; i < per_axis; ++i)
    for (int j = 0; j < per_axis; ++j)
      for (int k = 0; k < per_axis; ++k) {
        c.xyz.push_back({i * 0.1, j * 0.1, k * 0.1});
        c.weights.push_back(1.0);
      }
  return c;
}

double unit(const Point&) { return 1.0; }

struct Assigned {
  std::int64_t id;
  int owner;
};

// Partitions the cloud with point i held by rank holder(i); returns owner[id] for all points, on
// every rank.
std::vector<int> partition_global(const Communicator& comm, const Cloud& cloud,
                                  const std::function<int(std::size_t)>& holder) {
  std::vector<Point> xyz;
  std::vector<std::int64_t> ids;
  std::vector<double> weights;
  for (std::size_t i = 0; i < cloud.xyz.size(); ++i)
    if (holder(i) == comm.rank()) {
      xyz.push_back(cloud.xyz[i]);
      ids.push_back(static_cast<std::int64_t>(i) * 3 + (std::int64_t{1} << 33));  // 64-bit, not 0..n-1
      weights.push_back(cloud.weights[i]);
    }
  const std::vector<int> owner = partition_rcb(comm, xyz, ids, weights);
  std::vector<Assigned> mine;
  for (std::size_t k = 0; k < ids.size(); ++k)
    mine.push_back({(ids[k] - (std::int64_t{1} << 33)) / 3, owner[k]});
  std::vector<int> by_id(cloud.xyz.size(), -1);
  for (const auto& part : comm.allgather(test_support::to_bytes(mine)))
    for (const Assigned& a : test_support::from_bytes<Assigned>(part)) by_id[a.id] = a.owner;
  return by_id;
}

int round_robin(std::size_t i, int size) { return static_cast<int>(i % size); }

struct Box {
  Point lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(const Point& p) {
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  }
};

// Checks of one assignment: valid ranks, none empty, boxes meeting at most in a plane, weight
// within `tolerance` of the mean on every rank.
void expect_good_partition(const Cloud& cloud, const std::vector<int>& owner, int size, double tolerance) {
  std::vector<Box> boxes(size);
  std::vector<double> weight(size, 0.0);
  double total = 0;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    ASSERT_GE(owner[i], 0) << "point " << i;
    ASSERT_LT(owner[i], size) << "point " << i;
    boxes[owner[i]].add(cloud.xyz[i]);
    weight[owner[i]] += cloud.weights[i];
    total += cloud.weights[i];
  }
  for (int r = 0; r < size; ++r) {
    EXPECT_GT(weight[r], 0.0) << "rank " << r << " got no points";
    EXPECT_NEAR(weight[r], total / size, tolerance * total / size) << "rank " << r;
  }
  for (int a = 0; a < size; ++a)
    for (int b = a + 1; b < size; ++b) {
      bool apart = false;  // along some axis the two boxes overlap by nothing (touching at most)
      for (int d = 0; d < 3; ++d)
        apart = apart || boxes[a].hi[d] <= boxes[b].lo[d] || boxes[b].hi[d] <= boxes[a].lo[d];
      EXPECT_TRUE(apart) << "boxes of ranks " << a << " and " << b << " overlap in a volume";
    }
}

}  // namespace

TEST(PartitionRcb, RandomPointsGiveBalancedSeparateDomains) {
  Communicator comm;
  const Cloud cloud = random_cloud(4000, unit);
  const auto owner =
      partition_global(comm, cloud, [&](std::size_t i) { return round_robin(i, comm.size()); });
  expect_good_partition(cloud, owner, comm.size(), 0.10);
}

TEST(PartitionRcb, WeightsAreBalancedNotCounts) {
  Communicator comm;
  // A dense corner: points with x < 0.3 weigh four times as much.
  const Cloud cloud = random_cloud(4000, [](const Point& p) { return p[0] < 0.3 ? 4.0 : 1.0; });
  const auto owner =
      partition_global(comm, cloud, [&](std::size_t i) { return round_robin(i, comm.size()); });
  expect_good_partition(cloud, owner, comm.size(), 0.10);
}

TEST(PartitionRcb, LatticePointsGiveSeparateDomains) {
  Communicator comm;
  const Cloud cloud = lattice_cloud(20);  // 8,000 points on 20 planes per axis
  const auto owner =
      partition_global(comm, cloud, [&](std::size_t i) { return round_robin(i, comm.size()); });
  expect_good_partition(cloud, owner, comm.size(), 0.10);
}

TEST(PartitionRcb, AsManyPointsAsRanksGivesEachRankOne) {
  Communicator comm;
  const Cloud cloud = random_cloud(comm.size(), unit);
  const auto owner =
      partition_global(comm, cloud, [&](std::size_t i) { return round_robin(i, comm.size()); });
  std::vector<int> count(comm.size(), 0);
  for (int o : owner) count.at(o) += 1;
  EXPECT_EQ(count, std::vector<int>(comm.size(), 1));
}

TEST(PartitionRcb, FewerPointsThanRanksCutAgainWhereTheyAreChangesNothing) {
  // A rebalance of a run with ranks that own nothing: the points already sit with the ranks the
  // cut gives them, so nothing changes (with complete lists, RETURN_LISTS PARTS, Zoltan 3.83 failed
  // here with ZOLTAN_MEMERR on the empty ranks).
  Communicator comm;
  if (comm.size() < 3) GTEST_SKIP() << "needs ranks left without a point";
  const Cloud cloud = random_cloud(comm.size() - 2, [](const Point&) { return 4.0; });
  const auto first = partition_global(comm, cloud, [&](std::size_t) { return 0; });
  const auto again = partition_global(comm, cloud, [&](std::size_t i) { return first[i]; });
  EXPECT_EQ(again, first);
}

TEST(PartitionRcb, RepeatedCallsGiveTheSameAnswer) {
  Communicator comm;
  const Cloud cloud = random_cloud(3000, unit);
  const auto holder = [&](std::size_t i) { return round_robin(i, comm.size()); };
  const auto first = partition_global(comm, cloud, holder);
  EXPECT_EQ(partition_global(comm, cloud, holder), first);
  const Cloud lattice = lattice_cloud(12);
  const auto lattice_first = partition_global(comm, lattice, holder);
  EXPECT_EQ(partition_global(comm, lattice, holder), lattice_first);
}

// The domains depend on the points, not on which rank held which point before (round robin,
// contiguous blocks in reverse, or everything on rank 0 with the others empty).
TEST(PartitionRcb, AnswerDoesNotDependOnTheInitialDistribution) {
  Communicator comm;
  const int n = comm.size();
  for (const Cloud& cloud : {random_cloud(3000, unit), lattice_cloud(12)}) {
    const std::size_t count = cloud.xyz.size();
    const auto a = partition_global(comm, cloud, [&](std::size_t i) { return round_robin(i, n); });
    const auto b =
        partition_global(comm, cloud, [&](std::size_t i) { return n - 1 - static_cast<int>(i * n / count); });
    const auto c = partition_global(comm, cloud, [](std::size_t) { return 0; });
    EXPECT_EQ(a, b) << count << " points: round robin against reversed blocks";
    EXPECT_EQ(a, c) << count << " points: round robin against all on rank 0";
  }
}

TEST(PartitionRcb, RefusesMismatchedInputsOnEveryRank) {
  Communicator comm;  // checked before Zoltan is called, so on every rank alike
  EXPECT_THROW(partition_rcb(comm, {{0, 0, 0}}, {}, {1.0}), std::invalid_argument);
  EXPECT_THROW(partition_rcb(comm, {{0, 0, 0}}, {7}, {}), std::invalid_argument);
}

TEST(PartitionRcb, OneRankOwnsEverything) {
  Communicator comm;
  if (comm.size() != 1) GTEST_SKIP() << "more than one rank";
  const Cloud cloud = random_cloud(100, unit);
  std::vector<std::int64_t> ids(100);
  for (int i = 0; i < 100; ++i) ids[i] = i;
  EXPECT_EQ(partition_rcb(comm, cloud.xyz, ids, cloud.weights), std::vector<int>(100, 0));
}
