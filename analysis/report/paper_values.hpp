#pragma once
// The reference paper's numbers for its three cases (../shared/paper/NOTES.md, "The paper's
// numbers"), so a comparison can set ours beside them. Fractions, not percent; times in s.
#include <optional>
#include <string>

namespace analysis {

struct PaperCase {
  std::string name;         ///< "disc", "annulus", "square"
  double mean_damage_at_p;  ///< end of primary + secondary fracture (point P)
  double final_mean_damage;
  double min_kinetic_ratio;               ///< minimum KE / initial
  double peak_elastic_ratio;              ///< peak elastic energy / initial KE
  double loading_duration;                ///< elastic loading-unloading (s)
  double kinetic_change_after_unloading;  ///< of the initial KE
  double kinetic_lost;                    ///< KE lost during impact, of the initial
  double restitution;                     ///< mean post-collision speed / initial speed
  double primary_fracture_time;           ///< snapshot where the text describes primary fracture (s)
  std::string fracture_planes, fragment_motion, debris;
};

/// The paper case of this name: "disc", "annulus" or "square" (a scene's paper_case key); none for
/// any other name. A run is matched by what its stored scene says, never by its file name.
std::optional<PaperCase> paper_case_named(const std::string& name);

}  // namespace analysis
