#pragma once
// The halo of a run spread over MPI processes: Zoltan's recursive coordinate bisection gives each
// process a spatial share of the particles at the start, and each process holds ghost copies of
// the other processes' particles within the kernel support plus a skin of its own (chosen again
// when anything has moved half the skin). Particles keep their process for the whole run (no
// migration yet: a process's region grows as its particles move, the halo with it, and the
// answer stays right). Every process keeps the full initial particle set the scene made, for the
// fixed data of the ghosts it takes in (ids, masses, materials, flaws): memory grows with the
// whole run's size, which bounds this first version to what one node holds.
#include <memory>

#include "sim/parallel/communicator.hpp"
#include "sim/parallel/halo.hpp"

namespace sim::parallel {

template <int D>
class MpiHalo final : public Halo<D> {
 public:
  /// skin_fraction: the ghosts' skin as a fraction of the kernel support.
  explicit MpiHalo(const Communicator& comm, double skin_fraction = 0.15);
  void distribute(Particles<D>& p, double support) override;
  bool update(Particles<D>& p, double support) override;
  void rebuild(Particles<D>& p, double support) override;
  void refresh(std::initializer_list<FieldBytes> fields) override;
  bool any(bool failed_here) const override;
  std::uint64_t version() const override { return version_; }
  std::vector<double> gather_by_id(const std::vector<std::int64_t>& ids, const std::vector<double>& values,
                                   std::size_t components) const override;
  bool root() const override { return comm_.rank() == 0; }
  double sum(double local) const override;
  double min(double local) const override { return comm_.min(local); }
  double max(double local) const override { return comm_.max(local); }

  /// How many times the ghosts were chosen (at the start, then whenever something moved too far).
  std::int64_t selections() const { return selections_; }

 private:
  void drop_ghosts(Particles<D>& p) const;
  void select_ghosts(Particles<D>& p, double support);

  const Communicator& comm_;
  double skin_fraction_;
  Particles<D> all_;                              ///< the scene's full set: the ghosts' fixed data
  std::vector<std::vector<std::uint32_t>> send_;  ///< per process: my particles it holds as ghosts
  std::vector<std::size_t> received_;             ///< per process: how many of its particles I hold
  std::vector<Vec<D>> reference_;                 ///< positions when the ghosts were chosen
  std::size_t first_ghost_ = 0;                   ///< the owned count when the ghosts were chosen
  double skin_ = 0;
  std::uint64_t version_ = 0;
  std::int64_t selections_ = 0;
};

extern template class MpiHalo<2>;
extern template class MpiHalo<3>;

}  // namespace sim::parallel
