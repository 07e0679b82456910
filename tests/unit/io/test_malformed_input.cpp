// Malformed snapshots in every format: each is an InputError naming the file and the reason, never
// a crash, another exception or a silently accepted value. Cases: NaN/inf, absurd magnitudes and
// sizes, wrong types and shapes, duplicate ids, empty sets, truncation at every length.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "analysis/io/read_particles.hpp"
#include "sim/io/run_writer.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/run_files.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;
using analysis::InputError;
using analysis::read_particles;
using analysis::ReadOptions;

namespace {

class MalformedInput : public testing_support::TempDirTest {
 protected:
  MalformedInput() : TempDirTest("sphfrac_malformed_") {}

  // A valid sphfrac run with `frames` frames of `n` particles (ids 0..n-1).
  std::string write_run(const std::string& name, int frames = 2, int n = 50) const {
    const fs::path p = dir_ / name;
    sim::io::RunInfo info;
    info.scene_toml = "spacing = 0.001\n";
    info.spacing = 1e-3;
    info.smoothing_length = 1.5e-3;
    sim::io::RunWriter w(p, info);
    for (int k = 0; k < frames; ++k) {
      sim::io::Frame f;
      f.time = f.time_since_contact = k;
      f.id.resize(n);
      std::vector<double> pos, vel, mass(n, 1.0), damage(n, 0.5);
      for (int i = 0; i < n; ++i) {
        f.id[i] = i;
        pos.insert(pos.end(), {1e-3 * i, 0.0, 0.0});
        vel.insert(vel.end(), {0.0, 1.0, 0.0});
      }
      f.fields = {{"position", 3, pos}, {"velocity", 3, vel}, {"mass", 1, mass}, {"damage", 1, damage}};
      w.write_frame(f);
    }
    return p.string();
  }
};

using testing_support::expect_input_error;

// Reading either succeeds with a valid set or throws InputError; anything else fails the test.
void expect_valid_or_input_error(const std::string& path, const ReadOptions& opt, const std::string& trace) {
  try {
    const auto p = read_particles(path, opt);
    ASSERT_GT(p.size(), 0u) << trace;
    EXPECT_EQ(p.id.size(), p.size()) << trace;
    EXPECT_EQ(p.mass.size(), p.size()) << trace;
    EXPECT_EQ(p.damage.size(), p.size()) << trace;
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << trace << ": wrong exception type: " << e.what();
  }
}

// --- HDF5 surgery on a valid run file -----------------------------------------------------------

// Opens the file of a run that holds `logical` ("/frames/000001/mass": RUN.frames/000001.h5),
// and `name` becomes the path inside it ("/mass").
struct H5File {
  hid_t id;
  H5File(const std::string& run, std::string& name) {
    auto [file, inside] = testing_support::locate(run, name);
    name = inside;
    id = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  }
  ~H5File() { H5Fclose(id); }
};

void overwrite_doubles(const std::string& path, std::string ds, const std::vector<double>& values) {
  H5File f(path, ds);
  const hid_t d = H5Dopen2(f.id, ds.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0) << ds;
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  H5Dclose(d);
}

void overwrite_ids(const std::string& path, std::string ds, const std::vector<std::int64_t>& values) {
  H5File f(path, ds);
  const hid_t d = H5Dopen2(f.id, ds.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0) << ds;
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  H5Dclose(d);
}

void set_double_attr(const std::string& path, std::string obj, const char* name, double v) {
  H5File f(path, obj);
  const hid_t o = H5Oopen(f.id, obj.c_str(), H5P_DEFAULT);
  ASSERT_GE(o, 0) << obj;
  const hid_t a = H5Aopen(o, name, H5P_DEFAULT);
  ASSERT_GE(a, 0) << name;
  ASSERT_GE(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), 0);
  H5Aclose(a);
  H5Oclose(o);
}

