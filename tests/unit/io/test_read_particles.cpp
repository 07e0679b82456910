// read_particles on CSV and LAMMPS dumps, and every class of bad input (HDF5 included).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "analysis/io/read_particles.hpp"
#include "sim/io/run_writer.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace fs = std::filesystem;
using analysis::InputError;
using analysis::read_particles;
using analysis::ReadOptions;

namespace {

class ReadParticlesTest : public testing_support::TempDirTest {
 protected:
  ReadParticlesTest() : TempDirTest("sphfrac_read_particles_") {}

  // A valid two-frame sphfrac run.
  std::string write_run(const std::string& name, bool with_velocity = true) const {
    const fs::path p = dir_ / name;
    sim::io::RunInfo info;
    info.scene_toml = std::string(4000, '#');  // some bulk so truncation cuts real data
    info.spacing = 1e-3;
    sim::io::RunWriter w(p, info);
    for (int k = 0; k < 2; ++k) {
      sim::io::Frame f;
      f.time = f.time_since_contact = k;
      f.id.resize(200);
      std::vector<double> pos, vel, mass(200, 1.0);
      for (int i = 0; i < 200; ++i) {
        f.id[i] = i;
        pos.insert(pos.end(), {1.0 * i, 0.0, 0.0});
        vel.insert(vel.end(), {0.0, 1.0, 0.0});
      }
      f.fields = {{"position", 3, pos}, {"velocity", 3, vel}, {"mass", 1, mass}};
      if (!with_velocity) f.fields.erase(f.fields.begin() + 1);
      w.write_frame(f);
    }
    return p.string();
  }
};

using testing_support::expect_input_error;

const char* kDump =
    "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n-0.5 0.5\n"
    "ITEM: ATOMS id type x y z vx vy vz c_damage\n"
    "1 1 0.1 0.2 0 1 2 0 0.0\n"
    "2 2 0.3 0.4 0 3 4 0 0.0\n"
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n-0.5 0.5\n"
    "ITEM: ATOMS id type x y z vx vy vz c_damage\n"
    "5 1 0.15 0.25 0 1.5 2.5 0 0.5\n"
    "6 2 0.35 0.45 0 3.5 4.5 0 1\n"
    "7 2 0.55 0.65 0 5.5 6.5 0 0.25\n";

}  // namespace

TEST_F(ReadParticlesTest, CsvWithReorderedAndExtraColumns) {
  const std::string path = write("parts.csv",
                                 "# exported by some code\n"
                                 " Damage , MASS,vy, pressure ,vx,ID, y,x\n"
                                 "0.5, 2.0, -1, 1e5, 3, 10, 0.2, 0.1\n"
                                 "\n"
                                 "# a comment between rows\n"
                                 "0,1.5e-3,0,0,+4,11,0.4,0.3\r\n");
  const auto p = read_particles(path, {});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.dim, 2);
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{10, 11}));
  EXPECT_EQ(p.x[0], Eigen::Vector3d(0.1, 0.2, 0.0));
  EXPECT_EQ(p.v[0], Eigen::Vector3d(3.0, -1.0, 0.0));
  EXPECT_EQ(p.x[1], Eigen::Vector3d(0.3, 0.4, 0.0));
  EXPECT_EQ(p.v[1], Eigen::Vector3d(4.0, 0.0, 0.0));
  EXPECT_EQ(p.mass, (std::vector<double>{2.0, 1.5e-3}));
  EXPECT_EQ(p.damage, (std::vector<double>{0.5, 0.0}));
  EXPECT_TRUE(p.von_mises.empty());
  EXPECT_FALSE(p.spacing.has_value());
}

TEST_F(ReadParticlesTest, Csv3dWithoutIdsOrDamage) {
  const std::string path = write("p3.txt", "x,y,z,vx,vy,vz,mass\n0,0,1,0,0,-1,1\n1,0,2,0,0,-1,1\n");
  EXPECT_EQ(analysis::detect_format(path), analysis::InputFormat::kCsv);  // by content
  const auto p = read_particles(path);
  EXPECT_EQ(p.dim, 3);
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{0, 1}));
  EXPECT_EQ(p.damage, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(p.x[1].z(), 2.0);
  EXPECT_EQ(p.v[1].z(), -1.0);
}

