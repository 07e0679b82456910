#pragma once
// The interface every optional physics term implements. The integrator is a staggered leapfrog
// (velocities at half steps, as the central-difference scheme of explicit solid codes): a step from
// t_n runs, in order,
//   kick        v_{n+1/2} = v_{n-1/2} + dt a_n
//   rates pass  one neighbour walk for the strain rates with v_{n+1/2} at x_n (continuity,
//               elasticity; a state only its own particle's rate reads may be advanced by dt in
//               the pass, as elasticity does with S, so no rate array is kept for it)
//   update()    integrate each term's own state by dt (damage); density and x by the core
//   then at x_{n+1}: neighbour search, EOS, stress = -p I + S (core), and the forces:
//   prepare()   per-particle state (damage on stress, the gradient correction's own walk,
//               artificial stress tensor; viscosity's Pi_ij of every pair where its ring would
//               not be short, or with ghosts)
//   forces pass one neighbour walk adding every force term to the acceleration (momentum,
//               viscosity, its Pi_ij formed once a pair in the walk, artificial stress)
//   finish()    per-particle forces and rates (damage growth, plate contact)
// The two passes are composed by the solver from the pair functions of the terms the scene chose
// (terms/pair_pass.hpp); the phases here are one virtual call per phase, never per particle. A term
// not in the scene is never constructed, so its arrays are never allocated and it joins no pass.
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/core/reduction.hpp"
#include "sim/io/frame.hpp"
#include "sim/io/restart_file.hpp"
#include "sim/kernel/kernels.hpp"
#include "sim/material/material.hpp"
#include "sim/neighbor/neighbor_list.hpp"
#include "sim/particles/particles.hpp"
#include "sim/scene/scene.hpp"

namespace sim {

/// Everything a term may read during a step.
template <int D>
struct StepContext {
  Particles<D>& p;
  const NeighborList<D>& pairs;
  const Kernel<D>& kernel;
  const std::vector<Material>& materials;
  double dx = 0;    ///< initial particle spacing
  double time = 0;  ///< time of the state being evaluated
  double dt = 0;    ///< step being taken (0 during set-up)
  /// Sums over particles run over the owned ones [0, p.owned()) and are combined through this.
  const Reduction& reduce = Reduction::alone();
  /// Scratch for the terms of reproducible sums, shared by every phase that sums in turn (the
  /// solver's own sums too): sized with fit(), every element written before it is read.
  std::vector<double>* sums = nullptr;
  std::vector<double>& sum_scratch() const {
    if (!sums) throw std::logic_error("StepContext without sum scratch");
    return *sums;
  }
};

/// A failed health check found by a term (see Solver::check_health): which check, which particle
/// (array index), the quantity that is out of bounds and the likely cause, for the stop message.
struct HealthIssue {
  std::string check;
  std::size_t index = 0;
  std::string quantity;
  std::string cause;
};

/// A time-step bound proposed by a criterion, with its name for the report.
struct TimeStepLimit {
  double dt = std::numeric_limits<double>::infinity();
  std::string criterion;
};

template <int D>
class Term {
 public:
  virtual ~Term() = default;
  virtual std::string name() const = 0;
  /// Allocate the particle arrays this term owns (called once at set-up).
  virtual void allocate(Particles<D>&) {}
  virtual void prepare(StepContext<D>&) {}
  virtual void finish(StepContext<D>&) {}
  /// Called after a full step of length dt (e.g. to integrate contact work).
  virtual void after_step(const StepContext<D>&, double /*dt*/) {}
  virtual TimeStepLimit time_step(const StepContext<D>&) const { return {}; }
  /// Append this term's columns to the time-series row.
  virtual void record(io::TimeSeriesRow&) const {}
  /// Work done on the particles by forces from outside the body (e.g. a rigid plate) since the start;
  /// the solver's energy-growth check subtracts it.
  virtual double external_work() const { return 0.0; }
  /// This term's own invariants after a step (e.g. plate penetration); an issue stops the run.
  virtual std::optional<HealthIssue> health(const StepContext<D>&, const HealthConfig&) const {
    return std::nullopt;
  }
  /// State this term keeps outside the particle arrays that a later step depends on (e.g. the
  /// plate's accumulated work), for the restart file; keys are prefixed with the term's name.
  virtual void save_state(io::RestartState&) const {}
  virtual void load_state(const io::RestartState&) {}
  /// Keep, and put back, that same state with the solver's last-good copy (called before every
  /// step and on a rollback), so that a rollback undoes the failed step entirely.
  virtual void keep_last_good() {}
  virtual void restore_last_good() {}
  /// Integrate this term's own state variables (e.g. stress, damage) over dt with their rates.
  virtual void update(Particles<D>&, double /*dt*/) {}

  std::uint64_t sweeps = 0;  ///< how many times a phase or pass of this term ran (for tests)
};

}  // namespace sim
