#include "sim/solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "sim/core/reproducible_sum.hpp"
#include "sim/terms/artificial_stress.hpp"
#include "sim/terms/artificial_viscosity.hpp"
#include "sim/terms/continuity.hpp"
#include "sim/terms/elasticity.hpp"
#include "sim/terms/momentum.hpp"
#include "sim/terms/pair_pass.hpp"

namespace sim {

template <int D>
Solver<D>::Solver(Particles<D> particles, SolverSetup<D> setup, std::vector<std::unique_ptr<Term<D>>> terms,
                  std::unique_ptr<NeighborSearch<D>> search, std::unique_ptr<Halo<D>> halo)
    : p_(std::move(particles)),
      setup_(std::move(setup)),
      terms_(std::move(terms)),
      search_(std::move(search)),
      halo_(std::move(halo)) {
  for (auto& t : terms_) {
    t->allocate(p_);
    // The terms with a share in the passes, found once (the passes are composed of their types).
    if (auto* c = dynamic_cast<Continuity<D>*>(t.get())) continuity_ = c;
    if (auto* e = dynamic_cast<Elasticity<D>*>(t.get())) elasticity_ = e;
    if (auto* v = dynamic_cast<ArtificialViscosity<D>*>(t.get())) viscosity_ = v;
    if (auto* a = dynamic_cast<ArtificialStress<D>*>(t.get())) artificial_stress_ = a;
  }
  if (halo_) halo_->distribute(p_, setup_.kernel.support(), setup_.box);
  evaluate_forces();
  set_health_references();
}

template <int D>
void Solver<D>::set_health_references() {
  // E_0, and the bounding region (start box grown by escape_margin sizes on every non-periodic axis).
  e0_ = energies().total();
  region_min_.setConstant(-std::numeric_limits<double>::infinity());
  region_max_.setConstant(std::numeric_limits<double>::infinity());
  if (reduce().sum(static_cast<double>(p_.owned())) > 0) {
    Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (std::size_t i = 0; i < p_.owned(); ++i) lo = lo.cwiseMin(p_.x[i]), hi = hi.cwiseMax(p_.x[i]);
    for (int a = 0; a < D; ++a) lo[a] = reduce().min(lo[a]), hi[a] = reduce().max(hi[a]);
    const double size = std::max((hi - lo).maxCoeff(), setup_.dx);
    for (int a = 0; a < D; ++a)
      if (!setup_.box.periodic[a]) {
        region_min_[a] = lo[a] - setup_.escape_margin * size;
        region_max_[a] = hi[a] + setup_.escape_margin * size;
      }
  }
}

template <int D>
const Term<D>* Solver<D>::term(const std::string& name) const {
  for (const auto& t : terms_)
    if (t->name() == name) return t.get();
  return nullptr;
}

namespace {
using Clock = std::chrono::steady_clock;
/// The term's pair function for this pass, or nothing when the scene left the term out.
template <class T, int D>
auto pair_of(T* term, StepContext<D>& ctx) -> std::optional<decltype(term->pair(ctx))> {
  if (!term) return std::nullopt;
  return term->pair(ctx);
}
double seconds_since(Clock::time_point& t0) {
  const auto t1 = Clock::now();
  const double s = std::chrono::duration<double>(t1 - t0).count();
  t0 = t1;
  return s;
}
}  // namespace

template <int D>
void Solver<D>::find_neighbours() {
  auto t0 = Clock::now();
  std::string search_error;
  try {
    if (halo_) search_->set_layout({p_.id.data(), p_.owned(), halo_->version()});
    search_->build(p_.x, setup_.kernel, pairs_);
  } catch (const NeighborSearchError& e) {  // a health stop: the run ends with its last good state
    search_error = e.what();
  }
  if (halo_ ? halo_->any(!search_error.empty()) : !search_error.empty()) {  // every process stops
    if (search_error.empty()) stopped_elsewhere("neighbour search failed");
    stop("neighbour_search", p_.size(), search_error,
         "the particles no longer fit the neighbour search (debris flown far, or too many particles)");
  }
  search_seconds_ += seconds_since(t0);
}

template <int D>
void Solver<D>::evaluate_forces() {
  ++state_version_;
  const ScopedThreads threads(tuner_.threads());
  if (term_seconds_.size() != terms_.size()) term_seconds_.assign(terms_.size(), 0.0);
  find_neighbours();
  auto t0 = Clock::now();
  const std::size_t n = p_.size();
  const bool elastic = !p_.S.empty();
  // Core: equation of state and the stress the particles carry, before any damage.
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    const Material& m = setup_.materials[p_.material[i]];
    p_.pressure[i] = m.pressure(p_.rho[i]);
    p_.sound_speed[i] = m.sound_speed(p_.rho[i]);
    p_.stress[i] = -p_.pressure[i] * Mat3::Identity();
    if (elastic) add_to(p_.stress[i], p_.S[i]);
  }
  StepContext<D> ctx{p_, pairs_, setup_.kernel, setup_.materials, setup_.dx, time_, 0, reduce(), &sum_terms_};
  core_seconds_ += seconds_since(t0);
  for (std::size_t q = 0; q < terms_.size(); ++q) {
    terms_[q]->prepare(ctx);
    term_seconds_[q] += seconds_since(t0);
  }
  // From the scene, not from the arrays: a process may hold no particle, and every process must
  // take part in the same exchanges.
  const bool corrected = elasticity_ && elasticity_->corrected();
  if (corrected) refresh_ghosts({bytes_of(p_.gradient_correction)});  // the momentum pass reads B_j
  halo_seconds_ += seconds_since(t0);
  scaled_stress_.resize(n);
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i)
    scaled_stress_[i] =
        scaled_stress<D>(p_.stress[i], p_.rho[i], corrected ? &p_.gradient_correction[i] : nullptr);
  // The forces pass: momentum, then the force terms the scene chose, in one neighbour walk.
  const MomentumPair<D> momentum{scaled_stress_.data()};
  compose([&](auto&... pair) { gather<D>(pairs_, p_, p_.owned(), pair...); },
          std::tuple<MomentumPair<D>>(momentum), pair_of(viscosity_, ctx), pair_of(artificial_stress_, ctx));
  forces_pass_seconds_ += seconds_since(t0);
  for (std::size_t q = 0; q < terms_.size(); ++q) {
    terms_[q]->finish(ctx);
    term_seconds_[q] += seconds_since(t0);
  }
  // Clamped particles neither move nor accelerate; their density and stress still evolve.
  for (std::size_t i = 0; i < n; ++i)
    if (p_.clamped[i]) p_.a[i].setZero();
  // Ghosts take their owners' accelerations: the kick then moves them as their owners.
  refresh_ghosts({bytes_of(p_.a)});
  halo_seconds_ += seconds_since(t0);
}