// Replaces dataset `ds` by one of `type` with `dims` (data left unwritten), optionally chunked
// and deflated.
void replace_dataset(const std::string& path, std::string ds, hid_t type, std::vector<hsize_t> dims,
                     bool deflate = false) {
  H5File f(path, ds);
  H5Ldelete(f.id, ds.c_str(), H5P_DEFAULT);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (deflate) {
    std::vector<hsize_t> chunk(dims.size(), 1);
    chunk[0] = 1024;
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(dcpl, 6);
  }
  const hid_t d = H5Dcreate2(f.id, ds.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  ASSERT_GE(d, 0) << ds;
  H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
}

}  // namespace

TEST_F(MalformedInput, Hdf5NonFiniteValues) {
  const std::string run = write_run("nan_pos.h5");
  std::vector<double> pos(150, 0.0);
  for (int i = 0; i < 50; ++i) pos[3 * i] = i;
  pos[3 * 7 + 1] = std::numeric_limits<double>::quiet_NaN();
  overwrite_doubles(run, "/frames/000001/position", pos);
  expect_input_error(run, "nan_pos.frames/000001.h5 row 7: position (7, nan, 0) is not finite");

  const std::string vel = write_run("inf_vel.h5");
  std::vector<double> v(150, 0.0);
  v[3 * 3] = -std::numeric_limits<double>::infinity();
  overwrite_doubles(vel, "/frames/000001/velocity", v);
  expect_input_error(vel, "row 3: velocity (-inf, 0, 0) is not finite");

  const std::string mass = write_run("nan_mass.h5");
  std::vector<double> m(50, 1.0);
  m[0] = std::numeric_limits<double>::quiet_NaN();
  overwrite_doubles(mass, "/frames/000001/mass", m);
  expect_input_error(mass, "row 0: mass nan is not finite");

  const std::string dmg = write_run("nan_damage.h5");
  std::vector<double> d(50, 0.0);
  d[49] = std::numeric_limits<double>::quiet_NaN();
  overwrite_doubles(dmg, "/frames/000001/damage", d);
  expect_input_error(dmg, "row 49: damage nan is outside [0, 1]");

  const std::string t = write_run("nan_time.h5");
  set_double_attr(t, "/frames/000000", "time_since_contact", std::numeric_limits<double>::quiet_NaN());
  // Found when that frame is read (by index only the chosen frame file is opened), or listed.
  ReadOptions first;
  first.frame = 0;
  expect_input_error(t, "nan_time.frames/000000.h5:/@time_since_contact: nan is not finite", first);
  EXPECT_THROW(analysis::read_run_meta(t), InputError);

  const std::string sp = write_run("inf_spacing.h5");
  set_double_attr(sp, "/", "spacing", std::numeric_limits<double>::infinity());
  expect_input_error(sp, "/@spacing: inf is not finite");
  const std::string neg = write_run("neg_h.h5");
  set_double_attr(neg, "/", "smoothing_length", -1.0);
  expect_input_error(neg, "/@smoothing_length: -1 is negative");
}

TEST_F(MalformedInput, Hdf5AbsurdMagnitudesAndSizes) {
  const std::string big = write_run("big_pos.h5");
  std::vector<double> pos(150, 0.0);
  for (int i = 0; i < 50; ++i) pos[3 * i] = i;
  pos[3 * 2] = 1e300;
  overwrite_doubles(big, "/frames/000001/position", pos);
  expect_input_error(big, "row 2: position (1e+300, 0, 0) is implausibly large");

  const std::string heavy = write_run("big_mass.h5");
  std::vector<double> m(50, 1.0);
  m[5] = 1e200;
  overwrite_doubles(heavy, "/frames/000001/mass", m);
  expect_input_error(heavy, "row 5: mass 1e+200 is implausibly large");

  // A shape claiming far more data than the file holds must fail before any allocation.
  const std::string huge = write_run("huge.h5");
  replace_dataset(huge, "/frames/000001/id", H5T_STD_I64LE, {hsize_t(1) << 40});
  expect_input_error(huge, "huge.frames/000001.h5:/id: shape 1099511627776 x 1 does not fit in the file");
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {  // compressed: beyond any real compression ratio
    const std::string packed = write_run("huge_deflate.h5");
    replace_dataset(packed, "/frames/000001/id", H5T_STD_I64LE, {hsize_t(1) << 36}, true);
    expect_input_error(packed, "does not fit in the file");
  }
}

