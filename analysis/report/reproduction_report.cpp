// docs/paper-reproduction.md: our three paper cases beside the paper's numbers, with the
// difference for each and what we think causes it. The numbers are computed; the explanations are
// standing text per quantity (they say what a difference would come from, not that it is small).
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "analysis/report/comparison.hpp"
#include "analysis/report/format.hpp"
#include "analysis/report/shape_order.hpp"

namespace analysis {
namespace {

namespace fs = std::filesystem;

// ours - paper in the quantity's unit (percentage points for fractions), and relative to the paper.
std::string difference(const std::optional<double>& ours, const std::optional<double>& paper, Unit u) {
  if (!ours || !paper) return "";
  const double d = *ours - *paper;
  std::string abs;
  switch (u) {
    case Unit::kFraction:
      abs = fmt::format("{:+.1f} pp", 100 * d);
      break;
    case Unit::kMilliseconds:
      abs = fmt::format("{:+.3g} ms", d * 1e3);
      break;
    default:
      abs = fmt::format("{:+.3g}", d);
  }
  if (*paper != 0) abs += fmt::format(" ({:+.0f} %)", 100 * d / std::abs(*paper));
  return abs;
}

// What we think moves each quantity away from the paper's value. Standing text: the measured
// differences are printed beside it.
const std::map<std::string, std::string>& reasons() {
  static const std::map<std::string, std::string> r{
      {"restitution_mean_speed",
       "The paper defines it as mean post-collision speed over initial speed but does not say when it is "
       "measured or how debris is weighted; we take the mass-weighted mean particle speed at the analysed "
       "snapshot (1 ms), debris included. Its own numbers are not consistent with its KE lost under that "
       "definition (0.79^2 = 0.62 for the disc, see the notes). The strength reading of the Weibull "
       "parameters (k in cm^-3, V = dx^3, one threshold per particle) sets how much of the rock pulverises, "
       "and the debris speed dominates this mean: docs/damage-readings.md shows how it moves."},
      {"kinetic_lost_fraction",
       "Ours is 1 - KE(1 ms)/KE(0) for all material. The paper's 62/48/20 % may be the energy retained "
       "rather than lost (0.79^2 = 0.62); the order of the shapes under both readings is given under the "
       "table of numbers above. In our runs the energy goes into elastic waves, damage and artificial "
       "viscosity at the "
       "crushed contact; the paper's plate model (unstated) and its viscosity coefficients (unstated) move "
       "this directly."},
      {"min_kinetic_ratio",
       "The minimum KE is reached when the rock is most compressed; it is low when the rock stays intact "
       "long "
       "enough to stop and store the energy elastically. Our disc keeps more KE at the minimum (it starts "
       "crushing and ejecting debris from the contact earlier), our annulus less. Sensitive to the flaw "
       "strength reading and to the contact stiffness."},
      {"peak_elastic_ratio",
       "From the damaged stress the particles carry (the EOS energy of the density change plus S:S/4G). A "
       "stronger rock stores more before its stress is relieved by damage; the paper does not say how its "
       "elastic energy is computed (from the damaged or the undamaged stress), which changes this number "
       "most "
       "for the shapes that crack early. Until 2026-12-15 the corrected velocity gradient entered the stress "
       "rate but not the momentum equation, which overstated the elastic energy where the correction matters "
       "(free surfaces, corners); with the energy-consistent pair now in place the square's peak fell from "
       "62 % to 27 % and the disc's from 60 % to 58 % (docs/validation.md), so the disc's excess over the "
       "paper is not that artefact."},
      {"loading_duration",
       "Ours is the time the elastic energy stays above 5 % of its peak, from the time series; the paper's "
       "was read off its figure. The 5 % level is a choice: a lower level lengthens ours."},
      {"kinetic_change_after_unloading",
       "KE(1 ms)/KE(0) minus the same at the end of unloading. The paper's positive values mean fragments "
       "are pushed apart after unloading; ours are near zero or negative, i.e. after unloading our debris "
       "keeps losing energy to artificial viscosity in the crushed zone. Depends on the viscosity "
       "coefficients (Gray et al. 2001 defaults, alpha = beta = 1) which the paper does not give."},
      {"mean_damage_end_of_unloading",
       "Volume-weighted mean damage at the end of elastic unloading (our reading of the paper's point P). "
       "Close to the paper for all three shapes; the volume weighting is ours (the paper does not say)."},
      {"final_mean_damage",
       "Volume-weighted mean damage at 1 ms. The order of the shapes (which one ends most damaged) is the "
       "comparison that matters; the level moves with the flaw strength reading (docs/damage-readings.md)."},
  };
  return r;
}

std::ofstream open(const fs::path& p) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream out(p);
  if (!out)
    throw std::filesystem::filesystem_error("cannot write", p,
                                            std::error_code(errno, std::generic_category()));
  return out;
}

std::string motion_words(const AnalysisResult& r) {
  if (!r.rock.direction_index) return "n/a";
  const double di = *r.rock.direction_index;
  if (di > 0.6) return "mostly vertical";
  if (di < 0.4) return "mostly horizontal";
  return "mixed vertical and horizontal";
}

}  // namespace

