// sphfrac compare RUN...: the per-shape comparison of several runs (tables and overlaid curves).
// Parsing only; the work is in analysis/report.
#include <filesystem>
#include <iostream>
#include <memory>

#include "analysis/report/comparison.hpp"
#include "analysis/report/load_snapshot.hpp"
#include "cli/commands.hpp"
#include "cli/output_path.hpp"

namespace cli {
namespace {

struct CompareArgs {
  std::vector<std::string> inputs;
  std::optional<double> time;
  std::string out = "comparison";
  std::optional<double> initial_speed;
  analysis::AnalysisOptions options;
  bool no_plots = false;
  std::string reproduction;  ///< paper reproduction report to write, if any
  bool allow_unfinished = false;
};

ExitCode run(const CompareArgs& a) {
  try {
    if (const std::string why = prepare_output_dir(a.out); !why.empty()) {
      std::cerr << "sphfrac compare: output folder " << a.out << ": " << why << "\n";
      return 2;
    }
    if (!a.reproduction.empty()) {
      const auto folder = std::filesystem::path(a.reproduction).parent_path();
      if (const std::string why = prepare_output_dir(folder.empty() ? "." : folder); !why.empty()) {
        std::cerr << "sphfrac compare: --reproduction " << a.reproduction << ": " << why << "\n";
        return 2;
      }
    }
    std::vector<analysis::ComparedRun> runs;
    for (const auto& input : a.inputs) {
      analysis::ReadOptions read;
      read.time = a.time;
      runs.push_back(analysis::load_compared_run(input, read, a.initial_speed, a.options));
      const auto& p = runs.back().result.provenance;
      if (!p.run_end.empty())
        std::cout << "sphfrac compare: " << input << ": how the run ended: " << p.run_end << "\n";
      if (p.run_unfinished && !a.allow_unfinished) {
        std::cerr << "sphfrac compare: " << input << ": the run did not complete (" << p.run_end
                  << "); its numbers would stand beside the paper's as if it had. Finish it (sphfrac run "
                     "--resume), or pass --allow-unfinished to compare it as it is\n";
        return 2;
      }
    }
    analysis::write_comparison(runs, a.out, !a.no_plots);
    if (!a.reproduction.empty()) {
      std::string command = "sphfrac compare";
      for (const auto& i : a.inputs) command += " " + i;
      command += " -o " + a.out + " --reproduction " + a.reproduction;
      analysis::write_reproduction_report(runs, a.reproduction, a.out, command);
      std::cout << "sphfrac compare: wrote " << a.reproduction << "\n";
    }
    std::cout << "sphfrac compare: " << runs.size() << (runs.size() == 1 ? " run" : " runs") << "; wrote "
              << (std::filesystem::path(a.out) / "comparison.md").string() << "\n";
    return 0;
  } catch (const analysis::InputError& e) {
    std::cerr << "sphfrac compare: bad input: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "sphfrac compare: output " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sphfrac compare: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void register_compare(CLI::App& app, ExitCode& code) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "Per-shape comparison of runs, beside the paper's values");
  cmd->add_option(
         "runs", args->inputs,
         "run files; a run whose scene says paper_case = disc, annulus or square gets the paper's values")
      ->required();
  cmd->add_option("--time", args->time,
                  "analyse the snapshot nearest this time since contact (s); default: last");
  cmd->add_option("-o,--out,--output", args->out, "output directory")->capture_default_str();
  cmd->add_option("--initial-speed", args->initial_speed,
                  "impact speed (m/s); default: each file's first snapshot");
  cmd->add_option("--damage-threshold", args->options.link.damage_threshold, "debris at or above this damage")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--link-factor", args->options.link.link_factor, "link length in spacings")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--min-particles", args->options.min_fragment_particles,
                  "particles a counted fragment needs")
      ->capture_default_str();
  cmd->add_flag("--no-plots", args->no_plots, "skip the PNG curves");
  cmd->add_flag(
      "--allow-unfinished", args->allow_unfinished,
      "also compare runs that did not complete (stopped, interrupted or killed); they are marked so");
  cmd->add_option("--reproduction", args->reproduction,
                  "also write the paper reproduction report to this file (e.g. docs/paper-reproduction.md)");
  cmd->callback([args, &code] { code = run(*args); });
}

}  // namespace cli
