// `sphfrac study STUDY.toml [-o DIR] [--jobs N] [--dry-run]`: run every case of a study (axes of
// scene keys, crossed or zipped, over seeds) and write its report. Parsing only; the work is in
// study/ and analysis/report/study_*.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "analysis/io/input_error.hpp"
#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "sim/io/output_error.hpp"
#include "sim/scene/scene.hpp"
#include "study/run_study.hpp"

namespace cli {
namespace {

struct StudyArgs {
  study::StudyOptions options;
  std::string out;
  bool quiet = false;
};

std::string command_line(const StudyArgs& a) {
  std::string s = "sphfrac study " + a.options.file.string();
  if (!a.out.empty()) s += " -o " + a.out;
  return s;
}

void list_cases(const study::StudyOutcome& r) {
  for (const auto& c : r.plan.cases) {
    std::cout << c.name << ":";
    for (const auto& v : c.overrides) std::cout << " --set " << v;
    std::cout << "\n";
  }
  std::cout << fmt::format("{} cases, {} points\n", r.plan.cases.size(), r.plan.points.size());
}

ExitCode run(StudyArgs& a) {
  auto& o = a.options;
  if (!a.out.empty()) o.out = a.out;
  o.command = command_line(a);
  std::error_code ec;
  o.binary = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::cerr << "sphfrac study: cannot find its own executable: " << ec.message() << "\n";
    return 1;
  }
  if (!a.quiet) o.log = [](const std::string& line) { std::cerr << "sphfrac study: " << line << "\n"; };
  try {
    const auto r = study::run_study(o);
    if (o.dry_run) {
      list_cases(r);
      return 0;
    }
    std::cout << fmt::format("sphfrac study: {} cases: {} run, {} reused, {} stopped, {} failed; wrote {}\n",
                             r.plan.cases.size(), r.made, r.reused, r.stopped, r.failed, r.report.string());
    return r.stopped + r.failed > 0 ? 1 : 0;
  } catch (const study::StudyFileError& e) {
    std::cerr << "sphfrac study: bad study file: " << e.what() << "\n";
    return 2;
  } catch (...) {
    return run_error_exit("sphfrac study");
  }
}

}  // namespace

void register_study(CLI::App& app, ExitCode& code) {
  auto args = std::make_shared<StudyArgs>();
  auto& o = args->options;
  o.jobs = std::max(1u, std::thread::hardware_concurrency());
  auto* cmd = app.add_subcommand(
      "study",
      "Run a study: scene keys varied over lists or ranges (crossed or zipped) and seeds; means with 95 % "
      "intervals, differences against the seed scatter, error against resolution (docs/study.md)");
  cmd->add_option("study", o.file, "Study file (TOML, docs/study.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out,--output", args->out,
                  "output folder (default: the study file's `out`); cases go to DIR/cases/<name>/");
  cmd->add_option("-j,--jobs", o.jobs,
                  "runs at once, each a `sphfrac run` process (above 1 each gets --threads 1)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--dry-run", o.dry_run, "list the cases and their --set overrides; run nothing");
  cmd->add_flag(
      "--no-plots", [&o](std::int64_t) { o.plots = false; }, "skip the PNG plots");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress lines");
  cmd->footer(
      "A finished case (same resolved scene, same build, with an end record) is reused; an unfinished one "
      "is run again with --overwrite, so a killed study continues where it stopped. A case the solver "
      "stops is reported and left out. Writes DIR/study.md, study.csv, study.json and figures/. Exit "
      "code 0 all cases complete, 1 some stopped or failed, 2 bad study file or scene.");
  cmd->callback([args, &code] { code = run(*args); });
}

}  // namespace cli