template <int D>
StepInfo Solver<D>::choose_time_step() const {
  const double h = setup_.kernel.h;
  double signal = 0, amax = 0;
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles) reduction(max : signal, amax)
  for (std::size_t i = 0; i < n; ++i) {
    const Material& m = setup_.materials[p_.material[i]];
    const double c = std::sqrt(p_.sound_speed[i] * p_.sound_speed[i] + 4.0 * m.shear / (3.0 * m.rho0));
    signal = std::max(signal, c + synchronized_velocity(i).norm());
    amax = std::max(amax, p_.a[i].norm());
  }
  StepInfo best{setup_.time.max_dt, "max_dt"};
  auto consider = [&](double dt, const std::string& name) {
    if (dt < best.dt) best = {dt, name};
  };
  // Every criterion over all processes (the same step and limiter on each): the maxima are over
  // real particles' values (ghosts are copies), and each dt falls as its maximum grows.
  signal = reduce().max(signal);
  amax = reduce().max(amax);
  if (signal > 0) consider(setup_.time.cfl * h / signal, "cfl");
  if (amax > 0) consider(setup_.time.force_factor * std::sqrt(h / amax), "force");
  StepContext<D> ctx{
      const_cast<Particles<D>&>(p_), pairs_, setup_.kernel, setup_.materials, setup_.dx, time_, 0};
  for (const auto& t : terms_) {
    TimeStepLimit lim = t->time_step(ctx);
    consider(reduce().min(lim.dt), lim.criterion);
  }
  best.criterion_dt = best.dt;
  // Never step past the end time by more than round-off.
  const double remaining = std::min(setup_.time.end, stop_) - time_;
  if (remaining > 1e-15 * std::max(1.0, time_) && remaining < best.dt) best.dt = remaining;
  return best;
}

