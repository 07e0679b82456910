// A run spread over the processes gives, bit for bit, the state of the same run on one process:
// each process runs the scene both ways (alone, and as its share with ghosts through MpiHalo), and
// rank 0 compares every particle's state, gathered by id, with its own run alone.
#include <gtest/gtest.h>

#include <cstring>

#include "sim/build.hpp"
#include "sim/parallel/communicator.hpp"
#include "sim/parallel/mpi_halo.hpp"
#include "sim/scene/scene_toml.hpp"

namespace {

using sim::parallel::Communicator;

/// The paper disc, every term of the paper on, at about 600 particles with Weibull flaws (a
/// second a run).
sim::Scene disc_scene() {
  return sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml",
                         {"target_count=600", "materials.sandstone.flaws.mode=\"weibull\""});
}

/// One record per owned particle: id, then x, v, rho, damage, S (the state a frame shows).
template <int D>
std::vector<std::byte> owned_state(const sim::Particles<D>& p) {
  std::vector<std::byte> out;
  auto put = [&](const auto& value) {
    const auto* b = reinterpret_cast<const std::byte*>(&value);
    out.insert(out.end(), b, b + sizeof(value));
  };
  for (std::size_t i = 0; i < p.owned(); ++i) {
    put(p.id[i]), put(p.x[i]), put(p.v[i]), put(p.rho[i]), put(p.damage[i]), put(p.S[i]);
  }
  return out;
}
constexpr std::size_t kRecord2 =
    sizeof(std::int64_t) + 2 * sizeof(sim::Vec<2>) + 2 * sizeof(double) + sizeof(sim::StressTensor<2>);

/// The gathered records sorted by id, as one byte string.
std::vector<std::byte> by_id(const std::vector<std::byte>& records, std::size_t record) {
  std::vector<std::pair<std::int64_t, std::size_t>> order;
  for (std::size_t at = 0; at + record <= records.size(); at += record) {
    std::int64_t id;
    std::memcpy(&id, records.data() + at, sizeof(id));
    order.emplace_back(id, at);
  }
  std::sort(order.begin(), order.end());
  std::vector<std::byte> out;
  for (const auto& [id, at] : order)
    out.insert(out.end(), records.begin() + at, records.begin() + at + record);
  return out;
}

/// Steps the paper disc alone and spread over the processes (with this rebalance rule) and expects
/// the same bits; `counts` gets the halo's counts.
void expect_spread_run_is_the_run_alone(const sim::parallel::RebalanceRule& rule, sim::HaloCounts& counts) {
  const Communicator comm;
  const sim::Scene scene = disc_scene();
  // Through first contact, damage growth and a few ghost reselections.
  const int steps = 400;
  auto alone = sim::build_solver<2>(scene);
  auto halo = std::make_unique<sim::parallel::MpiHalo<2>>(comm, 0.15, rule);
  const auto* halo_view = halo.get();
  auto spread = sim::build_solver<2>(scene, std::move(halo));
  for (int s = 0; s < steps; ++s) {
    const auto a = alone->step();
    const auto b = spread->step();
    EXPECT_EQ(a.dt, b.dt) << "step " << s;  // the global minimum: the same bits
    EXPECT_EQ(a.limiter, b.limiter);
    if (a.dt != b.dt) break;
  }
  if (comm.size() > 1) {
    EXPECT_GT(spread->particles().ghosts, 0u);
    EXPECT_LT(spread->particles().owned(), alone->particles().size());
    EXPECT_GE(halo_view->counts().selections, 2)
        << "the test should cover ghosts chosen again during the run";
  }
  const auto gathered = comm.gather_to_root(owned_state(spread->particles()));
  if (comm.rank() == 0) {
    const auto reference = owned_state(alone->particles());
    ASSERT_EQ(gathered.size(), reference.size()) << "particles lost or duplicated";
    const auto got = by_id(gathered, kRecord2), want = by_id(reference, kRecord2);
    std::size_t differing = 0;
    for (std::size_t at = 0; at < got.size(); at += kRecord2)
      differing += std::memcmp(got.data() + at, want.data() + at, kRecord2) != 0;
    EXPECT_EQ(differing, 0u) << "of " << got.size() / kRecord2 << " particles";
  }
  // The run's totals agree to round-off (sums of the processes' sums).
  const double e_alone = alone->energies().total(), e_spread = spread->energies().total();
  EXPECT_NEAR(e_spread, e_alone, 1e-12 * std::abs(e_alone));
  counts = halo_view->counts();
}

TEST(DistributedSolver, PaperDiscOnSeveralProcessesIsBitIdenticalToOne) {
  sim::HaloCounts counts;
  expect_spread_run_is_the_run_alone({}, counts);
}

TEST(DistributedSolver, ParticlesMigratingAtEveryCutChangeNoBit) {
  // The domains cut again at every new choice of ghosts (a rule no run would use), so that
  // particles change process again and again during the run.
  sim::HaloCounts counts;
  expect_spread_run_is_the_run_alone({.imbalance = -1, .ghost_growth = 0}, counts);
  if (Communicator().size() > 1) {
    EXPECT_GE(counts.recuts, 3);
    EXPECT_GT(counts.migrated, 0);  // 12, 20 and 25 on 2, 3 and 4 processes (REMAP keeps most in place)
  }
}

}  // namespace