TEST_F(MalformedInput, Hdf5WrongTypesShapesAndIds) {
  const std::string dup = write_run("dup.h5");
  std::vector<std::int64_t> ids(50);
  for (int i = 0; i < 50; ++i) ids[i] = i;
  ids[30] = 4;
  overwrite_ids(dup, "/frames/000001/id", ids);
  expect_input_error(dup, "dup.frames/000001.h5 row 30: duplicate id 4 (also at dup.frames/000001.h5 row 4)");

  const std::string shape = write_run("shape.h5");
  replace_dataset(shape, "/frames/000001/mass", H5T_IEEE_F64LE, {49});
  expect_input_error(shape, "shape.frames/000001.h5:/mass: shape 49 (expected 50 x 1)");

  const std::string pos2 = write_run("pos2.h5");
  replace_dataset(pos2, "/frames/000001/position", H5T_IEEE_F64LE, {50, 2});
  expect_input_error(pos2, "pos2.frames/000001.h5:/position: shape 50 x 2 (expected 50 x 3)");

  const std::string rank3 = write_run("rank3.h5");
  replace_dataset(rank3, "/frames/000001/position", H5T_IEEE_F64LE, {50, 3, 1});
  expect_input_error(rank3, "rank 3 (expected 1 or 2)");

  const std::string str = write_run("strmass.h5");
  const hid_t s8 = H5Tcopy(H5T_C_S1);
  H5Tset_size(s8, 8);
  replace_dataset(str, "/frames/000001/mass", s8, {50});
  H5Tclose(s8);
  expect_input_error(str, "strmass.frames/000001.h5:/mass: not numeric");

  const std::string fid = write_run("floatid.h5");
  replace_dataset(fid, "/frames/000001/id", H5T_IEEE_F64LE, {50});
  expect_input_error(fid, "floatid.frames/000001.h5:/id: not numeric");

  const std::string nomass = write_run("nomass.h5");
  {
    std::string ds = "/frames/000001/mass";
    H5File f(nomass, ds);
    H5Ldelete(f.id, ds.c_str(), H5P_DEFAULT);
  }
  expect_input_error(nomass, "nomass.frames/000001.h5:/mass: missing dataset");
}

TEST_F(MalformedInput, Hdf5EmptySets) {
  expect_input_error(write_run("noframes.h5", 0), "no snapshots in file");
  expect_input_error(write_run("noparticles.h5", 1, 0), "empty particle set");
  EXPECT_THROW(analysis::read_run_meta(write("empty.h5", "")), InputError);
}

// Truncating a run file anywhere gives an InputError or (past the last frame's data) a valid read.
TEST_F(MalformedInput, Hdf5TruncatedAtManyLengths) {
  const std::string run = write_run("whole.h5");
  std::ifstream in(run, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t len = 0; len < bytes.size(); len += std::max<std::size_t>(1, bytes.size() / 97)) {
    const std::string cut = write("cut.h5", bytes.substr(0, len));
    expect_valid_or_input_error(cut, {}, "truncated at " + std::to_string(len));
    EXPECT_THROW(analysis::read_run_meta(cut).frames.at(1), std::exception);
  }
}

TEST_F(MalformedInput, CsvNonFiniteAndAbsurdValues) {
  expect_input_error(write("infmass.csv", "x,y,vx,vy,mass\n0,0,0,0,inf\n"), "line 2: mass inf is not finite");
  expect_input_error(write("nandmg.csv", "x,y,vx,vy,mass,damage\n0,0,0,0,1,nan\n"),
                     "line 2: damage nan is outside [0, 1]");
  expect_input_error(write("nanvm.csv", "x,y,vx,vy,mass,von_mises\n0,0,0,0,1,-nan\n"),
                     "line 2: von_mises -nan is not finite");
  expect_input_error(write("nanz.csv", "x,y,z,vx,vy,vz,mass\n0,0,0,0,0,0,1\n0,0,NaN,0,0,0,1\n"),
                     "line 3: position");
  expect_input_error(write("far.csv", "x,y,vx,vy,mass\n0,0,0,0,1\n1e120,0,0,0,1\n"),
                     "line 3: position (1e+120, 0, 0) is implausibly large");
  expect_input_error(write("fast.csv", "x,y,vx,vy,mass\n0,0,0,-1e200,1\n"),
                     "velocity (0, -1e+200, 0) is implausibly");
  expect_input_error(write("overflow.csv", "x,y,vx,vy,mass\n0,0,0,0,1e400\n"), "'1e400' is not a number");
  expect_input_error(write("zero.csv", "x,y,vx,vy,mass\n0,0,0,0,0\n"), "mass 0 is not positive");
}