template <int D>
std::vector<std::string> Solver<D>::limiter_names() const {
  // "none": the row of a state no step has led to yet (the first row of every run).
  return {"max_dt", "cfl", "force", "viscosity", "contact", "damage", "none"};
}

template <int D>
StepInfo Solver<D>::step() {
  const ScopedThreads threads(tuner_.threads());
  const auto start = Clock::now();
  const StepInfo info = advance();
  tuner_.record(std::chrono::duration<double>(Clock::now() - start).count());
  return info;
}

template <int D>
StepInfo Solver<D>::advance() {
  // Spread over processes: the domains cut again when they have grown uneven, before anything of
  // the step is computed (every derived field is current and travels with its particle). The last
  // good copy below is then of the new layout.
  if (halo_) {
    auto cut0 = Clock::now();
    const bool cut = halo_->rebalance(p_, setup_.kernel.support(), pairs_);
    rebalance_seconds_ += seconds_since(cut0);
    if (cut) {
      last_good_.valid = false;  // of the old layout; the state now is the last good one
      find_neighbours();
    }
  }
  // The state that passed the last health check (copies into existing capacity: no allocation).
  // Only the state proper: restore_last_good() recomputes what derives from it.
  const auto copy0 = std::chrono::steady_clock::now();
  // One parallel region for all fields (each field's loop without a barrier): element copies,
  // the same bytes as a vector assignment.
  const std::size_t count = p_.size();
  for_each_state_field<D>([&](const char*, auto field) { (last_good_.p.*field).resize((p_.*field).size()); });
#pragma omp parallel if (count >= kMinParallelParticles)
  for_each_state_field<D>([&](const char*, auto field) {
    const auto& from = p_.*field;
    auto& to = last_good_.p.*field;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < from.size(); ++i) to[i] = from[i];
  });
  for (auto& t : terms_) t->keep_last_good();
  last_good_.valid = true;
  last_good_.time = time_;
  last_good_.last_dt = last_dt_;
  last_good_.steps = steps_;
  health_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - copy0).count();
  // The health references are those of the state the run starts from, which may have been set by
  // hand after construction (particles(): e.g. a velocity field); a resumed run keeps the scene's.
  if (steps_ == 0) set_health_references();
  const StepInfo info = choose_time_step();
  const double dt = info.dt;
  check_time_step(info);
  const std::size_t n = p_.size();
  auto t0 = Clock::now();
  // Kick to v_{n+1/2}; with a changing step the kick spans the two half steps around t_n.
  const double kick = 0.5 * (last_dt_ + dt);
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i)
    if (!p_.clamped[i]) p_.v[i] += kick * p_.a[i];
  // Strain rates with v_{n+1/2} on the pairs at x_n, then integrate density, stress, damage, x.
  StepContext<D> ctx{p_,    pairs_, setup_.kernel, setup_.materials, setup_.dx,
                     time_, dt,     reduce(),      &sum_terms_};
  integrate_seconds_ += seconds_since(t0);
  // The rates pass: the strain rates the scene chose, in one neighbour walk.
  compose([&](auto&... pair) { gather<D>(pairs_, p_, p_.owned(), pair...); }, std::tuple<>(),
          pair_of(continuity_, ctx), pair_of(elasticity_, ctx));
  rates_pass_seconds_ += seconds_since(t0);
  if (elasticity_)
    refresh_ghosts({bytes_of(p_.drho), bytes_of(p_.S)});
  else
    refresh_ghosts({bytes_of(p_.drho)});
  halo_seconds_ += seconds_since(t0);
  for (std::size_t q = 0; q < terms_.size(); ++q) {
    terms_[q]->update(p_, dt);
    term_seconds_[q] += seconds_since(t0);
  }
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    p_.rho[i] += dt * p_.drho[i];
    if (p_.clamped[i]) continue;
    p_.x[i] += dt * p_.v[i];
    if (setup_.box.any()) p_.x[i] = setup_.box.fold(p_.x[i]);
  }
  time_ += dt;
  last_dt_ = dt;
  ++steps_;
  integrate_seconds_ += seconds_since(t0);
  if (halo_) halo_->update(p_, setup_.kernel.support());
  halo_seconds_ += seconds_since(t0);
  evaluate_forces();
  StepContext<D> after{p_,    pairs_, setup_.kernel, setup_.materials, setup_.dx,
                       time_, dt,     reduce(),      &sum_terms_};
  for (auto& t : terms_) t->after_step(after, dt);
  const auto check0 = std::chrono::steady_clock::now();
  check_health();
  health_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - check0).count();
  return info;
}

