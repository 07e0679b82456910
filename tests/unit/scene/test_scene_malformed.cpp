// Malformed scene files: NaN/inf, absurd sizes, wrong types, duplicates, empty sets, truncation at
// every length and random byte edits. Each is a SceneError naming file and key, never a crash or
// another exception. (Single-key checks live in test_scene_toml.cpp.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "sim/scene/scene_toml.hpp"
#include "tests/support/scene_error.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace {

const std::string kFile = "cases/test/bad.toml";

std::string out_dir() { return ::testing::TempDir() + "sphfrac-scene-malformed"; }

// Required keys only, [output] first so that every prefix names a temporary output directory.
std::string scene() {
  return "spacing = 0.01\nterms = [\"continuity\", \"elasticity\"]\n[output]\ndir = '" + out_dir() +
         "'\n[materials.glass]\ndensity = 2500\nbulk_modulus = 40e9\nshear_modulus = 30e9\n"
         "[[bodies]]\nmaterial = \"glass\"\nshape = \"disc\"\nradius = 0.05\n[time]\nend = 1e-3\n";
}

using testing_support::edit;
void expect_error(const std::string& text, const std::string& key, const std::string& reason,
                  const std::vector<std::string>& overrides = {}) {
  testing_support::expect_scene_error(text, kFile, key, reason, overrides);
}

// Parsing succeeds or throws SceneError; anything else fails the test.
void expect_valid_or_scene_error(const std::string& text, const std::string& trace) {
  try {
    sim::parse_scene(text, kFile);
  } catch (const sim::SceneError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << trace << ": wrong exception type: " << e.what();
  }
}

// Edits may turn output.dir into a relative path, which parsing creates: run them in a scratch
// working directory so no stray folders land wherever the tests were started.
class SceneMalformedEdits : public testing_support::TempDirTest {
 protected:
  SceneMalformedEdits() : TempDirTest("sphfrac_scene_edits_") {}
  void SetUp() override {
    TempDirTest::SetUp();
    started_in_ = std::filesystem::current_path();
    std::filesystem::current_path(dir_);
  }
  void TearDown() override {
    std::filesystem::current_path(started_in_);
    TempDirTest::TearDown();
  }

 private:
  std::filesystem::path started_in_;
};

}  // namespace

TEST(SceneMalformed, TheBaseSceneIsValid) { EXPECT_NO_THROW(sim::parse_scene(scene(), kFile)); }

TEST(SceneMalformed, NanAndInfinity) {
  const std::string t = scene();
  expect_error(edit(t, "spacing = 0.01", "spacing = nan"), "spacing", "must be a finite number");
  expect_error(edit(t, "end = 1e-3", "end = inf"), "time.end", "must be a finite number");
  expect_error(edit(t, "density = 2500", "density = -inf"), "materials.glass.density",
               "must be a finite number");
  expect_error(edit(t, "radius = 0.05", "radius = 0.05\ncenter = [0.0, nan]"), "bodies.0.center",
               "must be a finite number");
  expect_error(t, "bodies.0.velocity", "must be a finite number", {"bodies.0.velocity=[inf, 0]"});
  expect_error(t, "seed", "expected an integer", {"seed=nan"});
  expect_error(t, "target_count", "expected an integer", {"target_count=inf"});
  expect_error(t, "output.times", "must be a finite number", {"output.times=[0, nan]"});
  expect_error(t, "time.cfl", "must be a finite number", {"time.cfl=+nan"});
}

TEST(SceneMalformed, AbsurdSizes) {
  const std::string t = scene();
  expect_error(t, "bodies.0", "would hold about 7.85e+13 particles", {"spacing=1e-8"});
  expect_error(t, "target_count", "must lie in [1, 2e+08]", {"target_count=1e12"});
  expect_error(t, "output.every", "gives 1e+12 frames up to time.end", {"output.every=1e-15"});
  expect_error(t, "smoothing_factor", "must be <= 10", {"smoothing_factor=1e6"});
  expect_error(t, "bodies.0", "would hold about inf particles", {"bodies.0.radius=1e300"});
  // Many bodies each under the per-body limit, together over it.
  std::string many = t;
  for (int i = 0; i < 3; ++i)
    many += "[[bodies]]\nmaterial = \"glass\"\nshape = \"disc\"\nradius = 0.6\ncenter = [" +
            std::to_string(2 * i + 1) + ", 0]\n";
  expect_error(many, "bodies.2", "bodies 0-2 would hold about 2.27e+08 particles", {"spacing=1e-4"});
  std::string polygon = "[";
  for (int i = 0; i < 20001; ++i) polygon += i ? ",[0,0]" : "[0,0]";
  expect_error(edit(t, "shape = \"disc\"\nradius = 0.05", "shape = \"polygon\"\nvertices = " + polygon + "]"),
               "bodies.0.vertices", "20001 vertices is more than the 10000");
  expect_error(t, "output.timeseries_every", "must be an integer >= 1",
               {"output.timeseries_every=100000000000"});
}

