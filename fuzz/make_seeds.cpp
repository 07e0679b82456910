// Writes seed inputs for fuzz_hdf5: small valid runs from sphfrac's own writer, so the seeds follow
// docs/file-format.md as it is now. The fuzzer feeds one file at a time, so the seeds are the runs'
// frame files (each reads on its own) and end records, flattened into DIR. Usage: fuzz_make_seeds DIR
#include <cstdio>
#include <filesystem>

#include "sim/io/run_writer.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds DIR\n");
    return 2;
  }
  std::filesystem::create_directories(argv[1]);
  for (int n : {1, 3, 12}) {
    sim::io::RunInfo info;
    info.scene_toml = "spacing = 0.001\n";
    info.spacing = 1e-3;
    info.smoothing_length = 1.5e-3;
    info.limiter_names = {"cfl", "force"};
    const auto work = std::filesystem::path(argv[1]) / "work";
    std::filesystem::create_directories(work);
    const auto path = work / ("run" + std::to_string(n) + ".h5");
    sim::io::RunWriter w(path, info);
    for (int k = 0; k < 2; ++k) {
      sim::io::Frame f;
      f.time = f.time_since_contact = 1e-6 * k;
      f.step = k;
      std::vector<double> pos, vel, mass(n, 1e-3), damage(n, 0.25 * k), vm(n, 1e6);
      for (int i = 0; i < n; ++i) {
        f.id.push_back(i);
        pos.insert(pos.end(), {1e-3 * i, 1e-3 * (i % 3), 0.0});
        vel.insert(vel.end(), {0.0, -10.0, 0.0});
      }
      f.fields = {{"position", 3, pos},
                  {"velocity", 3, vel},
                  {"mass", 1, mass},
                  {"damage", 1, damage},
                  {"von_mises", 1, vm}};
      w.write_frame(f);
      w.append_timeseries({{"time", f.time}, {"kinetic_energy", 1.0}, {"dt_limiter", 0.0}});
    }
    w.append_timeseries({{"time", 3e-6}, {"kinetic_energy", 0.5}, {"dt_limiter", 1.0}});
    w.finish({"completed", "", "", 3e-6, 3});
    const std::string stem = "run" + std::to_string(n);
    for (int k = 0; k < 2; ++k)
      std::filesystem::copy_file(
          work / (stem + ".frames") / ("00000" + std::to_string(k) + ".h5"),
          std::filesystem::path(argv[1]) / (stem + "-frame" + std::to_string(k) + ".h5"),
          std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(work / (stem + ".end.h5"), std::filesystem::path(argv[1]) / (stem + "-end.h5"),
                               std::filesystem::copy_options::overwrite_existing);
  }
  std::filesystem::remove_all(std::filesystem::path(argv[1]) / "work");
  return 0;
}
