// Scene loading: a valid file gives the right values, every class of bad input is a SceneError
// naming file, key and reason, and --set overrides go through the same validation.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "sim/geometry/lattice.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/scene_error.hpp"
#include "tests/support/tolerance.hpp"

namespace {

const std::string kFile = "cases/test/drop.toml";

std::string out_dir() { return ::testing::TempDir() + "sphfrac-scene-test"; }

// A full scene using every section; tests break it one key at a time.
std::string valid_scene() {
  return R"(
dimension = 2
spacing = 0.002
smoothing_factor = 1.8
kernel = "cubic_spline"
seed = 7
terms = ["continuity", "elasticity", "artificial_viscosity", "artificial_stress", "damage", "plate_contact"]

[materials.sandstone]
density = 2300.0
bulk_modulus = 12.2e9
shear_modulus = 2.67e9
[materials.sandstone.flaws]
k = 1.0e22
m = 9.0
k_unit = "cm^-3"
mode = "weibull"

[materials.steel]
density = 7800
bulk_modulus = 160e9
shear_modulus = 79e9
eos = "murnaghan"
murnaghan_n = 5.0
flaws = { k = 1e30, m = 12 }

[[bodies]]
name = "rock"
material = "sandstone"
shape = "disc"
center = [0.0, 0.05]
radius = 0.05
lattice = "rings"
velocity = [0.0, -100.0]
[[bodies.clamp]]
min = [0.0, 0.0]
max = [0.01, 0.1]

[[bodies]]
material = "steel"
shape = "rectangle"
center = [0.0, -0.01]
size = [0.2, 0.02]
rotation_deg = 5.0
clamp_all = true

[elasticity]
velocity_gradient = "standard"

[artificial_viscosity]
alpha = 0.5
eta = 0.01

[damage]
growth_law = "benz_asphaug"

[plate]
point = [0.0, -0.02]
normal = [0.0, 2.0]
friction = 0.3

[domain]
periodic = [true, false]
min = [-0.2, -0.1]
max = [0.2, 0.2]

[time]
end = 1e-4
cfl = 0.4

[output]
dir = ')" +
         out_dir() +
         R"('
every = 1e-5
times = [0.0, 2e-5]
fields = ["velocity", "damage"]
)";
}

// A small scene with only the required keys.
std::string minimal_scene() {
  return "spacing = 0.005\n" + testing_support::kGlassTermsAndMaterial + R"(
[[bodies]]
material = "glass"
shape = "disc"
radius = 0.05
[time]
end = 1e-3
[output]
dir = ')" +
         out_dir() + "'\n";
}

using testing_support::edit;
void expect_error(const std::string& text, const std::string& key, const std::string& reason,
                  const std::vector<std::string>& overrides = {}) {
  testing_support::expect_scene_error(text, kFile, key, reason, overrides);
}