template <int D>
void Solver<D>::restore_last_good() {
  if (!last_good_.valid) return;  // no step taken yet: the state is the initial one
  for_each_state_field<D>([&](const char*, auto field) { (p_.*field).swap(last_good_.p.*field); });
  // The ghosts may have changed since the copy: choose them again, from the owners.
  if (halo_) halo_->rebuild(p_, setup_.kernel.support());
  for (auto& t : terms_) t->restore_last_good();
  last_good_.valid = false;
  time_ = last_good_.time;
  last_dt_ = last_good_.last_dt;
  steps_ = last_good_.steps;
  // Pairs, stress, forces and rates from the restored state: what the last good step had
  // computed, recomputed (as after a restart), bit for bit.
  evaluate_forces();
}

namespace {
// The restart data hold every tensor as its 9 entries (column-major), the 2D solver's
// PlaneStrainTensor too: the same files as when it was a Mat3.
template <class T>
std::vector<double> flatten(const std::vector<T>& v) {
  if constexpr (std::is_same_v<T, double>) {
    return v;
  } else if constexpr (std::is_same_v<T, PlaneStrainTensor>) {
    std::vector<double> out;
    out.reserve(v.size() * 9);
    for (const T& e : v) {
      const Mat3 a = e;
      out.insert(out.end(), a.data(), a.data() + 9);
    }
    return out;
  } else {
    std::vector<double> out;
    out.reserve(v.size() * T::SizeAtCompileTime);
    for (const T& e : v) out.insert(out.end(), e.data(), e.data() + T::SizeAtCompileTime);
    return out;
  }
}
template <class T>
void unflatten(const std::vector<double>& in, std::vector<T>& v) {
  if constexpr (std::is_same_v<T, double>) {
    v = in;
  } else if constexpr (std::is_same_v<T, PlaneStrainTensor>) {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = Mat3(Eigen::Map<const Mat3>(&in[i * 9]));
  } else {
    for (std::size_t i = 0; i < v.size(); ++i)
      std::copy_n(&in[i * T::SizeAtCompileTime], T::SizeAtCompileTime, v[i].data());
  }
}
template <class T>
constexpr std::size_t components() {
  if constexpr (std::is_same_v<T, double>)
    return 1;
  else if constexpr (std::is_same_v<T, PlaneStrainTensor>)
    return 9;
  else
    return T::SizeAtCompileTime;
}
}  // namespace