TEST(SceneMalformed, WrongTypes) {
  const std::string t = scene();
  expect_error(t, "bodies", "expected an array, got integer", {"bodies=5"});
  expect_error(t, "materials", "expected a table, got string", {"materials=glass"});
  expect_error(t, "materials.glass", "expected a table, got integer", {"materials.glass=3"});
  expect_error(t, "terms", "expected an array, got string", {"terms=elasticity"});
  expect_error(t, "terms", "expected an array of strings, found integer", {"terms=[1]"});
  expect_error(t, "time", "expected a table, got float", {"time=1.0"});
  expect_error(t, "output.times", "expected a number, got string", {"output.times=[\"a\"]"});
  expect_error(t, "domain.periodic", "expected booleans, found integer", {"domain.periodic=[1, 0]"});
  expect_error(t, "bodies.0.clamp.0", "expected a table {min, max}", {"bodies.0.clamp=[1]"});
  expect_error(
      edit(t, "shape = \"disc\"\nradius = 0.05", "shape = \"polygon\"\nvertices = [[0,0],[1],[0,1]]"),
      "bodies.0.vertices", "each vertex must be [x, y]; found [ 1 ]");
  expect_error(t, "bodies.0.center", "expected an array of 2 numbers", {"bodies.0.center=1979-05-27"});
  expect_error(t, "output.dir", "expected a string, got array", {"output.dir=[1]"});
  expect_error(t, "dimension", "expected an integer, got boolean", {"dimension=true"});
  expect_error(t, "bodies.0", "expected a table [[bodies]]", {"bodies=[1, 2]"});
}

TEST(SceneMalformed, DuplicatesAndEmptySets) {
  const std::string t = scene();
  expect_error(edit(t, "density = 2500", "density = 2500\ndensity = 2600"), "line 7, column 11",
               "TOML syntax error");
  expect_error(t + "[materials.glass]\ndensity = 1\n", "line 15, column 1", "TOML syntax error");
  expect_error(t + "[[bodies]]\nmaterial = \"glass\"\nshape = \"disc\"\nradius = 0.05\ncenter = [1, 0]\n",
               "bodies.1.name", "body name used twice", {"bodies.0.name=rock", "bodies.1.name=rock"});
  expect_error(t, "bodies", "empty bodies list", {"bodies=[]"});
  expect_error(t, "materials", "no materials defined", {"materials={}"});
  expect_error(edit(t, "shape = \"disc\"\nradius = 0.05", "shape = \"polygon\"\nvertices = []"),
               "bodies.0.vertices", "at least 3 vertices, got 0");
  expect_error("", "spacing", "missing required key");
  expect_error("\n# only a comment\n", "spacing", "missing required key");
  expect_error(t, "terms", "listed twice", {"terms=[\"elasticity\",\"elasticity\"]"});
}

TEST(SceneMalformed, BinaryAndInvalidUtf8) {
  expect_error(std::string("spacing = 0.01\n\0\x01\x02", 18), "line 2, column 1", "TOML syntax error");
  expect_error(edit(scene(), "glass", "gl\xff\xfe"), "line 5, column 13", "TOML syntax error");
}

// Every prefix of a valid scene (a truncated file) parses or is a SceneError.
TEST_F(SceneMalformedEdits, TruncatedAtEveryLength) {
  const std::string t = scene();
  for (std::size_t len = 0; len < t.size(); ++len)
    expect_valid_or_scene_error(t.substr(0, len), "prefix " + std::to_string(len));
}

// Random byte edits (fixed seed). The libFuzzer target (fuzz/, scripts/fuzz.sh) explores far more.
TEST_F(SceneMalformedEdits, RandomByteEdits) {
  const std::string t = scene();
  const char alphabet[] = "0123456789.-+eE[]{}=\"'#,\n abcinf_";
  std::mt19937 rng(7);
  for (int trial = 0; trial < 600; ++trial) {
    std::string s = t;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % s.size();
      if (rng() % 2)
        s[at] = alphabet[rng() % (sizeof alphabet - 1)];
      else
        s.erase(at, 1 + rng() % 6);
    }
    expect_valid_or_scene_error(s, "trial " + std::to_string(trial) + ":\n" + s);
  }
}

TEST(SceneMalformed, LoadSceneRejectsDirectoriesAndHugeFiles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sphfrac-scene-load-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  try {
    sim::load_scene(dir.string());
    ADD_FAILURE() << "no error for a directory";
  } catch (const sim::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  const fs::path big = dir / "big.toml";
  std::ofstream(big) << "spacing = 0.01\n";
  fs::resize_file(big, 17u << 20);  // sparse: no real disk use
  try {
    sim::load_scene(big.string());
    ADD_FAILURE() << "no error for a 17 MB scene";
  } catch (const sim::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("too large for a scene file"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
