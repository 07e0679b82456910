#pragma once
// Spatial domains for the ranks of a run: Zoltan's recursive coordinate bisection (issue 15).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/parallel/communicator.hpp"

namespace sim::parallel {

// For each of this rank's points, the rank that should own it: RCB cuts space into comm.size()
// boxes of about equal total weight. Collective: every rank calls it, with its own points (any
// number, none included). global_ids must be unique over all ranks; weights are one per point
// (positive). Deterministic; the assignment depends on the points' coordinates and weights, not
// on which rank held which point (tested for points off any lattice: tests/parallel/).
// With one rank (MPI inactive) every point goes to rank 0 and Zoltan is not called.
// Numbering::keep_points lets Zoltan number the boxes so that as many points as it can stay on
// their rank (its REMAP): for a cut again during a run, where the rank then depends on where the
// points were, and far fewer move.
enum class Numbering { by_geometry, keep_points };
std::vector<int> partition_rcb(const Communicator& comm, const std::vector<std::array<double, 3>>& points,
                               const std::vector<std::int64_t>& global_ids,
                               const std::vector<double>& weights,
                               Numbering numbering = Numbering::by_geometry);

// The successive cuts of one run, as partition_rcb each: the first fixes the direction of every
// bisection (Zoltan's RCB_LOCK_DIRECTIONS), later ones move only the planes. Collective, as
// partition_rcb; every rank keeps one and calls it the same number of times.
class RcbCuts {
 public:
  explicit RcbCuts(const Communicator& comm);
  ~RcbCuts();
  RcbCuts(const RcbCuts&) = delete;
  RcbCuts& operator=(const RcbCuts&) = delete;
  std::vector<int> operator()(const std::vector<std::array<double, 3>>& points,
                              const std::vector<std::int64_t>& global_ids, const std::vector<double>& weights,
                              Numbering numbering);

 private:
  struct Zoltan;
  const Communicator& comm_;
  std::unique_ptr<Zoltan> zoltan_;
};

}  // namespace sim::parallel