TEST_F(MalformedInput, CsvWrongTypesAndStructure) {
  expect_input_error(write("idfloat.csv", "id,x,y,vx,vy,mass\n1.5,0,0,0,0,1\n"),
                     "column 'id': '1.5' is not an integer");
  expect_input_error(write("idhuge.csv", "id,x,y,vx,vy,mass\n99999999999999999999,0,0,0,0,1\n"),
                     "is not an integer");
  expect_input_error(write("empty_field.csv", "x,y,vx,vy,mass\n0,,0,0,1\n"),
                     "column 'y': '' is not a number");
  expect_input_error(write("twocols.csv", "x,y,vx,vy,mass,X\n0,0,0,0,1,0\n"), "column 'x' appears twice");
  expect_input_error(write("novz.csv", "x,y,z,vx,vy,mass\n0,0,0,0,0,1\n"), "missing required column 'vz'");
  expect_input_error(write("long.csv", "x,y,vx,vy,mass\n0,0,0,0,1,7\n"),
                     "line 2: expected 5 fields, found 6");
  const char binary[] = "x,y,vx,vy,mass\n0,0,\0\x01,0,1\n";
  expect_input_error(write("binary.csv", std::string(binary, sizeof binary - 1)),
                     "column 'vx': '\\x00\\x01' is not a number");
  expect_input_error(write("dup_ids.csv", "id,x,y,vx,vy,mass\n-3,0,0,0,0,1\n-3,1,0,0,0,1\n"),
                     "line 3: duplicate id -3 (also at line 2)");
  expect_input_error(write("blank.csv", "\n\n  \n"), "no header row");
  expect_input_error(write("noext", "hello world\n"), "unknown format");
  expect_input_error(dir_.string(), "is a directory");
}

TEST_F(MalformedInput, CsvWithByteOrderMarkReads) {  // as spreadsheets export it
  const auto p = read_particles(write("bom.csv", "\xEF\xBB\xBFx,y,vx,vy,mass\n0,0,0,0,1\n"));
  EXPECT_EQ(p.size(), 1u);
}

TEST_F(MalformedInput, LammpsNonFiniteAbsurdAndWrongTypes) {
  const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n";
  const std::string box = "ITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n";
  const std::string cols = "ITEM: ATOMS id type x y z vx vy vz mass\n";
  auto dump = [&](const std::string& n, const std::string& atoms) {
    return head + n + "\n" + box + cols + atoms;
  };
  expect_input_error(write("t.dump", "ITEM: TIME\nnan\n" + dump("1", "1 1 0 0 0 0 0 0 1\n")),
                     "line 2: ITEM: TIME value is not a finite number");
  expect_input_error(write("inf.dump", dump("1", "1 1 0 0 0 inf 0 0 1\n")), "line 10: velocity (inf, 0, 0)");
  expect_input_error(write("big.dump", dump("1", "1 1 1e150 0 0 0 0 0 1\n")),
                     "line 10: position (1e+150, 0, 0) is implausibly large");
  expect_input_error(write("word.dump", dump("1", "1 1 0 zero 0 0 0 0 1\n")),
                     "column 'y': 'zero' is not a number");
  expect_input_error(write("dup.dump", dump("2", "7 1 0 0 0 0 0 0 1\n7 1 1 0 0 0 0 0 1\n")),
                     "line 11: duplicate id 7 (also at line 10)");
  expect_input_error(write("none.dump", dump("0", "")), "empty particle set");
  expect_input_error(write("neg.dump", dump("-5", "")), "bad NUMBER OF ATOMS");
  expect_input_error(write("absurd.dump", dump("1000000000000000000", "1 1 0 0 0 0 0 0 1\n")),
                     "truncated file: 1 of 1000000000000000000 atom lines");
  expect_input_error(write("ts.dump", "ITEM: TIMESTEP\nzero\n"),
                     "line 2: ITEM: TIMESTEP value is not an integer");
  expect_input_error(write("order.dump", "ITEM: NUMBER OF ATOMS\n1\n"), "before ITEM: TIMESTEP");
  expect_input_error(write("noval.dump", "ITEM: TIMESTEP\n"),
                     "truncated file: no value after ITEM: TIMESTEP");
  expect_input_error(write("item.dump", "ITEM: TIMESTEP\n0\nITEM: BONDS\n"), "unknown item 'ITEM: BONDS'");
  // An atom type beyond int must not wrap onto a defined type.
  ReadOptions opt;
  opt.type_mass = {{1, 2.0}};
  const std::string typed = head + "1\n" + box + "ITEM: ATOMS id type x y vx vy\n1 4294967297 0 0 0 0\n";
  expect_input_error(write("wrap.dump", typed), "atom type 4294967297 has no mass", opt);
}

