#pragma once
// Spatial domains for the ranks of a run: Zoltan's recursive coordinate bisection (issue 15).
#include <array>
#include <cstdint>
#include <vector>

#include "sim/parallel/communicator.hpp"

namespace sim::parallel {

// For each of this rank's points, the rank that should own it: RCB cuts space into comm.size()
// boxes of about equal total weight. Collective: every rank calls it, with its own points (any
// number, none included). global_ids must be unique over all ranks; weights are one per point
// (positive). Deterministic; the assignment depends on the points' coordinates and weights, not
// on which rank held which point (tested for points off any lattice: tests/parallel/).
// With one rank (MPI inactive) every point goes to rank 0 and Zoltan is not called.
std::vector<int> partition_rcb(const Communicator& comm, const std::vector<std::array<double, 3>>& points,
                               const std::vector<std::int64_t>& global_ids,
                               const std::vector<double>& weights);

}  // namespace sim::parallel