TEST(SceneToml, ValidSceneParsesWithTheRightValues) {
  const sim::Scene s = sim::parse_scene(valid_scene(), kFile);
  EXPECT_EQ(s.source, kFile);
  EXPECT_EQ(s.dimension, 2);
  EXPECT_REL("spacing", s.spacing, 0.002, 1e-15);
  EXPECT_FALSE(s.target_count.has_value());
  EXPECT_REL("smoothing_factor", s.smoothing_factor, 1.8, 1e-15);
  EXPECT_EQ(s.kernel, "cubic_spline");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_TRUE(s.has_term("damage"));
  EXPECT_EQ(s.terms.size(), 6u);

  ASSERT_EQ(s.materials.size(), 2u);
  const auto& sand = s.material("sandstone");
  EXPECT_REL("density", sand.density, 2300.0, 1e-15);
  EXPECT_REL("bulk", sand.bulk_modulus, 12.2e9, 1e-15);
  EXPECT_REL("shear", sand.shear_modulus, 2.67e9, 1e-15);
  EXPECT_EQ(sand.eos, "linear");
  ASSERT_TRUE(sand.flaws.has_value());
  EXPECT_REL("k", sand.flaws->k, 1e22, 1e-15);
  EXPECT_EQ(sand.flaws->k_unit, "cm^-3");
  EXPECT_EQ(sand.flaws->mode, "weibull");
  EXPECT_EQ(sand.flaws->volume_rule_2d, "dx^3");  // default
  const auto& steel = s.material("steel");
  EXPECT_EQ(steel.eos, "murnaghan");
  EXPECT_REL("murnaghan_n", steel.murnaghan_n, 5.0, 1e-15);
  EXPECT_REL("steel k", steel.flaws->k, 1e30, 1e-15);

  ASSERT_EQ(s.bodies.size(), 2u);
  const auto& rock = s.bodies[0];
  EXPECT_EQ(rock.name, "rock");
  EXPECT_EQ(rock.shape, "disc");
  EXPECT_EQ(rock.lattice, "rings");
  EXPECT_EQ(rock.center, (std::array<double, 3>{0.0, 0.05, 0.0}));
  EXPECT_EQ(rock.velocity, (std::array<double, 3>{0.0, -100.0, 0.0}));
  ASSERT_EQ(rock.clamp.size(), 1u);
  EXPECT_EQ(rock.clamp[0].max, (std::array<double, 3>{0.01, 0.1, 0.0}));
  const auto& slab = s.bodies[1];
  EXPECT_EQ(slab.name, "body1");  // default name
  EXPECT_EQ(slab.lattice, "square");
  EXPECT_TRUE(slab.clamp_all);
  EXPECT_REL("rotation", slab.rotation_deg, 5.0, 1e-15);

  EXPECT_EQ(s.elasticity.velocity_gradient, "standard");
  EXPECT_REL("alpha", s.viscosity.alpha, 0.5, 1e-15);
  EXPECT_REL("beta default", s.viscosity.beta, 1.0, 1e-15);
  EXPECT_EQ(s.damage.growth_law, "benz_asphaug");
  EXPECT_EQ(s.damage.policy, "principal_tensile");
  EXPECT_TRUE(s.plate.enabled);
  EXPECT_REL("plate normal normalised", s.plate.normal[1], 1.0, 1e-15);
  EXPECT_REL("friction", s.plate.friction, 0.3, 1e-15);
  EXPECT_TRUE(s.domain.periodic[0]);
  EXPECT_FALSE(s.domain.periodic[1]);
  EXPECT_REL("time.end", s.time.end, 1e-4, 1e-15);
  EXPECT_REL("cfl", s.time.cfl, 0.4, 1e-15);
  EXPECT_EQ(s.output.dir, out_dir());
  EXPECT_EQ(s.output.name, "drop");  // file stem
  EXPECT_EQ(s.output.times.size(), 2u);
  EXPECT_EQ(s.output.fields, (std::vector<std::string>{"velocity", "damage"}));
}

TEST(SceneToml, DefaultsComeFromTheStructInitialisers) {
  const sim::Scene s = sim::parse_scene(minimal_scene(), kFile);
  const sim::Scene d;
  EXPECT_EQ(s.dimension, d.dimension);
  EXPECT_EQ(s.kernel, d.kernel);
  EXPECT_EQ(s.seed, d.seed);
  EXPECT_EQ(s.bodies[0].name, "body0");
  EXPECT_EQ(s.bodies[0].lattice, "square");
  EXPECT_FALSE(s.plate.enabled);
  EXPECT_REL("cfl", s.time.cfl, d.time.cfl, 1e-15);
  EXPECT_EQ(s.output.fields, d.output.fields);
  EXPECT_EQ(s.output.timeseries_every, d.output.timeseries_every);
}

TEST(SceneToml, ResolvedTextRoundTrips) {
  const sim::Scene s = sim::parse_scene(valid_scene(), kFile, {"spacing=0.003"});
  EXPECT_NE(s.toml_text.find("0.003"), std::string::npos);
  const sim::Scene again = sim::parse_scene(s.toml_text, kFile);
  EXPECT_REL("spacing", again.spacing, 0.003, 1e-15);
  EXPECT_EQ(again.bodies.size(), s.bodies.size());
  EXPECT_EQ(again.bodies[0].clamp.size(), 1u);
}

TEST(SceneToml, TomlStringOverrideKeepsAnyText) {
  // Quotes, backslashes, control characters and spaces reach the scene unchanged.
  const std::string name = "run \"a\"\\b\tc\n";
  const sim::Scene s = sim::parse_scene(valid_scene(), kFile, {"output.name=" + sim::toml_string(name)});
  EXPECT_EQ(s.output.name, name);
}