TEST_F(ReadParticlesTest, LammpsDumpReadsTheLastSnapshot) {
  const std::string path = write("impact.txt", kDump);  // detected by content, not extension
  EXPECT_EQ(analysis::detect_format(path), analysis::InputFormat::kLammpsDump);
  ReadOptions opt;
  opt.type_mass = {{1, 2.0}, {2, 3.0}};
  const auto p = read_particles(path, opt);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.dim, 2);  // all z equal
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{5, 6, 7}));
  EXPECT_EQ(p.mass, (std::vector<double>{2.0, 3.0, 3.0}));
  EXPECT_EQ(p.damage, (std::vector<double>{0.5, 1.0, 0.25}));
  EXPECT_EQ(p.x[2], Eigen::Vector3d(0.55, 0.65, 0.0));
  EXPECT_EQ(p.v[1], Eigen::Vector3d(3.5, 4.5, 0.0));

  opt.frame = 0;
  const auto first = read_particles(path, opt);
  EXPECT_EQ(first.id, (std::vector<std::int64_t>{1, 2}));
  opt.frame = -2;
  EXPECT_EQ(read_particles(path, opt).id, first.id);
  opt.frame = 2;
  expect_input_error(path, "out of range", opt);
}

TEST_F(ReadParticlesTest, OneMassForEveryParticleWhenTheFileHasNoMassColumn) {
  ReadOptions opt;
  opt.mass = 2.5;
  const auto p = read_particles(write("nomass.dump", kDump), opt);
  EXPECT_EQ(p.mass, (std::vector<double>{2.5, 2.5, 2.5}));
  const auto c = read_particles(write("nomass.csv", "x,y,vx,vy\n0,0,0,0\n1,1,0,0\n"), opt);
  EXPECT_EQ(c.mass, (std::vector<double>{2.5, 2.5}));
  // The errors name the command's options, not the library's fields.
  expect_input_error(write("nomass2.dump", kDump),
                     "give --mass VALUE (kg, every atom), --type-mass TYPE=VALUE");
  expect_input_error(write("nomass2.csv", "x,y,vx,vy\n0,0,0,0\n"), "give --mass VALUE");
  ReadOptions one;
  one.type_mass = {{1, 2.0}};
  expect_input_error(write("type2.dump", kDump),
                     "atom type 2 has no mass: the file has no mass column; give --type-mass 2=VALUE", one);
}

