#pragma once
// The time integrator and step assembly. The solver owns the particles, a neighbour search and
// the list of terms the scene asked for; it knows no scene format and writes no files.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/core/thread_tuner.hpp"
#include "sim/neighbor/neighbor_search.hpp"
#include "sim/parallel/halo.hpp"
#include "sim/scene/scene.hpp"
#include "sim/terms/term.hpp"

namespace sim {

template <int D>
class Continuity;
template <int D>
class Elasticity;
template <int D>
class ArtificialViscosity;
template <int D>
class ArtificialStress;

/// Fixed, scene-independent solver parameters.
template <int D>
struct SolverSetup {
  Kernel<D> kernel;
  std::vector<Material> materials;
  double dx = 0;
  TimeConfig time;
  PeriodicBox<D> box;
  HealthConfig health;
  double escape_margin =
      10.0;  ///< DomainConfig::escape_margin: bounding region = start box grown by this many sizes
};

struct StepInfo {
  double dt = 0;
  std::string limiter;      ///< the criterion that set dt
  double criterion_dt = 0;  ///< dt the criteria allowed, before clipping to a frame or end time
};

/// Thrown when the state becomes unphysical or a health bound is crossed. `check` names the health
/// check ("non_finite", "dt_floor", "energy_growth", "escape", "penetration",
/// "neighbour_search"), `particle` the
/// particle id (-1 if none), `quantity` what was out of bounds; what() is the full message with the
/// likely cause. The solver state at the throw is the bad one: restore_last_good() rolls it back.
struct SolverError : std::runtime_error {
  explicit SolverError(const std::string& message) : std::runtime_error(message) {}
  SolverError(std::string check_, std::int64_t particle_, std::string quantity_, double time_,
              std::int64_t step_, const std::string& message)
      : std::runtime_error(message),
        check(std::move(check_)),
        particle(particle_),
        quantity(std::move(quantity_)),
        time(time_),
        step(step_) {}
  std::string check = "other";
  std::int64_t particle = -1;
  std::string quantity;
  double time = 0;
  std::int64_t step = 0;
};

struct Energies {
  double kinetic = 0, elastic = 0;
  double total() const { return kinetic + elastic; }
};

template <int D>
class Solver {
 public:
  /// `halo`: the processes a run is spread over (none: this process holds every particle). With
  /// one, every process builds the solver from the same full particle set and keeps its share.
  Solver(Particles<D> particles, SolverSetup<D> setup, std::vector<std::unique_ptr<Term<D>>> terms,
         std::unique_ptr<NeighborSearch<D>> search, std::unique_ptr<Halo<D>> halo = nullptr);

  /// Advance one step of the staggered leapfrog (see terms/term.hpp); returns the step taken.
  /// Each step runs on the thread count the tuner picked (core/thread_tuner.hpp; the result does
  /// not depend on it).
  StepInfo step();
  /// Pin the steps' thread count (0: measure and choose, the default).
  void set_threads(int fixed) { tuner_.pin(fixed); }
  const ThreadTuner& thread_tuner() const { return tuner_; }

  const Particles<D>& particles() const { return p_; }
  /// The processes the run is spread over (null on one process).
  const Halo<D>* halo() const { return halo_.get(); }
  /// For changing the state by hand (then call evaluate_forces()); drops the cached diagnostics
  /// when called, so a write through a reference kept from an earlier call needs evaluate_forces().
  Particles<D>& particles() {
    ++state_version_;
    return p_;
  }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  const std::vector<std::unique_ptr<Term<D>>>& terms() const { return terms_; }
  const Term<D>* term(const std::string& name) const;
  const SolverSetup<D>& setup() const { return setup_; }
  const NeighborList<D>& pairs() const { return pairs_; }

