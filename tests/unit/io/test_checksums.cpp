// Checksums (docs/file-format.md): one bit flipped inside the stored data of any dataset of a real
// run (frame files, head, end record) or of its restart data is refused with "checksum mismatch"
// and the dataset's name; a bit flipped in an attribute value is refused by HDF5's metadata
// checksum. Without the checksums each flip would be read as a slightly different number.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "analysis/io/read_particles.hpp"
#include "sim/io/restart_file.hpp"
#include "sim/run.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/run_files.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;

namespace {

// Where HDF5 keeps a dataset's first chunk in its file.
struct Stored {
  std::string dataset;  // e.g. "/position", "/timeseries/dt", "/restart/particles.x"
  haddr_t offset = 0;
  hsize_t size = 0;
};

herr_t visit(hid_t obj, const char* name, const H5O_info_t* info, void* data) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  const hid_t ds = H5Dopen2(obj, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(ds);  // HDF5 1.10.8's chunk queries refuse H5S_ALL
  hsize_t chunks = 0;
  if (ds >= 0 && H5Dget_num_chunks(ds, space, &chunks) >= 0 && chunks > 0) {
    hsize_t offset[4] = {};
    unsigned mask = 0;
    Stored s{std::string("/") + name, 0, 0};
    if (H5Dget_chunk_info(ds, space, 0, offset, &mask, &s.offset, &s.size) >= 0 && s.size > 8)
      static_cast<std::vector<Stored>*>(data)->push_back(s);
  }
  H5Sclose(space);
  H5Dclose(ds);
  return 0;
}

std::vector<Stored> stored_datasets(const fs::path& file) {
  std::vector<Stored> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  H5Ovisit(f, H5_INDEX_NAME, H5_ITER_INC, visit, &out);
  H5Fclose(f);
  return out;
}

// Flips bit 4 of the byte at `offset` (twice restores it).
void flip(const fs::path& file, std::uintmax_t offset) {
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(offset));
  char c = 0;
  io.read(&c, 1);
  c = static_cast<char>(c ^ 0x10);
  io.seekp(static_cast<std::streamoff>(offset));
  io.write(&c, 1);
}

class Checksums : public testing_support::TempDirTest {
 protected:
  Checksums() : TempDirTest("sphfrac_checksums_") {}
  void SetUp() override {
    TempDirTest::SetUp();
    // A small real run of the paper disc (damage, plate), stopped as SIGTERM would stop it: frames,
    // time series, end record and restart data.
    auto scene = sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml",
                                 {"target_count=300", "time.end=5e-5", "output.every=1e-5",
                                  "output.dir=" + sim::toml_string(dir_.string())});
    sim::RunOptions opt;
    int steps = 0;
    opt.stop_requested = [&] { return ++steps > 100; };
    opt.stop_reason = [] { return std::string("SIGTERM"); };
    const auto s = sim::run_scene(scene, opt);
    ASSERT_TRUE(s.interrupted);
    h5_ = s.h5;
  }
  fs::path h5_;
};

void expect_refused(const std::function<void()>& read, const std::string& name, const std::string& trace) {
  try {
    read();
    ADD_FAILURE() << trace << ": read without an error";
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("checksum mismatch"), std::string::npos) << trace << ": " << msg;
    EXPECT_NE(msg.find(name), std::string::npos) << trace << ": expected '" << name << "' in: " << msg;
  }
}

}  // namespace

TEST_F(Checksums, AFlippedBitInAnyDatasetOfARunIsRefusedByName) {
  const std::string run = h5_.string();
  const auto frames = analysis::read_run_meta(run).frames;
  ASSERT_GE(frames.size(), 3u);
  int checked = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const fs::path file = frames[k].file;
    const std::string label =
        fs::path(file).parent_path().filename().string() + "/" + file.filename().string();
    for (const Stored& s : stored_datasets(file)) {
      flip(file, s.offset + s.size / 2);
      const std::string name = label + ":" + s.dataset;
      if (s.dataset.rfind("/timeseries/", 0) == 0) {
        expect_refused([&] { analysis::read_timeseries(run); }, name, name);
      } else {
        analysis::ReadOptions opt;
        opt.frame = static_cast<int>(k);
        expect_refused([&] { analysis::read_particles(run, opt); }, name, name);
      }
      flip(file, s.offset + s.size / 2);
      ++checked;
    }
  }
  const fs::path end = sim::io::end_record_path(h5_);
  for (const Stored& s : stored_datasets(end)) {
    flip(end, s.offset + s.size / 2);
    expect_refused([&] { analysis::read_timeseries(run); }, "disc.end.h5:" + s.dataset, s.dataset);
    flip(end, s.offset + s.size / 2);
    ++checked;
  }
  const auto head = stored_datasets(h5_);
  ASSERT_EQ(head.size(), 1u);  // the scene text
  flip(h5_, head[0].offset + head[0].size / 2);
  expect_refused([&] { analysis::read_run_meta(run); }, "/scene", "head /scene");
  flip(h5_, head[0].offset + head[0].size / 2);
  EXPECT_GT(checked, 3 * 20);
  // Every flip was undone: the run reads again.
  EXPECT_NO_THROW(analysis::read_particles(run));
  EXPECT_NO_THROW(analysis::read_timeseries(run));
}