template <int D>
void Solver<D>::save_state(io::RestartState& s) const {
  // Spread over processes, the arrays are gathered in id order at process 0 (the one that writes):
  // the same restart data as a run alone, so a run resumes on any number of processes.
  const std::size_t owned = p_.owned();
  for_each_state_field<D>([&](const char* name, auto field) {
    using T = typename std::decay_t<decltype(p_.*field)>::value_type;
    std::vector<double> values = flatten(p_.*field);
    if (halo_ && halo_->any(!(p_.*field).empty())) {  // present on some process: gathered on all
      values.resize(owned * components<T>());
      values = halo_->gather_by_id(std::vector<std::int64_t>(p_.id.begin(), p_.id.begin() + owned), values,
                                   components<T>());
    }
    s.arrays[std::string("particles.") + name] = std::move(values);
  });
  s.scalars["solver.time"] = time_;
  s.scalars["solver.last_dt"] = last_dt_;
  s.scalars["solver.steps"] = static_cast<double>(steps_);
  s.scalars["solver.dt0"] = dt0_;
  s.scalars["solver.particles"] = reduce().sum(static_cast<double>(owned));
  for (const auto& t : terms_) t->save_state(s);
}

template <int D>
void Solver<D>::load_state(const io::RestartState& s) {
  auto scalar = [&](const std::string& key) {
    const auto it = s.scalars.find(key);
    if (it == s.scalars.end()) throw std::invalid_argument("missing value " + key);
    return it->second;
  };
  // Every process reads the whole set (in id order) and takes its own particles' values.
  const std::size_t owned = p_.owned();
  const double total = reduce().sum(static_cast<double>(owned));
  if (scalar("solver.particles") != total)
    throw std::invalid_argument(
        fmt::format("{} particles saved, the scene makes {}", scalar("solver.particles"), total));
  for_each_state_field<D>([&](const char* name, auto field) {
    auto& v = p_.*field;
    using T = typename std::decay_t<decltype(v)>::value_type;
    const auto it = s.arrays.find(std::string("particles.") + name);
    const bool present = halo_ ? halo_->any(!v.empty()) : !v.empty();  // a process may hold none
    const std::size_t expected = present ? static_cast<std::size_t>(total) * components<T>() : 0;
    const std::size_t got = it == s.arrays.end() ? 0 : it->second.size();
    if (got != expected)
      throw std::invalid_argument(
          fmt::format("field {} has {} values, the scene needs {}", name, got, expected));
    if (!expected) return;
    if constexpr (std::is_same_v<T, PlaneStrainTensor>) {  // every process reads the whole set: all refuse
      for (std::size_t k = 0; k < expected / 9; ++k)
        if (!PlaneStrainTensor::is_plane_strain(Eigen::Map<const Mat3>(&it->second[k * 9])))
          throw std::invalid_argument(fmt::format(
              "field {}: entry {} of the saved state has an out-of-plane shear stress, which a 2D "
              "(plane strain) run cannot carry",
              name, k));
    }
    if (halo_) {
      v.resize(owned);
      unflatten(Halo<D>::pick_by_id(std::vector<std::int64_t>(p_.id.begin(), p_.id.begin() + owned),
                                    it->second, components<T>()),
                v);
    } else {
      unflatten(it->second, v);
    }
  });
  if (halo_) halo_->rebuild(p_, setup_.kernel.support());  // ghosts with the loaded state, from their owners
  const double time = scalar("solver.time"), last_dt = scalar("solver.last_dt"),
               steps = scalar("solver.steps"), dt0 = scalar("solver.dt0");
  if (!(time >= 0) || !(last_dt >= 0) || !(dt0 >= 0) || !(steps >= 0 && steps <= 9.0e15) ||
      steps != std::floor(steps))
    throw std::invalid_argument(
        fmt::format("clock out of range: time {}, last_dt {}, dt0 {}, steps {}", time, last_dt, dt0, steps));
  time_ = time;
  last_dt_ = last_dt;
  steps_ = static_cast<std::int64_t>(steps);
  dt0_ = dt0;
  for (auto& t : terms_) t->load_state(s);
  // Pairs, stress, correction and forces at the restored positions: what the step that wrote the
  // restart data had computed last, recomputed from the same state, so the run continues bit for bit.
  evaluate_forces();
}

template <int D>
double Solver<D>::external_work() const {
  double w = 0;
  for (const auto& t : terms_) w += t->external_work();
  return w;
}

