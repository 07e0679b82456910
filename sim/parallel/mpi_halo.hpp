#pragma once
// The halo of a run spread over MPI processes. Zoltan's recursive coordinate bisection gives each
// process a spatial share of the particles, weighted by their work, and each process holds ghost
// copies of the other processes' particles within the kernel support plus a skin of its own box
// (chosen again when anything has moved half the skin). Particles migrate when the domains are cut
// again: the rule (RebalanceRule) looks at the work and the ghosts each time the ghosts were
// chosen again. A particle travels with every value it has (fixed data, state, derived fields,
// flaws), so a process holds only its own particles and its ghosts.
#include <memory>

#include "sim/parallel/communicator.hpp"
#include "sim/parallel/halo.hpp"
#include "sim/parallel/partition.hpp"

namespace sim::parallel {

struct MessageReader;

/// When the domains are cut again, judged after each new choice of ghosts (docs/parallel.md).
struct RebalanceRule {
  /// The busiest process's work (its particles' neighbour counts, plus one each) above the mean by
  /// more than this fraction beyond the imbalance the last cut left: fragments and debris (few
  /// neighbours) against the crowded contact.
  double imbalance = 0.10;
  /// The ghosts held, over all processes, more than this times the count after the last cut: the
  /// particles moved into each other's boxes (a spinning or scattering body), so they migrate.
  double ghost_growth = 1.5;
};

template <int D>
class MpiHalo final : public Halo<D> {
 public:
  /// skin_fraction: the ghosts' skin as a fraction of the kernel support.
  explicit MpiHalo(const Communicator& comm, double skin_fraction = 0.15, RebalanceRule rule = {});
  ~MpiHalo() override;
  void distribute(Particles<D>& p, double support, const PeriodicBox<D>& box) override;
  bool update(Particles<D>& p, double support) override;
  bool rebalance(Particles<D>& p, double support, const NeighborList<D>& pairs) override;
  void rebuild(Particles<D>& p, double support) override;
  void refresh(std::initializer_list<FieldBytes> fields) override;
  bool any(bool failed_here) const override;
  std::uint64_t version() const override { return version_; }
  HaloCounts counts() const override;
  std::vector<double> gather_by_id(const std::vector<std::int64_t>& ids, const std::vector<double>& values,
                                   std::size_t components) const override;
  bool root() const override { return comm_.rank() == 0; }
  Processes::IdBlock block_by_id(const std::vector<std::int64_t>& ids, const std::vector<double>& values,
                                 std::size_t components, std::int64_t total) const override;
  double sum(double local) const override;
  double min(double local) const override { return comm_.min(local); }
  double max(double local) const override { return comm_.max(local); }

 private:
  void drop_ghosts(Particles<D>& p) const;
  void select_ghosts(Particles<D>& p, double support);
  /// Cut the domains from the owned particles' positions and work, and move the particles.
  void cut(Particles<D>& p, const std::vector<double>& work);
  /// Which fields (in Particles::for_each_field order, then the flaws) any process holds.
  void agree_on_fields(const Particles<D>& p);
  void pack(const Particles<D>& p, std::size_t i, std::vector<std::byte>& out) const;
  void unpack(MessageReader& in, Particles<D>& p) const;
  double distance2_to_box(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) const;

  const Communicator& comm_;
  double skin_fraction_;
  RebalanceRule rule_;
  std::unique_ptr<RcbCuts> cuts_;  ///< the run's cuts (their directions fixed by the first)
  PeriodicBox<D> box_;
  std::vector<char> present_;                     ///< per field (then the flaws): held anywhere
  std::vector<std::vector<std::uint32_t>> send_;  ///< per process: my particles it holds as ghosts
  std::vector<std::size_t> received_;             ///< per process: how many of its particles I hold
  std::vector<Vec<D>> reference_;                 ///< positions when the ghosts were chosen
  std::size_t first_ghost_ = 0;                   ///< the owned count when the ghosts were chosen
  double skin_ = 0;
  std::uint64_t version_ = 0;
  bool judge_ = false;                 ///< ghosts chosen again since the rule was last applied
  std::int64_t ghosts_after_cut_ = 0;  ///< over all processes
  double imbalance_after_cut_ = 1;     ///< the busiest process's work over the mean, after the last cut
  std::int64_t selections_ = 0, recuts_ = 0, migrated_ = 0;  ///< migrated: sent from this process
};

extern template class MpiHalo<2>;
extern template class MpiHalo<3>;

}  // namespace sim::parallel
