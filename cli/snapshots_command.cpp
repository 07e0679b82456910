// `sphfrac snapshots RUN.h5 [--times t,...] [-o DIR]`: paper-style pictures of a run.
#include <iostream>
#include <memory>

#include "analysis/io/input_error.hpp"
#include "analysis/io/read_particles.hpp"
#include "analysis/report/snapshot_pictures.hpp"
#include "cli/commands.hpp"
#include "cli/output_path.hpp"

namespace cli {

void register_snapshots(CLI::App& app, ExitCode& code) {
  struct Args {
    std::string input, out;
    analysis::SnapshotPictureOptions options;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "snapshots",
      "PNG pictures of a run coloured by von Mises stress, damage and speed (paper Figs. 1-3, 5)");
  cmd->add_option("run", args->input, "run file (.h5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--times", args->options.times,
                  "times since first contact (s), comma separated; default: last")
      ->delimiter(',');
  cmd->add_option("-o,--out,--output", args->out,
                  "output folder (default: <run stem>-snapshots beside the run)");
  cmd->add_option("--stress-max", args->options.stress_max, "top of the von Mises scale (Pa)")
      ->capture_default_str();
  cmd->add_option("--speed-max", args->options.speed_max, "top of the speed scale (m/s)")
      ->capture_default_str();
  cmd->callback([args, &code]() {
    try {
      const std::string out = args->out.empty() ? beside(args->input, "-snapshots").string() : args->out;
      if (const std::string why = prepare_output_dir(out); !why.empty()) {
        std::cerr << "sphfrac snapshots: output folder " << out << ": " << why << "\n";
        code = 2;
        return;
      }
      if (analysis::detect_format(args->input) == analysis::InputFormat::kSphfracHdf5)
        std::cout << "sphfrac snapshots: " << args->input
                  << ": how the run ended: " << analysis::read_run_end(args->input).summary() << "\n";
      const auto files = analysis::write_snapshot_pictures(args->input, out, args->options);
      std::cout << "sphfrac snapshots: wrote " << files.size() << " pictures to " << out << "\n";
      code = 0;
    } catch (const analysis::InputError& e) {
      std::cerr << "sphfrac snapshots: bad input: " << e.what() << "\n";
      code = 2;
    } catch (const std::filesystem::filesystem_error& e) {
      std::cerr << "sphfrac snapshots: output " << e.path1().string() << ": " << e.code().message() << "\n";
      code = 2;
    } catch (const std::exception& e) {
      std::cerr << "sphfrac snapshots: error: " << e.what() << "\n";
      code = 1;
    }
  });
}

}  // namespace cli