TEST(SceneToml, ThreeDimensionalSceneUsesCubicLattice) {
  std::string t = edit(minimal_scene(), "spacing", "dimension = 3\nspacing");
  t = edit(t, "shape = \"disc\"", "shape = \"sphere\"\ncenter = [0, 0, 0.1]");
  const sim::Scene s = sim::parse_scene(t, kFile);
  EXPECT_EQ(s.bodies[0].lattice, "cubic");
  EXPECT_REL("z", s.bodies[0].center[2], 0.1, 1e-15);
  expect_error(edit(t, "center = [0, 0, 0.1]", "center = [0, 0]"), "bodies.0.center", "3 numbers in 3D");
  expect_error(t, "bodies.0.lattice", "not available", {"bodies.0.lattice=square"});
  expect_error(t, "bodies.0.shape", "unknown shape in 3D", {"bodies.0.shape=disc"});
}

TEST(SceneToml, UnknownKeysAreNamedWithTheAllowedOnes) {
  expect_error("spacng = 1\n" + valid_scene(), "spacng", "unknown key; allowed keys: dimension, spacing");
  expect_error(edit(valid_scene(), "density = 2300.0", "densty = 2300.0"), "materials.sandstone.densty",
               "unknown key");
  expect_error(edit(valid_scene(), "name = \"rock\"", "colour = \"red\""), "bodies.0.colour", "unknown key");
  expect_error(edit(valid_scene(), "rotation_deg = 5.0", "radius = 5.0"), "bodies.1.radius",
               "not used by shape \"rectangle\"");
  expect_error(edit(valid_scene(), "k_unit", "kunit"), "materials.sandstone.flaws.kunit", "unknown key");
  expect_error(edit(valid_scene(), "cfl = 0.4", "cfl = 0.4\nsteps = 3"), "time.steps", "unknown key");
}

TEST(SceneToml, WrongTypesAndMissingKeys) {
  expect_error(edit(valid_scene(), "density = 2300.0", "density = \"heavy\""), "materials.sandstone.density",
               "expected a number, got string");
  expect_error(edit(valid_scene(), "clamp_all = true", "clamp_all = 1"), "bodies.1.clamp_all",
               "expected true or false");
  expect_error(edit(valid_scene(), "seed = 7", "seed = 7.5"), "seed", "expected an integer");
  expect_error(edit(valid_scene(), "bulk_modulus = 12.2e9\n", ""), "materials.sandstone.bulk_modulus",
               "missing required key");
  expect_error(edit(valid_scene(), "end = 1e-4", "cfl_max = 1"), "time.cfl_max", "unknown key");
  expect_error(edit(valid_scene(), "end = 1e-4\n", ""), "time.end", "missing required key");
  expect_error(edit(valid_scene(), "radius = 0.05", ""), "bodies.0.radius", "missing required key");
  expect_error(edit(valid_scene(), "velocity = [0.0, -100.0]", "velocity = [0.0, -100.0, 1.0]"),
               "bodies.0.velocity", "z component must be 0");
}

