// sphfrac analyze RUN [--time T | --frame N] [options]: fragments, statistics and plots of one
// snapshot. Parsing only; the work is in analysis/report.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "analysis/report/load_snapshot.hpp"
#include "analysis/report/write_analysis.hpp"
#include "cli/commands.hpp"
#include "cli/output_path.hpp"

namespace cli {
namespace {

struct AnalyzeArgs {
  std::string input;
  std::optional<double> time;
  std::optional<int> frame;
  std::string out;
  std::optional<double> initial_speed;
  std::vector<double> impact_direction{0.0, -1.0, 0.0};
  analysis::AnalysisOptions options;
  std::optional<double> link_length;
  std::optional<std::string> mass_column, damage_column;
  std::optional<double> mass;
  std::vector<std::string> type_mass;  ///< TYPE=VALUE
  bool no_plots = false;
};

ExitCode run(AnalyzeArgs& a) {
  try {
    a.options.link.link_length = a.link_length;
    a.options.impact_direction = {a.impact_direction[0], a.impact_direction[1], a.impact_direction[2]};
    if (!(a.options.impact_direction.norm() > 0.0)) {
      std::cerr << "sphfrac analyze: --impact-direction must be non-zero\n";
      return 2;
    }
    analysis::ReadOptions read;
    read.time = a.time;
    read.frame = a.frame;
    read.mass_column = a.mass_column;
    read.mass = a.mass;
    for (const auto& tm : a.type_mass) {
      const auto eq = tm.find('=');
      std::size_t used_t = 0, used_m = 0;
      int type = 0;
      double mass = 0;
      try {
        type = std::stoi(tm.substr(0, eq), &used_t);
        mass = std::stod(tm.substr(eq + 1), &used_m);
      } catch (const std::exception&) {
        used_t = 0;
      }
      if (eq == std::string::npos || used_t != eq || used_m != tm.size() - eq - 1 || !(mass > 0) ||
          !std::isfinite(mass)) {
        std::cerr << "sphfrac analyze: --type-mass " << tm
                  << ": expected TYPE=VALUE, an atom type and its mass in kg (> 0), e.g. 1=2.5e-3\n";
        return 2;
      }
      read.type_mass[type] = mass;
    }
    read.damage_column = a.damage_column;
    const auto loaded = analysis::load_snapshot(a.input, read, a.initial_speed, a.options.impact_direction);
    if (!loaded.provenance.run_end.empty())
      std::cout << "sphfrac analyze: " << a.input << ": how the run ended: " << loaded.provenance.run_end
                << "\n";
    const std::filesystem::path out =
        a.out.empty() ? beside(a.input, "-analysis") : std::filesystem::path(a.out);
    if (const std::string why = prepare_output_dir(out); !why.empty()) {
      std::cerr << "sphfrac analyze: output folder " << out.string() << ": " << why << "\n";
      return 2;
    }
    if (!loaded.note.empty()) std::cerr << "sphfrac analyze: note: " << loaded.note << "\n";
    const auto result = analysis::analyze_loaded(loaded, a.options);
    analysis::write_analysis(loaded.particles, result, out, {.plots = !a.no_plots});
    const auto n = result.rock.fragment_count;
    std::cout << "sphfrac analyze: " << n << (n == 1 ? " fragment" : " fragments") << ", debris "
              << 100.0 * result.rock.debris_mass_fraction << " % of the mass; wrote "
              << (out / "report.md").string() << "\n";
    return 0;
  } catch (const analysis::InputError& e) {
    std::cerr << "sphfrac analyze: bad input: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "sphfrac analyze: output " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sphfrac analyze: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void register_analyze(CLI::App& app, ExitCode& code) {
  auto args = std::make_shared<AnalyzeArgs>();
  auto* cmd =
      app.add_subcommand("analyze", "Fragments, statistics and plots of one snapshot (docs/analysis.md)");
  cmd->add_option("input", args->input, "run file (.h5), CSV table or LAMMPS dump")->required();
  auto* t = cmd->add_option("--time", args->time, "snapshot nearest this time since contact (s)");
  cmd->add_option("--frame", args->frame, "snapshot index (negative counts from the end; default: last)")
      ->excludes(t);
  cmd->add_option("-o,--out,--output", args->out,
                  "output directory (default: <input stem>-analysis beside the input)");
  auto& o = args->options;
  cmd->add_option(
      "--mass-column", args->mass_column,
      "CSV/LAMMPS column holding the mass (default: mass; a LAMMPS peri dump's mass is the density)");
  cmd->add_option("--mass", args->mass,
                  "mass of every particle (kg) when the CSV/LAMMPS file has no mass column")
      ->check(CLI::PositiveNumber);
  cmd->add_option(
      "--type-mass", args->type_mass,
      "LAMMPS without a mass column: TYPE=VALUE, the mass (kg) of each atom of that type (repeatable)");
  cmd->add_option("--damage-column", args->damage_column,
                  "CSV/LAMMPS column holding the damage (default: damage, else c_damage)");
  cmd->add_option("--damage-threshold", o.link.damage_threshold,
                  "damage at or above which a particle is debris")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  auto* ll =
      cmd->add_option("--link-length", args->link_length, "link length (m); default: factor x spacing");
  cmd->add_option("--link-factor", o.link.link_factor,
                  "link length in spacings (median NN distance if unknown)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->excludes(ll);
  cmd->add_option("--min-particles", o.min_fragment_particles, "particles a fragment needs to be counted")
      ->capture_default_str();
  cmd->add_option("--impact-direction", args->impact_direction, "impact direction x y z")
      ->expected(3)
      ->capture_default_str();
  cmd->add_option("--initial-speed", args->initial_speed,
                  "impact speed (m/s) for restitution; default: the file's first snapshot");
  cmd->add_option("--speed-max", o.speed_colour_max, "top of the speed colour scale (m/s)")
      ->capture_default_str();
  cmd->add_flag("--no-plots", args->no_plots, "skip the PNG plots");
  cmd->callback([args, &code] { code = run(*args); });
}

}  // namespace cli
