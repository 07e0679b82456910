// sphfrac: one command, one subcommand per job. Parsing only; the work is in the libraries.
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "sim/io/run_writer.hpp"

int main(int argc, char** argv) {
  sim::io::disable_hdf5_exit_cleanup();  // a full disk must end with exit code 2, not a crash
  CLI::App app{"sphfrac: SPH brittle fracture of rocks and fragment analysis"};
  app.require_subcommand(1);
  cli::ExitCode code = 0;
  cli::register_run(app, code);
  cli::register_analyze(app, code);
  cli::register_compare(app, code);
  cli::register_snapshots(app, code);
  cli::register_converge(app, code);
  cli::register_stability(app, code);
  cli::register_study(app, code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "sphfrac: error: " << e.what() << "\n";
    return 1;
  }
  return code;
}