void write_reproduction_report(const std::vector<ComparedRun>& runs, const fs::path& file,
                               const fs::path& figures_dir, const std::string& command) {
  const auto rows = comparison_rows(runs);
  auto o = open(file);
  o << "# Reproducing the paper: three rock shapes at 100 m/s\n\n"
    << "Generated by the main job (`scripts/main.sh`, the README's first command), which runs the three "
       "paper "
       "cases, analyses them and ends with\n\n```sh\n"
    << command
    << "\n```\n\nDo not edit by hand: rerun the main job. The physical choices behind the cases "
       "(Weibull k read in cm^-3, particle volume dx^3, one threshold per particle, ring lattice, the "
       "annulus read as diameters 100/50 mm, the square tilted 5 degrees off vertex-down) are "
       "documented in `cases/paper/README.md`; the paper's numbers and its inconsistencies are in "
       "the reading notes.\n\n";
  o << "## Runs\n\n";
  for (const auto& r : runs) {
    const auto& p = r.result.provenance;
    o << "- **" << r.name << "**: `" << p.input << "`, " << r.result.particle_count
      << " particles, analysed at t = " << format::num(r.result.time * 1e3, 3) << " ms";
    if (!p.version.empty()) o << ", " << p.version;
    if (p.seed) o << ", seed " << *p.seed;
    if (!p.flaw_mode.empty()) o << ", flaw mode " << p.flaw_mode;
    o << "\n";
  }

  o << "\n## Numbers beside the paper's\n\nDifference: ours minus the paper's (pp: percentage points), and "
       "relative to the paper's value.\n\n| quantity |";
  std::string rule = "|---|";
  for (const auto& r : runs) {
    o << " " << r.name << " | paper | difference |";
    rule += "---|---|---|";
  }
  o << "\n" << rule << "\n";
  for (const auto& row : rows) {
    bool any_paper = false;
    for (const auto& p : row.paper) any_paper |= p.has_value();
    if (!any_paper) continue;
    o << "| " << row.label << " |";
    for (std::size_t k = 0; k < runs.size(); ++k)
      o << " " << show_value(row.ours[k], row.unit) << " | "
        << (row.paper[k] ? show_value(row.paper[k], row.unit) : "") << " | "
        << difference(row.ours[k], row.paper[k], row.unit) << " |";
    o << "\n";
  }
  for (const auto& row : rows)
    if (row.key == "kinetic_lost_fraction") {
      std::vector<std::string> names;
      for (const auto& r : runs) names.push_back(r.name);
      const std::string order = kinetic_order_sentence(names, row.ours, row.paper);
      if (!order.empty()) o << "\nKinetic energy, both readings of the paper's column: " << order << "\n";
    }
  o << "\nDefinitions:\n\n";
  for (const auto& row : rows) {
    bool any_paper = false;
    for (const auto& p : row.paper) any_paper |= p.has_value();
    if (any_paper) o << "- **" << row.label << "**: " << row.definition << ".\n";
  }

  o << "\n## Primary fracture orientation\n\nCracked material is damage >= "
    << format::num(runs.empty() ? 0.99 : runs.front().result.labels.damage_threshold)
    << ". The crushed zone at the contact is cracked material too and, being wide and flat, it pulls the "
       "principal axis towards the horizontal; the angles seen from the contact point separate it (near 90 "
       "deg) "
       "from cracks running up into the rock. The axis angle is the major principal axis of the cracked mass "
       "to the vertical (impact axis); the "
       "elongation says how line-like the cracked mass is (1: one straight line). The angles from the "
       "contact "
       "point are 0 deg straight above it and 90 deg level with it; the share columns give the cracked mass "
       "in 15-degree bins.\n\n"
    << "| case | snapshot | cracked mass | axis to vertical | elongation | median angle from contact | 0-15 "
       "| 15-30 "
       "| 30-45 | 45-60 | 60-75 | 75-90 | the paper "
       "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    if (!r.cracks) continue;
    const auto& c = *r.cracks;
    const auto paper = r.paper;
    o << "| " << r.name << " | " << format::num(r.cracks_time * 1e3, 3) << " ms | "
      << format::percent(c.cracked_mass_fraction) << " | " << format::num(c.axis_angle_deg, 3) << " deg | "
      << format::num(c.elongation, 2) << " | " << format::num(c.median_angle_deg, 3) << " deg |";
    for (double share : c.mass_share_by_angle) o << " " << fmt::format("{:.0f} %", 100 * share) << " |";
    o << " " << (paper ? paper->fracture_planes : "") << " |\n";
  }
  o << "\nSnapshots: ";
  for (const auto& r : runs)
    if (r.cracks) o << r.name << " at " << r.cracks_when << "; ";
  o << "pictures of the damage field at the paper's times are in `results/paper/<case>-snapshots/` after the "
       "main job.\n\n";

  o << "## Fragment motion and debris\n\n| case | fragments | largest | debris | direction index | reads as "
       "| "
       "mean fragment speed | fastest debris | the paper: motion | the paper: debris |\n"
       "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    const auto paper = r.paper;
    const auto& k = r.result.rock;
    o << "| " << r.name << " | " << k.fragment_count << " | "
      << format::percent(k.largest_fragment_mass_fraction) << " | " << format::percent(k.debris_mass_fraction)
      << " | " << format::num(k.direction_index, 2) << " | " << motion_words(r.result) << " | "
      << show_value(k.mean_fragment_speed, Unit::kSpeed) << " | "
      << show_value(k.max_debris_speed, Unit::kSpeed) << " | " << (paper ? paper->fragment_motion : "")
      << " | " << (paper ? paper->debris : "") << " |\n";
  }
  for (const auto& r : runs)
    if (r.result.rock.max_debris_speed && r.result.options.reference &&
        *r.result.rock.max_debris_speed > 3 * r.result.options.reference->mean_speed)
      o << "\n**" << r.name << "**: a debris particle moves at "
        << show_value(r.result.rock.max_debris_speed, Unit::kSpeed)
        << ", more than three times the impact speed. We take such a particle for a numerical artefact (a "
           "fully damaged particle squeezed at the contact), not a physical fragment; mean speeds are "
           "mass-weighted "
           "and barely move, but do not trust single fastest-debris values.\n";
  o << "\nDirection index: mass-weighted share of fragment momentum along the impact axis (1: all vertical, "
       "0: "
       "all sideways); 'reads as' puts it in words (> 0.6 vertical, < 0.4 horizontal).\n\n";

  o << "## Where we differ, and what we think the reason is\n\nListed where ours differs from the paper's by "
       "more "
       "than 20 % of the paper's value.\n\n";
  for (const auto& row : rows) {
    std::string cases;
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (row.ours[k] && row.paper[k] && *row.paper[k] != 0 &&
          std::abs(*row.ours[k] - *row.paper[k]) > 0.2 * std::abs(*row.paper[k]))
        cases += (cases.empty() ? "" : ", ") + runs[k].name + " " + show_value(row.ours[k], row.unit) +
                 " vs " + show_value(row.paper[k], row.unit);
    if (cases.empty()) continue;
    const auto it = reasons().find(row.key);
    o << "- **" << row.label << "** (" << cases << "). " << (it != reasons().end() ? it->second : "") << "\n";
  }

  // The curves are copied beside the report so that it stands alone (the run folder is not kept).
  const fs::path base = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const fs::path own = fs::path("figures") / file.stem();
  o << "\n## Curves\n\nMean damage (cf. the paper's Fig. 4) and kinetic energy (cf. Fig. 6) over time since "
       "contact; dashed: the paper's level.\n\n";
  for (const char* png : {"mean_damage.png", "kinetic_energy_ratio.png"})
    if (fs::exists(figures_dir / png)) {
      fs::create_directories(base / own);
      fs::copy_file(figures_dir / png, base / own / png, fs::copy_options::overwrite_existing);
      o << "![" << png << "](" << (own / png).generic_string() << ")\n\n";
    }
}

}  // namespace analysis
