// Guard rails before a run (issue 19): a body starting inside the plate is refused at load time;
// values that are almost always unit slips are warned about, naming the key and the unit; the run's
// size (particles, spacing, memory, steps) is estimated from the particle count alone.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scene/plausibility.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/scene_error.hpp"

namespace {

using testing_support::edit;

const std::string kFile = "cases/test/rock.toml";

// The paper disc's physics at a coarse spacing, 50 um clear of the plate.
std::string scene() {
  return "spacing = 0.005\n"
         "terms = [\"continuity\", \"elasticity\", \"damage\", \"plate_contact\"]\n"
         "[materials.sandstone]\ndensity = 2300.0\nbulk_modulus = 12.2e9\nshear_modulus = 2.67e9\n"
         "[materials.sandstone.flaws]\nk = 1.0e22\nm = 9.0\nk_unit = \"cm^-3\"\n"
         "[[bodies]]\nname = \"disc\"\nmaterial = \"sandstone\"\nshape = \"disc\"\n"
         "center = [0.0, 0.05005]\nradius = 0.05\nlattice = \"rings\"\nvelocity = [0.0, -100.0]\n"
         "[plate]\npoint = [0.0, 0.0]\nnormal = [0.0, 1.0]\n"
         "[time]\nend = 1.0e-3\n[output]\ndir = \"" +
         ::testing::TempDir() + "sphfrac-plausibility\"\n";
}

bool any_contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

TEST(Plausibility, ThePaperLikeSceneLoadsWithoutWarnings) {
  const sim::Scene s = sim::parse_scene(scene(), kFile);
  EXPECT_TRUE(sim::plausibility_warnings(s).empty()) << joined(sim::plausibility_warnings(s));
}

TEST(Plausibility, ABodyStartingInsideThePlateIsRefusedAtLoadTime) {
  // 20 mm into the plate.
  testing_support::expect_scene_error(edit(scene(), "center = [0.0, 0.05005]", "center = [0.0, 0.03]"), kFile,
                                      "bodies.0.center", "starts overlapping the plate by");
  // Entirely behind it.
  testing_support::expect_scene_error(edit(scene(), "center = [0.0, 0.05005]", "center = [0.0, -0.2]"), kFile,
                                      "bodies.0.center", "move the body at least");
  // Within the contact range of its outer particles (dx/2) but with its centre clear: still refused.
  testing_support::expect_scene_error(edit(scene(), "center = [0.0, 0.05005]", "center = [0.0, 0.0485]"),
                                      kFile, "bodies.0.center", "starts overlapping the plate");
  // A tilted plate is measured along its normal: this one cuts through the disc.
  testing_support::expect_scene_error(edit(scene(), "point = [0.0, 0.0]", "point = [0.0, 0.04]"), kFile,
                                      "bodies.0.center", "along plate.normal");
  // Touching (the body's edge on the plate surface) is not overlapping.
  EXPECT_NO_THROW(sim::parse_scene(edit(scene(), "center = [0.0, 0.05005]", "center = [0.0, 0.05]"), kFile));
}

TEST(Plausibility, LargeBodiesAreCheckedFromTheirOutlineWithoutAFill) {
  // The disc at dx = 20 um: about 2e7 particles, more than the checks fill (a fill takes seconds).
  const std::string fine = edit(scene(), "spacing = 0.005", "spacing = 2e-5");
  const sim::Scene s = sim::parse_scene(fine, kFile);
  const sim::RunEstimate e = sim::estimate_run(s);
  EXPECT_TRUE(e.approximate);
  EXPECT_NEAR(static_cast<double>(e.particles), 3.14159265 * 0.05 * 0.05 / 4e-10, 1);
  EXPECT_NE(sim::describe(e).find("about 19,634,954 particles"), std::string::npos) << sim::describe(e);
  // 20 mm into the plate, from the outline.
  testing_support::expect_scene_error(edit(fine, "center = [0.0, 0.05005]", "center = [0.0, 0.03]"), kFile,
                                      "bodies.0.center", "starts overlapping the plate by");
  // A rectangle turned 45 degrees with its lowest corner 1 mm into the plate (and 5e6 particles).
  const std::string rect =
      edit(edit(fine, "shape = \"disc\"", "shape = \"rectangle\""), "radius = 0.05\nlattice = \"rings\"",
           "size = [0.05, 0.05]\nrotation_deg = 45\nlattice = \"square\"");
  const double corner = 0.025 * std::sqrt(2.0);
  testing_support::expect_scene_error(
      edit(rect, "center = [0.0, 0.05005]", "center = [0.0, " + std::to_string(corner - 0.001) + "]"), kFile,
      "bodies.0.center", "starts overlapping the plate by");
  EXPECT_NO_THROW(sim::parse_scene(
      edit(rect, "center = [0.0, 0.05005]", "center = [0.0, " + std::to_string(corner + 1e-5) + "]"), kFile));
}

TEST(Plausibility, UnitSlipsAreWarnedAboutNamingTheKeyAndTheUnit) {
  const auto warnings = [](const std::string& text) {
    return sim::plausibility_warnings(sim::parse_scene(text, kFile));
  };
  auto w = warnings(edit(scene(), "density = 2300.0", "density = 2.3"));  // g/cm^3
  EXPECT_TRUE(any_contains(w, "materials.sandstone.density = 2.3")) << joined(w);
  EXPECT_TRUE(any_contains(w, "kg/m^3")) << joined(w);
  w = warnings(edit(edit(scene(), "bulk_modulus = 12.2e9", "bulk_modulus = 12.2"), "shear_modulus = 2.67e9",
                    "shear_modulus = 2.67"));  // GPa
  EXPECT_TRUE(any_contains(w, "materials.sandstone.bulk_modulus = 12.2")) << joined(w);
  EXPECT_TRUE(any_contains(w, "materials.sandstone.shear_modulus = 2.67")) << joined(w);
  EXPECT_TRUE(any_contains(w, "moduli are in Pa")) << joined(w);
  // radius = 50 meaning mm: a 100 m rock, at a spacing that keeps the count small.
  w = warnings(edit(
      edit(edit(scene(), "radius = 0.05", "radius = 50"), "center = [0.0, 0.05005]", "center = [0.0, 50.05]"),
      "spacing = 0.005", "spacing = 5"));
  EXPECT_TRUE(any_contains(w, "bodies.0.radius: body \"disc\" is 100 m across")) << joined(w);
  EXPECT_TRUE(any_contains(w, "lengths are in m")) << joined(w);
  // A body a few particles across.
  w = warnings(edit(scene(), "spacing = 0.005", "spacing = 0.02"));
  EXPECT_TRUE(any_contains(w, "only 5 particles across")) << joined(w);
}

TEST(Plausibility, NoBodyMovingTowardsThePlateIsWarnedAbout) {
  auto w = sim::plausibility_warnings(
      sim::parse_scene(edit(scene(), "velocity = [0.0, -100.0]", "velocity = [0.0, 100.0]"), kFile));
  EXPECT_TRUE(any_contains(w, "no body moves towards the plate")) << joined(w);
  w = sim::plausibility_warnings(
      sim::parse_scene(edit(scene(), "velocity = [0.0, -100.0]", "velocity = [100.0, 0.0]"), kFile));
  EXPECT_TRUE(any_contains(w, "no body moves towards the plate")) << joined(w);
}

TEST(Plausibility, ASeedInThresholdModeIsSaidToChangeNothing) {
  auto w = sim::plausibility_notes(sim::parse_scene("seed = 5\n" + scene(), kFile));
  EXPECT_TRUE(any_contains(w, "seed = 5: changes nothing")) << joined(w);
  EXPECT_EQ(w.size(), 1u) << joined(w);  // said once
  // No seed key: nothing to say.
  EXPECT_TRUE(sim::plausibility_notes(sim::parse_scene(scene(), kFile)).empty());
  // In weibull mode the seed draws the flaws: no note.
  w = sim::plausibility_notes(sim::parse_scene(
      "seed = 5\n" + edit(scene(), "k_unit = \"cm^-3\"", "k_unit = \"cm^-3\"\nmode = \"weibull\""), kFile));
  EXPECT_FALSE(any_contains(w, "seed")) << joined(w);
}

TEST(Plausibility, TheEstimateNamesParticlesSpacingMemoryAndSteps) {
  const sim::Scene s = sim::parse_scene(edit(scene(), "spacing = 0.005", "target_count = 2029"), kFile);
  const sim::RunEstimate e = sim::estimate_run(s);
  EXPECT_NEAR(static_cast<double>(e.particles), 2029, 21);
  // 2D: 988 B a particle over about 23.7 MB fixed (docs/performance.md).
  EXPECT_NEAR(e.memory_bytes, 23.69e6 + 988 * static_cast<double>(e.particles), 0.1e6);
  // Courant bound of the paper disc: cfl 0.3, h = 1.5 dx, c_L + v = 2,718 m/s, 1 ms: about 3,100 steps.
  EXPECT_NEAR(e.min_steps,
              1e-3 / (0.3 * 1.5 * s.spacing / (std::sqrt((12.2e9 + 4 * 2.67e9 / 3) / 2300) + 100)), 1);
  const std::string line = sim::describe(e);
  EXPECT_NE(line.find("particles at spacing dx = "), std::string::npos) << line;
  EXPECT_NE(line.find("(solved for target_count = 2029)"), std::string::npos) << line;
  EXPECT_NE(line.find("memory about"), std::string::npos) << line;
  EXPECT_NE(line.find("steps"), std::string::npos) << line;
  // Frames at the start and the end only (no output.every): id, x, y, mass and the five default fields
  // (velocity 2, density, pressure, stress 6, von Mises): 15 components of 8 bytes a particle a frame.
  EXPECT_EQ(e.frames, 2u);
  EXPECT_DOUBLE_EQ(e.output_bytes, 2.0 * static_cast<double>(e.particles) * 15 * 8);
  EXPECT_NE(line.find("in 2 frames"), std::string::npos) << line;
}

TEST(Plausibility, AMemoryEstimateBeyondTheLimitIsRefusedNamingTheSpacing) {
  const sim::Scene s = sim::parse_scene(scene(), kFile);
  const sim::RunEstimate e = sim::estimate_run(s);
  EXPECT_TRUE(sim::memory_refusal(s, e, 2 * e.memory_bytes, "test").empty());
  const std::string why = sim::memory_refusal(s, e, 0.5 * e.memory_bytes, "given by the test");
  EXPECT_NE(why.find("spacing = 0.005 m"), std::string::npos) << why;
  EXPECT_NE(why.find("given by the test"), std::string::npos) << why;
  EXPECT_NE(why.find("--ignore-memory-estimate"), std::string::npos) << why;
  ASSERT_TRUE(sim::available_memory_bytes());
  EXPECT_GT(*sim::available_memory_bytes(), 0);
}

}  // namespace
