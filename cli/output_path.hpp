#pragma once
// Output folders of the analysis subcommands: one rule for where they go by default and one for
// what a bad one does (exit code 2 with the path and the reason, before any work).
#include <filesystem>
#include <string>

namespace cli {

/// The default output folder of `input`: beside it, `<folder of input>/<stem><suffix>`, so that runs
/// of the same name in two folders never overwrite each other's outputs.
std::filesystem::path beside(const std::string& input, const std::string& suffix);

/// Creates `dir` (and its parents) and checks that a file can be written in it. Empty when it can,
/// else the reason, for "<command>: output folder <dir>: <reason>".
std::string prepare_output_dir(const std::filesystem::path& dir);

}  // namespace cli
