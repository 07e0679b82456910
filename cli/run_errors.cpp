#include "cli/run_errors.hpp"

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "analysis/io/input_error.hpp"
#include "sim/io/output_error.hpp"
#include "sim/scene/scene.hpp"

namespace cli {

ExitCode run_error_exit(const std::string& command, const std::string& invalid_what) {
  try {
    throw;
  } catch (const std::invalid_argument& e) {
    std::cerr << command << ": " << invalid_what << ": " << e.what() << "\n";
    return 2;
  } catch (const sim::SceneError& e) {
    std::cerr << command << ": bad scene: " << e.what() << "\n";
    return 2;
  } catch (const analysis::InputError& e) {
    std::cerr << command << ": cannot analyse a run: " << e.what() << "\n";
    return 1;
  } catch (const sim::io::OutputError& e) {
    std::cerr << command << ": output error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << command << ": output " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << command << ": error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << command << ": error: an unknown exception\n";
    return 1;
  }
}

}  // namespace cli
