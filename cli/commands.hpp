#pragma once
// Each subcommand lives in its own file and registers itself on the top-level app.
// Handlers return the process exit code, one rule for every subcommand: 0 success; 2 bad input,
// a bad option or an output path that cannot be written (the message names the path and the
// reason, found before any work where it can be); 1 a run that failed (a health check stopped it,
// a study's run stopped or came out unexpected) or an unexpected error. 128 + signal: stopped by it.
#include <CLI/CLI.hpp>
#include <functional>

namespace cli {

/// Set by a subcommand's callback; main() returns it.
using ExitCode = int;

void register_run(CLI::App& app, ExitCode& code);
void register_analyze(CLI::App& app, ExitCode& code);
void register_compare(CLI::App& app, ExitCode& code);
void register_snapshots(CLI::App& app, ExitCode& code);
void register_converge(CLI::App& app, ExitCode& code);
void register_stability(CLI::App& app, ExitCode& code);
void register_study(CLI::App& app, ExitCode& code);

}  // namespace cli