template <int D>
void Solver<D>::stop(const std::string& check, std::size_t i, const std::string& quantity,
                     const std::string& cause) const {
  const bool has = i < p_.size();
  const std::int64_t id = has ? p_.id[i] : -1;
  std::string where;
  if (has) {
    const Vec3 x = to3<D>(p_.x[i]);
    where = fmt::format("particle id {} (body {}, at x = [{:.4g}, {:.4g}, {:.4g}] m)", id, p_.body[i], x.x(),
                        x.y(), x.z());
  } else {
    where = "no single particle";
  }
  throw SolverError(check, id, quantity, time_, steps_,
                    fmt::format("health check '{}' failed at t = {:.6e} s, step {}: {}: {}. Likely cause: {}",
                                check, time_, steps_, where, quantity, cause));
}

template <int D>
void Solver<D>::stopped_elsewhere(const std::string& what) const {
  throw SolverError("another_process", -1, "", time_, steps_,
                    fmt::format("stopped at t = {:.6e} s, step {}: another process {} (its message names the "
                                "particle)",
                                time_, steps_, what));
}

template <int D>
void Solver<D>::check_time_step(const StepInfo& info) {
  const double dt = info.criterion_dt;
  const bool collapsed = dt0_ > 0 && dt < setup_.health.dt_floor * dt0_;
  if (std::isfinite(dt) && dt > 0 && !collapsed) {
    if (dt0_ == 0) dt0_ = dt;  // the first step's dt is the reference
    return;
  }
  // Name the particle that drives the criterion: the fastest signal for cfl, the fastest damage
  // growth for damage, else the largest |a|.
  const bool by_damage = info.limiter == "damage" && !p_.damage_root_rate.empty();
  std::size_t worst = 0;
  double worst_value = -1;
  for (std::size_t i = 0; i < p_.owned(); ++i) {
    const double v = info.limiter == "cfl" ? p_.sound_speed[i] + synchronized_velocity(i).norm()
                     : by_damage           ? p_.damage_root_rate[i]
                                           : p_.a[i].norm();
    if (!(v <= worst_value)) worst = i, worst_value = v;  // NaN wins
  }
  const std::string quantity =
      collapsed ? fmt::format(
                      "time step {:.3e} s from criterion '{}' is below health.dt_floor = {} of the first "
                      "step's {:.3e} s",
                      dt, info.limiter, setup_.health.dt_floor, dt0_)
                : fmt::format("time step {} s from criterion '{}'", dt, info.limiter);
  const std::string cause =
      info.limiter == "cfl"
          ? fmt::format(
                "the signal speed grew (this particle: sound speed + |v| = {:.4g} m/s): the particle is "
                "being "
                "compressed beyond the EOS range or accelerated without bound (a stiffer EOS, e.g. "
                "eos = \"murnaghan\", or a lower time.cfl)",
                worst_value)
      : info.limiter == "force"
          ? fmt::format(
                "the acceleration grew without bound (this particle: |a| = {:.4g} m/s^2): particles "
                "interpenetrate or the tensile instability clumps them (time.cfl too large, or "
                "artificial_stress off)",
                worst_value)
      : by_damage
          ? fmt::format(
                "the damage growth rate is extreme (this particle: d(D^(1/q))/dt = {:.3g} 1/s, effective "
                "strain "
                "{:.3g} = {:.3g} x its threshold, D = {:.3g}); eq. 1's rate grows as eps^(m/3) without a "
                "crack-speed bound and damage.max_increment asks for ~1/max_increment steps per particle "
                "(damage.growth_law = \"benz_asphaug\" is bounded by the crack speed; a lower "
                "health.dt_floor "
                "lets the run continue if the dip is transient)",
                worst_value, p_.effective_strain[worst],
                p_.strain_threshold.empty() ? 0.0 : p_.effective_strain[worst] / p_.strain_threshold[worst],
                p_.damage[worst])
          : "a time-step criterion collapsed; the state is probably already unstable";
  stop("dt_floor", worst, quantity, cause);
}