  /// Kinetic energy and elastic energy of the stress the particles carry (computed once per state:
  /// the health check and the time-series row of a step share it): per particle
  ///   m u_EOS(rho*(p)) + V S:S / (4G), p the carried mean pressure, rho* the density whose EOS
  ///   pressure is p (u_EOS = int p/rho^2 drho; = V p^2/(2K) for small strains), S the carried deviator.
  Energies energies() const;
  Vec<D> momentum() const;
  /// Time series columns of the current state (core plus every term's own).
  io::TimeSeriesRow diagnostics(const StepInfo& last) const;
  /// The names of all time-step criteria, in code order (for the dt_limiter column).
  std::vector<std::string> limiter_names() const;
  /// Steps will not go past this time (frame times are hit exactly).
  void set_stop(double t) { stop_ = t; }
  /// Neighbour search and forces at the current positions (done at construction, after every drift,
  /// on a rollback and on loading a state). Call it after changing particle state by hand (e.g. an
  /// initial velocity field): writes through a reference held from particles() show in energies()
  /// and the forces only then.
  void evaluate_forces();
  /// Wall time spent so far in each part of the step: the neighbour search, the equation of state
  /// and stress, the forces pass, the rates pass, each term's own phases, and the integration.
  std::vector<std::pair<std::string, double>> time_by_part() const;
  /// After a SolverError from step(): put back the state that last passed the health checks (the
  /// particles, time and step count before the failed step), so that it can be written as a frame.
  /// Only the state proper is copied each step; this recomputes the rest (one force evaluation).
  void restore_last_good();
  /// Everything needed to continue this run bit for bit (the state fields, clock, step count, the
  /// terms' own state), for the restart file. Fixed data (ids, masses, flaws) comes from the scene.
  void save_state(io::RestartState& state) const;
  /// Puts a saved state into a solver built from the same scene, then evaluates the forces.
  /// Throws std::invalid_argument when the state does not fit the scene.
  void load_state(const io::RestartState& state);
  /// Total energy at the start and the external work so far (the energy-growth check's reference).
  double initial_energy() const { return e0_; }
  double external_work() const;
  /// Wall seconds spent in the health checks and the last-good copy so far (their cost).
  double health_seconds() const { return health_seconds_; }
  /// Velocities are stored at half steps; this is v at the current time, v_{n-1/2} + dt/2 a_n.
  Vec<D> synchronized_velocity(std::size_t i) const { return p_.v[i] + 0.5 * last_dt_ * p_.a[i]; }

 private:
  StepInfo advance();  ///< the step itself, on the current thread count
  /// The neighbour pairs of the current positions and layout (a failure stops every process).
  void find_neighbours();
  void check_health() const;
  void set_health_references();  ///< E_0 and the bounding region, from the current state
  [[noreturn]] void stop(const std::string& check, std::size_t index, const std::string& quantity,
                         const std::string& cause) const;
  /// The stop of a process whose own state is fine when another process stopped (stops are collective).
  [[noreturn]] void stopped_elsewhere(const std::string& what) const;
  void check_time_step(const StepInfo& info);
  StepInfo choose_time_step() const;
  /// How values computed over this process's particles combine into the run's.
  const Reduction& reduce() const {
    return halo_ ? static_cast<const Reduction&>(*halo_) : Reduction::alone();
  }
  /// Copy the owners' values of these fields into the ghosts (nothing without a halo).
  void refresh_ghosts(std::initializer_list<FieldBytes> fields) {
    if (halo_) halo_->refresh(fields);
  }

  Particles<D> p_;
  SolverSetup<D> setup_;
  std::vector<std::unique_ptr<Term<D>>> terms_;
  std::unique_ptr<NeighborSearch<D>> search_;
  std::unique_ptr<Halo<D>> halo_;
  // The terms with a share in the two passes (null: not in the scene); they stay owned by terms_.
  Continuity<D>* continuity_ = nullptr;
  Elasticity<D>* elasticity_ = nullptr;
  ArtificialViscosity<D>* viscosity_ = nullptr;
  ArtificialStress<D>* artificial_stress_ = nullptr;
  ThreadTuner tuner_;
  NeighborList<D> pairs_;
  std::vector<MatD<D>> scaled_stress_;  ///< sigma_i B_i^T / rho_i^2 of the momentum sweep (scratch)
  /// The per-particle terms of reproducible sums, interleaved: energies() (kinetic, elastic),
  /// momentum() (m v) and the terms' (StepContext::sums: damage's volumes, the plate's forces and
  /// powers). One scratch for all: they never overlap.
  mutable std::vector<double> sum_terms_;
  // Every change of state goes through evaluate_forces() or the non-const particles(), which count
  // it here; energies() is recomputed only for a state it has not seen.
  std::uint64_t state_version_ = 0;
  mutable std::uint64_t energies_version_ = ~std::uint64_t{0};
  mutable Energies energies_;
  double time_ = 0;
  double last_dt_ = 0;  ///< previous step; v holds v_{n-1/2} = v_n - last_dt/2 a_n
  std::int64_t steps_ = 0;
  double stop_ = std::numeric_limits<double>::infinity();
  // Wall-clock accounting (a few clock reads per step, nothing per particle).
  double search_seconds_ = 0, core_seconds_ = 0, forces_pass_seconds_ = 0, rates_pass_seconds_ = 0,
         integrate_seconds_ = 0;
  double halo_seconds_ = 0;       ///< choosing and refreshing ghosts (a run on several processes)
  double rebalance_seconds_ = 0;  ///< judging the domains, cutting them again and migrating
  std::vector<double> term_seconds_;
  // Health-check references: the bounding region and E_0 of the state the first step starts from
  // (set at construction, and again before the first step), and dt_0 (the first step's).
  double e0_ = 0, dt0_ = 0;
  double health_seconds_ = 0;
  Vec<D> region_min_, region_max_;
  /// The state that passed the last health check (for_each_state_field).
  struct Saved {
    Particles<D> p;
    double time = 0, last_dt = 0;
    std::int64_t steps = 0;
    bool valid = false;
  } last_good_;
};

extern template class Solver<2>;
extern template class Solver<3>;

}  // namespace sim
