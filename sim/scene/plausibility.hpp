#pragma once
// Checks of a valid scene against what a run will cost and what a rock looks like: the checks that
// catch a typo or a unit slip before any work. Three kinds:
//  - the plate overlap at load time (a refusal, SceneError; scene_toml.cpp calls it);
//  - the run's size: particles, spacing, memory and steps, estimated before any work, which the run
//    command prints and refuses (exit 2) when the memory exceeds the machine's;
//  - warnings, not refusals, on values outside the plausible range for rock (they name the key and
//    the unit expected) and on scenes where nothing can happen (no body moves towards the plate, a
//    seed that draws nothing).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sim {

/// What a run of the scene will take, from its particle count alone.
struct RunEstimate {
  std::size_t particles = 0;         ///< of all bodies, from the lattice fill (or the area, see approximate)
  bool approximate = false;          ///< a body too large to fill quickly counted as its area / dx^D
  double spacing = 0;                ///< dx (m)
  std::optional<long> target_count;  ///< when dx was solved for it
  double bytes_per_particle = 0;     ///< peak resident bytes a particle adds
  double fixed_bytes = 0;            ///< the program before any particle
  double memory_bytes = 0;           ///< fixed_bytes + particles * bytes_per_particle
  double min_steps = 0;              ///< time.end over the first step's Courant bound: a lower bound
  std::size_t frames = 0;            ///< the start, every output.every, output.times and the end
  double output_bytes = 0;           ///< the frames' particle data (restart data adds as much while it runs)
  std::string basis;                 ///< where the per-particle figure comes from
};

/// Fills every body (as the solver will) and estimates memory, steps and output.
RunEstimate estimate_run(const Scene& scene);

/// One line for the user: particles, spacing (and the target_count it was solved for), memory and
/// the lower bound on steps.
std::string describe(const RunEstimate& e);

/// The memory the machine has for a new process (bytes): MemAvailable of /proc/meminfo, else
/// sysconf(_SC_AVPHYS_PAGES); none when neither answers.
std::optional<double> available_memory_bytes();

/// Why the run does not fit in `limit` bytes (empty when it fits), naming the spacing.
std::string memory_refusal(const Scene& scene, const RunEstimate& e, double limit,
                           const std::string& limit_source);

/// Bodies estimated to hold more particles than this are not filled by the checks before a run (a
/// fill of 2e7 particles takes seconds): their count is their area / dx^D, and their distance to the
/// plate follows from their outline.
inline constexpr double kMaxCheckedFill = 1e6;

/// Whether a body of about this many particles certainly holds some: a disc, annulus, rectangle,
/// sphere or box at least two spacings thick and of at least 1,000 cells. The loader fills other
/// bodies to check that they hold a particle.
bool surely_holds_particles(const BodyConfig& body, int dimension, double spacing);

/// Throws SceneError (naming bodies.<i>.center, the overlap and how far to move the body) when a
/// body starts overlapping the plate: a particle of radius dx/2 whose centre lies closer than
/// 0.4 dx to the plate surface (a fifth of the radius allowed for lattice roundoff), or behind it.
/// Bodies held fixed (clamp_all) are not checked. `file` names the scene in the message.
void check_plate_overlap(const Scene& scene, const std::string& file);

/// Warnings for the user, each naming the key, the value, the unit expected and why it looks wrong.
/// Empty for the paper's scenes.
std::vector<std::string> plausibility_warnings(const Scene& scene);

/// Notes: a seed set in a scene where it draws nothing (threshold flaw mode, or no damage term).
std::vector<std::string> plausibility_notes(const Scene& scene);

}  // namespace sim