template <int D>
void Solver<D>::check_health() const {
  // Cheap: one pass over the integrated fields; stops before NaN reaches any output. The pass on
  // the step's threads finds the first particle with a problem, the message is made for it alone
  // (the particle a serial pass would have stopped at). Ghosts are checked by their owners.
  const std::size_t n = p_.owned();
  // The field that is not finite (or the density not positive), else nullptr.
  auto not_finite = [&](std::size_t i) -> const char* {
    if (!p_.x[i].allFinite()) return "position";
    if (!p_.v[i].allFinite()) return "velocity";
    if (!p_.a[i].allFinite()) return "acceleration";
    if (!std::isfinite(p_.rho[i]) || p_.rho[i] <= 0) return "density";
    if (!p_.stress[i].allFinite()) return "stress";
    return nullptr;
  };
  auto out_of_region = [&](std::size_t i) {
    for (int a = 0; a < D; ++a)
      if (p_.x[i][a] < region_min_[a] || p_.x[i][a] > region_max_[a]) return true;
    return false;
  };
  std::size_t first = n;
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles) reduction(min : first)
  for (std::size_t i = 0; i < n; ++i)
    if (not_finite(i) || out_of_region(i)) first = std::min(first, i);
  // A stop is taken by every process: the one that found the problem names it, the others say so.
  if (halo_ && halo_->any(first < n) && first == n) stopped_elsewhere("failed a health check");
  if (first < n) {
    const std::size_t i = first;
    if (const char* bad = not_finite(i)) {
      const double ratio = p_.rho[i] / setup_.materials[p_.material[i]].rho0;
      const std::string cause =
          std::isfinite(p_.rho[i]) && p_.rho[i] <= 0
              ? fmt::format(
                    "the continuity equation drove the density through zero (now {:.3g} of the reference): "
                    "the "
                    "particle expands faster than one step resolves, e.g. material released from a strong "
                    "compression that the EOS does not resist (linear EOS at high speed: use eos = "
                    "\"murnaghan\"), or a time step too large for the state (time.cfl = {})",
                    ratio, setup_.time.cfl)
              : fmt::format(
                    "the time step is too large for the state (time.cfl = {}) or the material state left the "
                    "EOS range (density {:.4g} of the reference)",
                    setup_.time.cfl, ratio);
      stop("non_finite", i, fmt::format("non-finite or non-positive {}", bad), cause);
    }
    if (out_of_region(i))
      stop("escape", i,
           fmt::format("position outside the bounding region (start box grown by domain.escape_margin = {} "
                       "body sizes), speed {:.4g} m/s",
                       setup_.escape_margin, p_.v[i].norm()),
           "the particle was ejected by a force spike (a contact or pair force the time step does not "
           "resolve: "
           "lower time.cfl, raise plate.stiffness_factor) or the body shattered into free-flying debris "
           "over a "
           "long run (raise domain.escape_margin)");
  }
  StepContext<D> ctx{
      const_cast<Particles<D>&>(p_), pairs_, setup_.kernel, setup_.materials, setup_.dx, time_, last_dt_};
  std::optional<HealthIssue> term_issue;
  for (const auto& t : terms_)
    if (!term_issue) term_issue = t->health(ctx, setup_.health);
  if (halo_ && halo_->any(term_issue.has_value()) && !term_issue) stopped_elsewhere("failed a health check");
  if (term_issue) stop(term_issue->check, term_issue->index, term_issue->quantity, term_issue->cause);
  // Energy growth: the scheme only dissipates (artificial viscosity), so E - E_0 - W_external must not grow.
  if (e0_ > 0) {
    const double growth = (energies().total() - e0_ - external_work()) / e0_;
    if (growth > setup_.health.energy_growth) {
      std::size_t worst = 0;
      double worst_v = -1;
      for (std::size_t i = 0; i < p_.owned(); ++i) {
        const double v = synchronized_velocity(i).norm();
        if (v > worst_v) worst = i, worst_v = v;
      }
      stop("energy_growth", worst,
           fmt::format(
               "total energy grew by {:.3g} of E_0 net of external work (bound health.energy_growth = {}); "
               "fastest particle named, speed {:.4g} m/s",
               growth, setup_.health.energy_growth, worst_v),
           "a numerical instability feeds energy in: the time step is too large (time.cfl), the tensile "
           "instability (artificial_stress off or too weak), or the contact spring is under-resolved");
    }
  }
}