TEST_F(Checksums, AFlippedBitInAnyDatasetOfTheRestartDataIsRefusedByName) {
  const fs::path restart = sim::io::restart_path(h5_);
  const auto stored = stored_datasets(restart);
  ASSERT_GE(stored.size(), 5u);
  for (const Stored& s : stored) {
    flip(restart, s.offset + s.size / 2);
    expect_refused([&] { sim::io::read_restart(h5_); }, s.dataset, s.dataset);
    flip(restart, s.offset + s.size / 2);
  }
  EXPECT_NO_THROW(sim::io::read_restart(h5_));
}

// An attribute value (a frame's time, the restart data's clock) lives in its object's header,
// which HDF5 1.8-format files checksum: one flipped bit in the value is refused.
TEST_F(Checksums, AFlippedBitInAnAttributeValueIsRefused) {
  const auto frames = analysis::read_run_meta(h5_.string()).frames;
  const fs::path file = frames[1].file;
  const double time = frames[1].time;
  // The value's bytes outside every dataset's data (the time series holds the same time): in the
  // object header, or in the dense attribute storage of an object with many attributes.
  auto flip_in_header = [&](const fs::path& path, const std::string&, double value) {
    const auto data = stored_datasets(path);
    const std::string bytes = testing_support::read_bytes(path);
    char needle[8];
    std::memcpy(needle, &value, 8);
    std::size_t at = bytes.find(std::string(needle, 8));
    auto in_data = [&](std::size_t pos) {
      return std::any_of(data.begin(), data.end(),
                         [&](const Stored& d) { return pos >= d.offset && pos < d.offset + d.size; });
    };
    while (at != std::string::npos && in_data(at)) at = bytes.find(std::string(needle, 8), at + 1);
    ASSERT_NE(at, std::string::npos) << path << ": the value is in no attribute";
    flip(path, at);  // bit 4 of the lowest mantissa byte: an unchecked reader would see another value
  };
  flip_in_header(file, "/", time);
  expect_refused([&] { analysis::read_run_meta(h5_.string()); }, "000001.h5", "frame time");

  const auto state = sim::io::read_restart(h5_);
  const fs::path restart = sim::io::restart_path(h5_);
  flip_in_header(restart, "/restart", state.scalars.at("solver.time"));
  expect_refused([&] { sim::io::read_restart(h5_); }, "disc.restart.h5", "restart clock");
}

// Frame files cut short or with random bytes changed: the reader refuses them or reads a valid set,
// never crashes (the fuzz corpus holds such copies too: fuzz/seeds/hdf5).
TEST_F(Checksums, TruncatedOrBitFlippedFrameFilesNeverCrashTheReader) {
  const auto frames = analysis::read_run_meta(h5_.string()).frames;
  const fs::path file = frames.back().file;
  const std::string bytes = testing_support::read_bytes(file);
  // A flip may land in bytes HDF5 does not use (padding, free space): such a file reads.
  auto attempt = [&](const std::string& content, const std::string& trace, bool must_fail) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << content;
    try {
      const auto p = analysis::read_particles(h5_.string());
      EXPECT_GT(p.size(), 0u) << trace;
      EXPECT_FALSE(must_fail) << trace << ": read without an error";
    } catch (const analysis::InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << trace << ": wrong exception type: " << e.what();
    }
  };
  for (std::size_t len = 0; len < bytes.size(); len += std::max<std::size_t>(1, bytes.size() / 61))
    attempt(bytes.substr(0, len), "truncated at " + std::to_string(len), true);
  std::mt19937 rng(18);
  std::uniform_int_distribution<std::size_t> where(0, bytes.size() - 1);
  for (int trial = 0; trial < 60; ++trial) {
    std::string damaged = bytes;
    const std::size_t at = where(rng);
    damaged[at] = static_cast<char>(damaged[at] ^ (1 << (trial % 8)));
    attempt(damaged, "bit flipped at " + std::to_string(at), false);
  }
  attempt(bytes, "restored", false);
}

