#pragma once
// Assemble a solver from a scene: particles from the bodies, and exactly the terms the scene lists.
#include <memory>

#include "sim/scene/scene.hpp"
#include "sim/solver.hpp"

namespace sim {

/// The particles of all bodies, with mass, density, velocity and clamp flags set.
template <int D>
Particles<D> make_particles(const Scene& scene);

/// The terms the scene lists, constructed in the order the step applies them.
template <int D>
std::vector<std::unique_ptr<Term<D>>> make_terms(const Scene& scene, const Particles<D>& particles);

/// `halo`: the processes the run is spread over (none: this process holds every particle).
template <int D>
std::unique_ptr<Solver<D>> build_solver(const Scene& scene, std::unique_ptr<Halo<D>> halo = nullptr);

/// Per-particle volume V used by the flaw thresholds (2D rule from the scene; see FlawConfig).
double flaw_volume(const FlawConfig& flaws, int dimension, double area_or_volume_per_particle, double dx);

}  // namespace sim