template <int D>
std::vector<std::pair<std::string, double>> Solver<D>::time_by_part() const {
  std::vector<std::pair<std::string, double>> parts{{"neighbour search", search_seconds_},
                                                    {"equation of state and stress", core_seconds_},
                                                    {"forces pass", forces_pass_seconds_},
                                                    {"rates pass", rates_pass_seconds_}};
  for (std::size_t q = 0; q < terms_.size() && q < term_seconds_.size(); ++q)
    parts.emplace_back(terms_[q]->name(), term_seconds_[q]);
  parts.emplace_back("integration", integrate_seconds_);
  if (halo_) parts.emplace_back("ghost exchange", halo_seconds_);
  if (halo_) parts.emplace_back("rebalance", rebalance_seconds_);
  return parts;
}

template <int D>
Energies Solver<D>::energies() const {
  if (energies_version_ == state_version_) return energies_;
  // Also called between steps (diagnostics): on the tuner's count too, or a one-thread run would
  // wake, and spin, the second thread once a step.
  const ScopedThreads threads(tuner_.threads());
  // Each particle's terms on the step's threads, then reproducible sums: the same bits whatever
  // the thread count or the spread over processes.
  const std::size_t n = p_.owned();
  fit(sum_terms_, 2 * n);  // every term is written below
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    double* t = sum_terms_.data() + 2 * i;
    t[0] = 0.5 * p_.mass[i] * synchronized_velocity(i).squaredNorm();
    const Material& m = setup_.materials[p_.material[i]];
    const Mat3& s = p_.stress[i];
    const double pc = -s.trace() / 3.0;
    const Mat3 dev = s + pc * Mat3::Identity();
    // Volumetric part from the EOS (exact for the Murnaghan stiffening; p^2/(2K) would count 4x too
    // much at 5 km/s), deviatoric part S:S/(4G).
    t[1] = p_.mass[i] * m.volumetric_energy(pc);
    if (m.shear > 0) t[1] += p_.mass[i] / p_.rho[i] * (dev.array() * dev.array()).sum() / (4.0 * m.shear);
  }
  Energies e;
  const auto sums = reproducible_sums<2>(sum_terms_.data(), n, reduce());
  e.kinetic = sums[0];
  e.elastic = sums[1];
  energies_ = e;
  energies_version_ = state_version_;
  return e;
}

template <int D>
Vec<D> Solver<D>::momentum() const {
  const ScopedThreads threads(tuner_.threads());  // as energies()
  const std::size_t n = p_.owned();
  fit(sum_terms_, D * n);  // every term is written below
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i)
    Eigen::Map<Vec<D>>(sum_terms_.data() + D * i) = p_.mass[i] * synchronized_velocity(i);
  const auto sums = reproducible_sums<D>(sum_terms_.data(), n, reduce());
  return Eigen::Map<const Vec<D>>(sums.data());
}

template <int D>
io::TimeSeriesRow Solver<D>::diagnostics(const StepInfo& last) const {
  const Energies e = energies();
  const Vec3 mom = to3<D>(momentum());
  const auto names = limiter_names();
  const double code = std::find(names.begin(), names.end(), last.limiter) - names.begin();
  io::TimeSeriesRow row{{"time", time_},
                        {"step", static_cast<double>(steps_)},
                        {"dt", last.dt},
                        {"dt_limiter", code},
                        {"kinetic_energy", e.kinetic},
                        {"elastic_energy", e.elastic},
                        {"total_energy", e.total()},
                        {"momentum_x", mom.x()},
                        {"momentum_y", mom.y()},
                        {"momentum_z", mom.z()}};
  for (const auto& t : terms_) t->record(row);
  return row;
}

template class Solver<2>;
template class Solver<3>;

}  // namespace sim