// Every prefix of a CSV table and a LAMMPS dump reads or is an InputError.
TEST_F(MalformedInput, TextFormatsTruncatedAtEveryLength) {
  const std::string csv = "id,x,y,vx,vy,mass,damage\n1,0.1,0.2,3,4,1.5,0.25\n2,0.3,0.4,5,6,2.5,1\n";
  const std::string dump =
      "ITEM: TIME\n0.5\nITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 "
      "1\n"
      "ITEM: ATOMS id x y z vx vy vz mass\n1 0 0 0 0 0 0 0.5\n2 1 1 1 0 0 1 0.5\n";
  for (std::size_t len = 0; len <= csv.size(); ++len)
    expect_valid_or_input_error(write("cut.csv", csv.substr(0, len)), {},
                                "csv prefix " + std::to_string(len));
  for (std::size_t len = 0; len <= dump.size(); ++len)
    expect_valid_or_input_error(write("cut.dump", dump.substr(0, len)), {},
                                "dump prefix " + std::to_string(len));
}

// Random byte edits of valid text inputs (a fixed seed: the same cases every run). The fuzz
// targets (fuzz/, scripts/fuzz.sh) explore far more; this keeps the property in the default suite.
TEST_F(MalformedInput, TextFormatsWithRandomByteEdits) {
  const std::vector<std::pair<std::string, std::string>> seeds = {
      {"m.csv",
       "id,x,y,z,vx,vy,vz,mass,damage,von_mises\n1,0.1,0.2,0,3,4,0,1.5,0.25,1e6\n2,0.3,0.4,1,5,6,0,2.5,1,"
       "0\n"},
      {"m.dump",
       "ITEM: TIME\n0.5\nITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 "
       "1\n0 1\n"
       "ITEM: ATOMS id type x y z vx vy vz c_damage\n1 1 0 0 0 0 0 0 0\n2 2 1 1 1 0 0 1 0.5\n"}};
  const char alphabet[] = "0123456789.,-+eEnaifITEM: \n\t#\"\xEF";
  std::mt19937 rng(20261215);
  ReadOptions opt;
  opt.type_mass = {{1, 1.0}, {2, 2.0}};
  for (const auto& [name, text] : seeds) {
    for (int trial = 0; trial < 400; ++trial) {
      std::string t = text;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !t.empty(); ++e) {
        const std::size_t at = rng() % t.size();
        switch (rng() % 3) {
          case 0:
            t[at] = alphabet[rng() % (sizeof alphabet - 1)];
            break;
          case 1:
            t.erase(at, 1 + rng() % 8);
            break;
          default:
            t.insert(at, 1, alphabet[rng() % (sizeof alphabet - 1)]);
        }
      }
      expect_valid_or_input_error(write(name, t), opt, name + " trial " + std::to_string(trial) + ": " + t);
    }
  }
}
