#pragma once
// One exit-code rule for the commands that make runs (converge, stability, study): the exception
// being handled, with its message on stderr, as the exit code of cli/commands.hpp.
#include <string>

#include "cli/commands.hpp"

namespace cli {

/// Call inside a catch block: rethrows the current exception and maps it. 2 for std::invalid_argument
/// (reported as `invalid_what`), a bad scene, an output error or a filesystem error; 1 for a run that
/// cannot be analysed and anything else.
ExitCode run_error_exit(const std::string& command, const std::string& invalid_what = "bad option");

}  // namespace cli
