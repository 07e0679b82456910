#pragma once
// What the solver asks of the processes a run is spread over; a run on one process has none.
// sim/parallel/mpi_halo.* implements it with MPI. Physics terms never see it: the solver refreshes
// the ghosts between the passes and combines the terms' per-process values through the Reduction.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "sim/core/reduction.hpp"
#include "sim/neighbor/neighbor_list.hpp"
#include "sim/neighbor/periodic_box.hpp"
#include "sim/particles/particles.hpp"

namespace sim {

/// One per-particle array as raw bytes, for copying owners' values into ghosts.
struct FieldBytes {
  std::byte* data;
  std::size_t size;  ///< bytes per particle
};
template <class T>
FieldBytes bytes_of(std::vector<T>& v) {
  return {reinterpret_cast<std::byte*>(v.data()), sizeof(T)};
}

/// The processes of a run as the solver and the run loop see them: reductions, a shared stop, and
/// gathering per-particle values to the process that writes the files.
class Processes : public Reduction {
 public:
  /// True on every process when `failed_here` is true on any (a stop must be taken by all).
  virtual bool any(bool failed_here) const = 0;
  /// The values (`components` per particle) of every process's particles, in id order (particle
  /// id k's at k * components), at process 0; empty elsewhere. Collective.
  virtual std::vector<double> gather_by_id(const std::vector<std::int64_t>& ids,
                                           const std::vector<double>& values,
                                           std::size_t components) const = 0;
  /// Of values over all particles in id order (as gather_by_id makes them), those of ids.
  static std::vector<double> pick_by_id(const std::vector<std::int64_t>& ids, const std::vector<double>& all,
                                        std::size_t components) {
    std::vector<double> out;
    out.reserve(ids.size() * components);
    for (std::int64_t id : ids)
      out.insert(out.end(), all.begin() + id * components, all.begin() + (id + 1) * components);
    return out;
  }
  /// Process 0 of the run (the one that writes its files).
  virtual bool root() const = 0;
  /// This process's block of the ids [0, total): process r of P holds [r total / P, (r+1) total / P).
  struct IdBlock {
    std::int64_t begin = 0, end = 0;
    std::vector<double> values;  ///< `components` per id of the block, in id order
  };
  /// The values of the particles whose ids fall in this process's block, from the processes that
  /// own them (every id in [0, total) owned once over all processes). Collective.
  virtual IdBlock block_by_id(const std::vector<std::int64_t>& ids, const std::vector<double>& values,
                              std::size_t components, std::int64_t total) const = 0;
};

/// How often a halo did what (for the run's summary): the same on every process.
struct HaloCounts {
  std::int64_t selections = 0;  ///< ghosts chosen (at the start, then whenever something moved too far)
  std::int64_t recuts = 0;      ///< domains cut again from the particles' positions and work
  std::int64_t migrated = 0;    ///< particles that changed process at those cuts, over all processes
};

template <int D>
class Halo : public Processes {
 public:
  /// Keep only this process's share of the particles (each process starts from the same full set,
  /// made by every process from the scene), then add its ghosts: every other process's particle
  /// within the kernel support plus the halo's skin of one of this process's particles (nearest
  /// image on the box's periodic axes).
  virtual void distribute(Particles<D>& p, double support, const PeriodicBox<D>& box) = 0;
  /// After a drift: when any particle anywhere has moved more than half the skin since the ghosts
  /// were chosen, choose them again with their owners' values and return true; otherwise do
  /// nothing and return false.
  virtual bool update(Particles<D>& p, double support) = 0;
  /// At the start of a step (every derived field current, `pairs` those of the current layout):
  /// when the halo's rule says the domains have grown uneven, cut them again from the particles'
  /// positions and work, move every particle whose process changed (all its values), choose the
  /// ghosts again and return true: the neighbour pairs must then be found again. Collective.
  virtual bool rebalance(Particles<D>& p, double support, const NeighborList<D>& pairs) = 0;
  /// Drop the ghosts and choose them again now, from the owned particles' state (after a rollback
  /// or a loaded state, when arrays past the owned ones may be of an older layout).
  virtual void rebuild(Particles<D>& p, double support) = 0;
  /// Copy the owners' values of these fields into the ghosts.
  virtual void refresh(std::initializer_list<FieldBytes> fields) = 0;
  /// Changes whenever the set of ghosts changes (GhostLayout::version).
  virtual std::uint64_t version() const = 0;
  /// Collective.
  virtual HaloCounts counts() const = 0;
};

}  // namespace sim