TEST(SceneToml, SyntaxErrorNamesTheLine) {
  try {
    sim::parse_scene("spacing = 0.1\nterms = [\"a\",,]\n", kFile);
    FAIL() << "no error";
  } catch (const sim::SceneError& e) {
    EXPECT_NE(e.key.find("line 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("TOML syntax error"), std::string::npos);
  }
}

TEST(SceneToml, MaterialMustBePhysical) {
  expect_error(edit(valid_scene(), "bulk_modulus = 12.2e9", "bulk_modulus = -1.0"),
               "materials.sandstone.bulk_modulus", "must be > 0");
  expect_error(edit(valid_scene(), "density = 2300.0", "density = 0"), "materials.sandstone.density",
               "must be > 0");
  expect_error(edit(valid_scene(), "shear_modulus = 2.67e9", "shear_modulus = -2.67e9"),
               "materials.sandstone.shear_modulus", "Poisson ratio nu = 0.618");
  // K >> G: nu rounds to 0.5 exactly.
  expect_error(edit(valid_scene(), "shear_modulus = 2.67e9", "shear_modulus = 1e-12"), "materials.sandstone",
               "nu = 0.5: Poisson ratio");
  expect_error(edit(valid_scene(), "mode = \"weibull\"", "mode = \"sometimes\""),
               "materials.sandstone.flaws.mode", "must be one of: threshold, weibull");
  expect_error(edit(valid_scene(), "eos = \"murnaghan\"", "eos = \"tillotson\""), "materials.steel.eos",
               "must be one of");
}

TEST(SceneToml, ShapesMustBeValid) {
  const std::string t = valid_scene();
  const std::string disc = "shape = \"disc\"\ncenter = [0.0, 0.05]\nradius = 0.05\nlattice = \"rings\"";
  expect_error(edit(t, disc, "shape = \"annulus\"\ninner_radius = 0.05\nouter_radius = 0.04"),
               "bodies.0.inner_radius", "must be smaller than outer_radius");
  expect_error(edit(t, disc, "shape = \"polygon\"\nvertices = [[0,0],[1,0]]"), "bodies.0.vertices",
               "at least 3 vertices");
  expect_error(edit(t, disc, "shape = \"polygon\"\nvertices = [[0,0],[0.1,0.1],[0.1,0],[0,0.1]]"),
               "bodies.0.vertices", "self-intersecting");
  expect_error(edit(t, disc, "shape = \"polygon\"\nvertices = [[0,0],[0,0.1],[0.1,0]]"), "bodies.0.vertices",
               "clockwise");
  expect_error(edit(t, "size = [0.2, 0.02]", "size = [0.2, -0.02]"), "bodies.1.size",
               "every side must be > 0");
  expect_error(edit(t, "radius = 0.05", "radius = 0"), "bodies.0.radius", "must be > 0");
  expect_error(edit(t, "shape = \"rectangle\"", "shape = \"rectangle\"\nlattice = \"rings\""),
               "bodies.1.lattice", "not available for shape \"rectangle\"");
  expect_error(edit(t, "shape = \"disc\"", "shape = \"circle\""), "bodies.0.shape", "unknown shape");
  expect_error(
      edit(t, disc, "shape = \"annulus\"\ninner_radius = 0.05\nouter_radius = 0.0505\nlattice = \"rings\""),
      "bodies.0", "contains no particles");
}

TEST(SceneToml, BodySmallerThanSpacingHasNoParticles) {
  expect_error(valid_scene(), "bodies.1", "contains no particles", {"bodies.1.size=[0.2, 0.0005]"});
}

TEST(SceneToml, CrossReferences) {
  const std::string t = valid_scene();
  expect_error(edit(t, "material = \"steel\"", "material = \"granite\""), "bodies.1.material",
               "unknown material; defined: sandstone, steel");
  expect_error(edit(t, "flaws = { k = 1e30, m = 12 }\n", ""), "materials.steel.flaws",
               "\"damage\" term needs");
  expect_error(edit(t, ", \"plate_contact\"]", "]"), "plate", "needs \"plate_contact\" in terms");
  expect_error(minimal_scene(), "terms", "needs a [plate] section", {"terms=[\"plate_contact\"]"});
  expect_error(edit(t, "\"damage\",", "\"damage\", \"gravity\","), "terms",
               "unknown term; known: continuity");
  expect_error(edit(t, "\"damage\",", "\"damage\", \"damage\","), "terms", "listed twice");
  expect_error(edit(t, "min = [-0.2, -0.1]\nmax = [0.2, 0.2]\n", ""), "domain.periodic",
               "periodic axis x needs domain.min and domain.max");
}

TEST(SceneToml, TopLevelChoices) {
  const std::string t = valid_scene();
  expect_error(t, "dimension", "must be 2 or 3", {"dimension=4"});
  expect_error("target_count = 1000\n" + t, "spacing", "not both");  // in the file; --set replaces instead
  expect_error(edit(t, "spacing = 0.002\n", ""), "spacing", "give spacing (m) or target_count");
  expect_error(t, "time.end", "must be > 0", {"time.end=0"});
  expect_error(t, "time.cfl", "must lie in (0, 2]", {"time.cfl=2.5"});
  expect_error(t, "kernel", "must be one of: wendland_c2, cubic_spline", {"kernel=gaussian"});
  expect_error(t, "damage.policy", "must be one of", {"damage.policy=never"});
  expect_error(t, "elasticity.velocity_gradient", "must be one of: corrected, standard",
               {"elasticity.velocity_gradient=exact"});
  expect_error(t, "output.fields", "unknown output field", {"output.fields=[\"velocity\",\"colour\"]"});
  expect_error(t, "bodies", "empty bodies list", {"bodies=[]"});
}

TEST(SceneToml, UnwritableOutputDirectoryIsReported) {
  expect_error(valid_scene(), "output.dir", "cannot create directory", {"output.dir=/proc/forbidden"});
  try {
    sim::parse_scene(valid_scene(), kFile, {"output.dir=/proc/forbidden"});
  } catch (const sim::SceneError& e) {
    EXPECT_EQ(e.value, "/proc/forbidden");
  }
}

TEST(SceneToml, OverridesChangeValues) {
  const std::string dir = out_dir() + "/sub";
  const sim::Scene s = sim::parse_scene(
      valid_scene(), kFile,
      {"spacing=0.001", "time.end=2e-4", "bodies.0.velocity=[0,-1,0]", "materials.sandstone.flaws.k=1e28",
       "output.dir=" + dir, "output.name = my run", "kernel=wendland_c2", "plate.friction=0"});
  EXPECT_REL("spacing", s.spacing, 0.001, 1e-15);
  EXPECT_REL("time.end", s.time.end, 2e-4, 1e-15);
  EXPECT_EQ(s.bodies[0].velocity, (std::array<double, 3>{0.0, -1.0, 0.0}));
  EXPECT_REL("k", s.material("sandstone").flaws->k, 1e28, 1e-15);
  EXPECT_EQ(s.output.dir, dir);
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  EXPECT_EQ(s.output.name, "my run");  // bare words become strings
  EXPECT_EQ(s.kernel, "wendland_c2");
  EXPECT_REL_ABS("friction", s.plate.friction, 0.0, 0.0, 0.0);
  // The stored text carries the overrides (toml++ writes floats at full, round-trip precision).
  const sim::Scene again = sim::parse_scene(s.toml_text, kFile);
  EXPECT_REL("k from stored text", again.material("sandstone").flaws->k, 1e28, 1e-15);
  EXPECT_EQ(again.output.name, "my run");
}

TEST(SceneToml, BadOverridesFail) {
  const std::string t = valid_scene();
  expect_error(t, "time.ned", "unknown key", {"time.ned=1"});
  expect_error(t, "bodies.0.radiu", "unknown key", {"bodies.0.radiu=0.1"});
  expect_error(t, "gravity", "unknown key", {"gravity.g=9.8"});  // creates a table, then rejected
  expect_error(t, "bodies.5", "index out of range", {"bodies.5.radius=0.1"});
  expect_error(t, "bodies.first", "index it with a number", {"bodies.first.radius=0.1"});
  expect_error(t, "spacing.x", "not a table", {"spacing.x=1"});
  expect_error(t, "spacing", "override must look like key=value", {"spacing"});
  expect_error(t, "spacing", "expected a number, got string", {"spacing=small"});
}

TEST(SceneToml, TargetCountSolvesForSpacing) {
  for (const std::string lattice : {"rings", "square", "hexagonal"}) {
    SCOPED_TRACE(lattice);
    const sim::Scene s = sim::parse_scene(edit(valid_scene(), "spacing = 0.002", "target_count = 2029"),
                                          kFile, {"bodies.0.lattice=" + lattice});
    ASSERT_TRUE(s.target_count.has_value());
    EXPECT_EQ(*s.target_count, 2029);
    const double n = sim::fill_body(s.bodies[0], 2, s.spacing).size();
    EXPECT_REL("particle count", n, 2029.0, 0.01);
    EXPECT_REL("spacing near sqrt(area/N)", s.spacing, std::sqrt(std::numbers::pi * 0.05 * 0.05 / 2029),
               0.05);
  }
}

TEST(SceneToml, LoadSceneReadsAFile) {
  const std::string path = ::testing::TempDir() + "sphfrac_load_test.toml";
  std::ofstream(path) << minimal_scene();
  const sim::Scene s = sim::load_scene(path, {"time.end=5e-4"});
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.output.name, "sphfrac_load_test");
  EXPECT_REL("end", s.time.end, 5e-4, 1e-15);
  EXPECT_THROW(sim::load_scene(path + ".missing"), sim::SceneError);
}

}  // namespace