namespace {

// A run file of format 1 (one file, frames as groups, no checksums), written as the writer before
// the frame-per-file layout wrote it.
void write_format1(const fs::path& path) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  auto attr = [](hid_t obj, const char* name, hid_t type, const void* v) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, v);
    H5Aclose(a);
    H5Sclose(space);
  };
  auto str = [&](hid_t obj, const char* name, const std::string& v) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, v.size());
    attr(obj, name, t, v.data());
    H5Tclose(t);
  };
  auto data = [](hid_t obj, const char* name, hid_t type, std::vector<hsize_t> dims, const void* v) {
    const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    const hid_t d = H5Dcreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(d);
    H5Sclose(space);
  };
  const std::int64_t version = 1, dim = 2;
  const double spacing = 1e-3, h = 1.3e-3, t = 2e-4;
  const std::uint64_t seed = 7;
  str(f, "format", "sphfrac-run");
  attr(f, "format_version", H5T_NATIVE_INT64, &version);
  attr(f, "dimension", H5T_NATIVE_INT64, &dim);
  attr(f, "spacing", H5T_NATIVE_DOUBLE, &spacing);
  attr(f, "smoothing_length", H5T_NATIVE_DOUBLE, &h);
  attr(f, "seed", H5T_NATIVE_UINT64, &seed);
  str(f, "version", "sphfrac 0.1.0 (old)");
  str(f, "scene_file", "old.toml");
  {
    const std::string scene = "spacing = 0.001\n";
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, scene.size());
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t d = H5Dcreate2(f, "/scene", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, scene.data());
    H5Dclose(d), H5Sclose(space), H5Tclose(type);
  }
  const hid_t frames = H5Gcreate2(f, "/frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t g = H5Gcreate2(f, "/frames/000000", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::int64_t step = 10;
  attr(g, "time", H5T_NATIVE_DOUBLE, &t);
  attr(g, "time_since_contact", H5T_NATIVE_DOUBLE, &t);
  attr(g, "step", H5T_NATIVE_INT64, &step);
  const std::vector<std::int64_t> id{0, 1, 2};
  const std::vector<double> x{0, 0, 0, 1e-3, 0, 0, 2e-3, 0, 0}, v{1, 0, 0, 1, 0, 0, 1, 0, 0}, m{1, 1, 1};
  data(g, "id", H5T_NATIVE_INT64, {3}, id.data());
  data(g, "position", H5T_NATIVE_DOUBLE, {3, 3}, x.data());
  data(g, "velocity", H5T_NATIVE_DOUBLE, {3, 3}, v.data());
  data(g, "mass", H5T_NATIVE_DOUBLE, {3}, m.data());
  const hid_t ts = H5Gcreate2(f, "/timeseries", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const std::vector<double> time{0, 1e-4, 2e-4}, ke{1, 1, 1};
  data(ts, "time", H5T_NATIVE_DOUBLE, {3}, time.data());
  data(ts, "kinetic_energy", H5T_NATIVE_DOUBLE, {3}, ke.data());
  H5Gclose(ts), H5Gclose(g), H5Gclose(frames), H5Fclose(f);
}

}  // namespace

TEST(FormatOne, StillReadsAndSaysOnceThatItCarriesNoChecksums) {
  const fs::path dir = fs::temp_directory_path() / ("sphfrac_format1_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path run = dir / "old.h5";
  write_format1(run);
  testing::internal::CaptureStderr();
  const auto p = analysis::read_particles(run.string());
  const auto meta = analysis::read_run_meta(run.string());
  const auto ts = analysis::read_timeseries(run.string());
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_EQ(p.size(), 3u);
  EXPECT_EQ(meta.format_version, 1);
  ASSERT_EQ(meta.frames.size(), 1u);
  EXPECT_EQ(meta.frames[0].group, "/frames/000000");
  EXPECT_EQ(ts.columns.at("time").size(), 3u);
  EXPECT_FALSE(analysis::read_run_end(run.string()).recorded);
  const auto first = said.find("carries no checksums");
  EXPECT_NE(first, std::string::npos) << said;
  EXPECT_EQ(said.find("carries no checksums", first + 1), std::string::npos)
      << "said more than once: " << said;
  fs::remove_all(dir);
}

// The committed fuzz corpus of truncated and bit-flipped copies of a real frame file: each is
// refused with an InputError or (the intact copy) read; none crashes the reader.
TEST(FuzzCorpus, DamagedFrameFilesAreRefusedCleanly) {
  const fs::path dir = fs::path(SPHFRAC_SOURCE_DIR) / "fuzz" / "seeds" / "hdf5";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string path = entry.path().string(), name = entry.path().filename().string();
    ++files;
    try {
      const auto p = analysis::read_particles(path);
      EXPECT_EQ(name, "frame.h5") << "a damaged copy read without an error";
      EXPECT_GT(p.size(), 0u);
    } catch (const analysis::InputError& e) {
      EXPECT_NE(name, "frame.h5") << e.what();
      if (name.find("flip") != std::string::npos) {  // metadata or data: the checksums catch every one
        EXPECT_NE(std::string(e.what()).find("checksum mismatch"), std::string::npos)
            << name << ": " << e.what();
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": wrong exception type: " << e.what();
    }
  }
  EXPECT_GE(files, 8);
}