TEST_F(ReadParticlesTest, LammpsMassColumnTimeItemAndDamageColumn) {
  const std::string path = write("t.lammpstrj",
                                 "ITEM: TIME\n0.25\nITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\n"
                                 "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                                 "ITEM: ATOMS id xu yu zu vx vy vz mass d_dmg\n"
                                 "1 0 0 0 0 0 0 0.5 0.1\n2 1 1 1 0 0 1 0.5 0.2\n"
                                 "ITEM: TIME\n0.5\nITEM: TIMESTEP\n20\nITEM: NUMBER OF ATOMS\n2\n"
                                 "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                                 "ITEM: ATOMS id xu yu zu vx vy vz mass d_dmg\n"
                                 "1 0 0 0 0 0 0 0.5 0.3\n2 1 1 1 0 0 1 0.5 0.4\n");
  ReadOptions opt;
  opt.damage_column = "d_dmg";
  opt.time = 0.3;
  const auto p = read_particles(path, opt);
  EXPECT_EQ(p.dim, 3);
  EXPECT_EQ(p.time, 0.25);
  EXPECT_EQ(p.damage, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(p.mass, (std::vector<double>{0.5, 0.5}));
  opt.damage_column = "nope";
  expect_input_error(path, "damage column 'nope'", opt);
}

// LAMMPS atom_style peri writes the density as "mass": the mass then comes from a named column.
TEST_F(ReadParticlesTest, MassColumnNamedByOption) {
  const std::string dump = write("peri.lammpstrj",
                                 "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\n"
                                 "ITEM: BOX BOUNDS ss ss ff\n0 1\n0 1\n-0.5 0.5\n"
                                 "ITEM: ATOMS id type x y z vx vy vz mass v_mass2d c_damage\n"
                                 "1 1 0 0 0 1 0 0 2300 0.0092 0.25\n2 1 1 0 0 2 0 0 2300 0.0093 1\n");
  ReadOptions opt;
  EXPECT_EQ(read_particles(dump, opt).mass, (std::vector<double>{2300.0, 2300.0}));
  opt.mass_column = "V_MASS2D";  // case-insensitive, like every column name
  const auto p = read_particles(dump, opt);
  EXPECT_EQ(p.dim, 2);
  EXPECT_EQ(p.mass, (std::vector<double>{0.0092, 0.0093}));
  EXPECT_EQ(p.damage, (std::vector<double>{0.25, 1.0}));
  opt.mass_column = "v_nope";
  expect_input_error(dump, "mass column 'v_nope'", opt);

  const std::string csv = write("m.csv", "x,y,vx,vy,m_kg\n0,0,0,0,0.5\n1,0,0,0,0.25\n");
  expect_input_error(csv, "missing required column 'mass'");
  opt.mass_column = "m_kg";
  EXPECT_EQ(read_particles(csv, opt).mass, (std::vector<double>{0.5, 0.25}));
}

TEST_F(ReadParticlesTest, BadHdf5IsRejected) {
  const std::string truncated = write_run("truncated.h5");
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  expect_input_error(truncated, "truncated");

  const std::string foreign = (dir_ / "foreign.h5").string();
  {
    const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t g = H5Gcreate2(f, "/data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(g);
    H5Fclose(f);
  }
  expect_input_error(foreign, "not a sphfrac run file");
  EXPECT_THROW(analysis::read_timeseries(foreign), InputError);

  expect_input_error(write("fake.h5", "this is no hdf5\n"), "cannot open as HDF5");
  expect_input_error(write_run("novel.h5", false), "novel.frames/000001.h5:/velocity: missing dataset");
  ReadOptions opt;
  opt.frame = 5;
  expect_input_error(write_run("ok.h5"), "out of range", opt);
}

TEST_F(ReadParticlesTest, BadCsvIsRejected) {
  expect_input_error(write("nomass.csv", "x,y,vx,vy,damage\n0,0,0,0,0\n"), "missing required column 'mass'");
  expect_input_error(write("nan.csv", "x,y,vx,vy,mass\n0,0,0,0,1\n0,nan,0,0,1\n"), "line 3: position");
  expect_input_error(write("inf.csv", "x,y,vx,vy,mass\n0,0,inf,0,1\n"), "velocity");
  expect_input_error(write("text.csv", "x,y,vx,vy,mass\n0,0,0,abc,1\n"), "'abc' is not a number");
  expect_input_error(write("dup.csv", "id,x,y,vx,vy,mass\n4,0,0,0,0,1\n5,1,0,0,0,1\n4,2,0,0,0,1\n"),
                     "line 4: duplicate id 4 (also at line 2)");
  expect_input_error(write("neg.csv", "x,y,vx,vy,mass\n0,0,0,0,-1\n"), "mass -1 is not positive");
  expect_input_error(write("dmg.csv", "x,y,vx,vy,mass,damage\n0,0,0,0,1,1.5\n"),
                     "damage 1.5 is outside [0, 1]");
  expect_input_error(write("short.csv", "x,y,vx,vy,mass\n0,0,0,0,1\n1,1,0\n"),
                     "line 3: expected 5 fields, found 3");
  expect_input_error(write("header_only.csv", "x,y,vx,vy,mass\n"), "empty particle set");
  expect_input_error(write("empty.csv", ""), "empty file");
  expect_input_error(write("comments.csv", "# nothing here\n"), "no header row");
  expect_input_error((dir_ / "missing.csv").string(), "No such file");
}

TEST_F(ReadParticlesTest, BadLammpsDumpIsRejected) {
  const std::string dump(kDump);
  expect_input_error(write("nomass.dump", dump), "missing required column 'mass'");  // no type_mass given
  ReadOptions opt;
  opt.type_mass = {{1, 2.0}};
  expect_input_error(write("type.dump", dump), "atom type 2 has no mass", opt);
  opt.type_mass[2] = 3.0;
  expect_input_error(write("cut.dump", dump.substr(0, dump.size() - 20)), "line 23: expected 9 values", opt);
  expect_input_error(write("cut2.dump", dump.substr(0, dump.rfind("7 2"))),
                     "truncated file: 2 of 3 atom lines", opt);
  expect_input_error(write("cut3.dump", dump.substr(0, dump.rfind("ITEM: ATOMS"))), "no ITEM: ATOMS", opt);
  expect_input_error(write("cut4.dump", dump.substr(0, dump.rfind("ITEM: BOX") + 30)), "truncated file", opt);
  std::string nan_dump = dump;
  nan_dump.replace(nan_dump.rfind("5.5 6.5"), 3, "nan");
  expect_input_error(write("nan.dump", nan_dump), "line 23: velocity", opt);
  expect_input_error(write("junk.dump", "ITEM: TIMESTEP\n0\nhello\n"), "line 3: expected an ITEM: line", opt);
  opt.time = 1.0;  // no ITEM: TIME in this dump
  expect_input_error(write("notime.dump", dump), "select one by frame index", opt);
}
