// `sphfrac stability [MANIFEST] [-o DIR] [--small] [--only a,b] [--set k=v]`: run the stability
// scenes and write DIR/stability.md + DIR/stability.csv. Parsing only; the work is in study/stability.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/run_errors.hpp"
#include "sim/io/output_error.hpp"
#include "sim/scene/scene.hpp"
#include "study/stability.hpp"

namespace cli {
namespace {

std::string quoted(const std::string& a) {
  return a.find_first_of(" \"'$*?()[]{};&|<>") == std::string::npos ? a : "'" + a + "'";
}

std::string command_line(const study::StabilityOptions& o) {
  std::string s = "sphfrac stability " + quoted(o.manifest.string()) + " -o " + quoted(o.out.string());
  if (o.small) s += " --small";
  if (!o.only.empty()) {
    std::string list;
    for (const auto& n : o.only) list += (list.empty() ? "" : ",") + n;
    s += " --only " + list;
  }
  for (const auto& v : o.overrides) s += " --set " + quoted(v);
  return s;
}

ExitCode run(study::StabilityOptions& o, bool quiet) {
  o.command = command_line(o);
  if (!quiet) o.log = [](const std::string& line) { std::cerr << "sphfrac stability: " << line << "\n"; };
  try {
    const auto r = study::run_stability(o);
    std::cout << fmt::format("sphfrac stability: {} scenes, {} unexpected outcomes; wrote {} and {}\n",
                             r.rows.size(), r.unexpected, r.md.string(), r.csv.string());
    return r.unexpected > 0 ? 1 : 0;
  } catch (...) {
    return run_error_exit("sphfrac stability", "bad input");
  }
}

}  // namespace

void register_stability(CLI::App& app, ExitCode& code) {
  auto o = std::make_shared<study::StabilityOptions>();
  auto quiet = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "stability",
      "Run the stability scenes; table of outcome, steps, min dt, energy drift, penetration, diagnostic");
  cmd->add_option("manifest", o->manifest, "Stability manifest (TOML list of scenes and expected outcomes)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out,--output", o->out, "Output directory (runs go to DIR/runs)")
      ->capture_default_str();
  cmd->add_flag("--small", o->small,
                "Run each scene's small version (its `small` overrides in the manifest)");
  cmd->add_option("--only", o->only, "Scene names (file stems) to run, comma separated")->delimiter(',');
  cmd->add_option("--set", o->overrides, "Override a scene key in every run: key=value (repeatable)");
  cmd->add_flag("-q,--quiet", *quiet, "No progress lines");
  cmd->callback([o, quiet, &code] { code = run(*o, *quiet); });
}

}  // namespace cli
