// The study file (docs/study.md): axes as lists or ranges, crossed or zipped, the seed axis, [set]
// and [analysis]; errors that name the file, the key and the reason; stable case names.
#include <gtest/gtest.h>
#include <unistd.h>

#include "study/study_cases.hpp"
#include "study/study_file.hpp"

namespace {

using study::parse_study_file;
using study::StudyFileError;

const std::filesystem::path kFile = "/studies/tilt.toml";

study::StudyFile parse(const std::string& text) { return parse_study_file(text, kFile); }

// The error's key and reason, or "" when the text parses.
std::pair<std::string, std::string> error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const StudyFileError& e) {
    EXPECT_EQ(e.file, kFile.string());
    EXPECT_NE(std::string(e.what()).find(kFile.string()), std::string::npos);
    return {e.key, e.reason};
  }
  return {"", ""};
}

TEST(StudyFile, CrossedListsAndARangeWithSeeds) {
  const auto s = parse(R"(
base = "../paper/square.toml"
[[axes]]
key = "bodies.0.rotation_deg"
from = 45.0
to = 0.0
step = -22.5
label = "rotation"
[[axes]]
key = "seed"
values = [1, 2]
[set]
"materials.sandstone.flaws.mode" = "weibull"
time.end = 1e-4
[analysis]
min_particles = 3
)");
  EXPECT_EQ(s.base, std::filesystem::path("/paper/square.toml"));
  EXPECT_EQ(s.out, std::filesystem::path("/studies/tilt"));
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"45.0", "22.5", "0.0"}));
  EXPECT_EQ(s.axes[0].label, "rotation");
  EXPECT_FALSE(s.axes[0].seed);
  EXPECT_TRUE(s.axes[1].seed);
  EXPECT_EQ(s.axes[1].label, "seed");
  EXPECT_EQ(s.overrides,
            (std::vector<std::string>{"materials.sandstone.flaws.mode=\"weibull\"", "time.end=0.0001"}));
  EXPECT_EQ(s.analysis.min_fragment_particles, 3u);

  const auto plan = study::expand_cases(s);
  ASSERT_EQ(plan.cases.size(), 6u);
  ASSERT_EQ(plan.points.size(), 3u);
  EXPECT_EQ(plan.cases[0].name, "rotation-45.0_seed-1");
  EXPECT_EQ(plan.cases[1].name, "rotation-45.0_seed-2");
  EXPECT_EQ(plan.cases[5].name, "rotation-0.0_seed-2");
  EXPECT_EQ(plan.points[1].name, "rotation-22.5");
  EXPECT_EQ(plan.points[1].cases, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(plan.cases[3].overrides.back(), "seed=2");
  EXPECT_EQ(plan.cases[3].overrides[2], "bodies.0.rotation_deg=22.5");
}

TEST(StudyFile, IntegerRangeWithCountAndRoleSeed) {
  const auto s = parse(R"(
base = "b.toml"
out = "/tmp/x"
[[axes]]
key = "bodies.0.sides"
from = 3
to = 12
count = 4
[[axes]]
key = "materials.sandstone.flaws.seed"
role = "seed"
from = 1
to = 3
step = 1
)");
  EXPECT_EQ(s.out, std::filesystem::path("/tmp/x"));
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"3", "6", "9", "12"}));
  EXPECT_EQ(s.axes[1].values, (std::vector<std::string>{"1", "2", "3"}));
  ASSERT_NE(s.seed_axis(), nullptr);
  EXPECT_EQ(s.seed_axis()->key, "materials.sandstone.flaws.seed");
  EXPECT_EQ(study::expand_cases(s).cases.size(), 12u);
}

TEST(StudyFile, ZippedAxesMoveTogetherAndNameByTheFirst) {
  const std::string zipped_by_table = R"(
base = "b.toml"
zip = [["bodies.0.inner_radius", "bodies.0.radius"]]
[[axes]]
key = "bodies.0.inner_radius"
label = "inner"
values = [0.01, 0.02, 0.03]
[[axes]]
key = "bodies.0.radius"
values = [0.05, 0.045, 0.04]
[[axes]]
key = "bodies.0.velocity"
values = [[0.0, -50.0], [0.0, -100.0]]
)";
  const auto plan = study::expand_cases(parse(zipped_by_table));
  ASSERT_EQ(plan.cases.size(), 6u);  // 3 zipped x 2 crossed
  EXPECT_EQ(plan.cases[0].name, "inner-0.01_velocity-0.0_-50.0");
  EXPECT_EQ(plan.cases[2].overrides,
            (std::vector<std::string>{"bodies.0.inner_radius=0.02", "bodies.0.radius=0.045",
                                      "bodies.0.velocity=[0.0, -50.0]"}));
  EXPECT_EQ(plan.points.size(), 6u);  // no seed axis: every case is its own point

  // The same with per-axis groups, and names that do not depend on the other values listed.
  auto grouped = zipped_by_table;
  grouped.replace(grouped.find("zip = "), grouped.find("\n", grouped.find("zip = ")) - grouped.find("zip = "),
                  "");
  grouped.replace(grouped.find("label = \"inner\""), 15, "label = \"inner\"\ngroup = \"g\"");
  grouped.replace(grouped.find("key = \"bodies.0.radius\""), 23, "key = \"bodies.0.radius\"\ngroup = \"g\"");
  const auto again = study::expand_cases(parse(grouped));
  ASSERT_EQ(again.cases.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(again.cases[i].name, plan.cases[i].name);
}

TEST(StudyFile, ErrorsNameTheKeyAndTheReason) {
  const std::string axis = "[[axes]]\nkey = \"seed\"\nvalues = [1, 2]\n";
  EXPECT_EQ(error_of(axis).first, "base");
  EXPECT_EQ(error_of("base = \"b\"\n").first, "axes");
  EXPECT_EQ(error_of("base = \"b\"\ncolour = 3\n" + axis).first, "colour");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nvalues = [1]\n").first, "axes[0].key");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nkey = \"a\"\n").first, "axes[0]");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nkey = \"a\"\nvalues = [1]\nfrom = 1\n").first, "axes[0]");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nkey = \"a\"\nfrom = 1\nto = 2\n").first, "axes[0]");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nkey = \"a\"\nfrom = 1\nto = 2\nstep = -1\n").first,
            "axes[0].step");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nkey = \"a\"\nvalues = [1, 1]\n").first, "axes[0].values");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nkey = \"seed\"\nvalues = [1.5]\n").first, "axes[0].values");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nkey = \"a\"\nvalues = [1]\nrole = \"x\"\n").first,
            "axes[0].role");
  const auto two =
      "base = \"b\"\nzip = [[\"a\", \"b\"]]\n[[axes]]\nkey = \"a\"\nvalues = [1, 2]\n[[axes]]\nkey = "
      "\"b\"\nvalues = [1]\n";
  const auto e = error_of(two);
  EXPECT_EQ(e.first, "axes");
  EXPECT_NE(e.second.find("differ in length"), std::string::npos) << e.second;
  EXPECT_EQ(
      error_of("base = \"b\"\nzip = [[\"a\", \"c\"]]\n" + axis + "[[axes]]\nkey = \"a\"\nvalues = [1]\n")
          .first,
      "zip[0]");
  EXPECT_EQ(error_of("base = \"b\"\n" + axis + axis).first, "axes");
  EXPECT_EQ(error_of("base = \"b\"\n" + axis + "[analysis]\ndamage_threshold = 2\n").first,
            "analysis.damage_threshold");
  EXPECT_EQ(error_of("base = = 1").first.substr(0, 4), "line");
}

TEST(StudyFile, CaseNamesStayWhenAValueIsAdded) {
  auto names = [](const std::string& values) {
    std::vector<std::string> n;
    for (const auto& c :
         study::expand_cases(parse("base = \"b\"\n[[axes]]\nkey = \"bodies.0.rotation_deg\"\nvalues = " +
                                   values + "\n[[axes]]\nkey = \"seed\"\nvalues = [3]\n"))
             .cases)
      n.push_back(c.name);
    return n;
  };
  EXPECT_EQ(names("[0.0, 10.0]"),
            (std::vector<std::string>{"rotation_deg-0.0_seed-3", "rotation_deg-10.0_seed-3"}));
  const auto more = names("[0.0, 5.0, 10.0]");
  EXPECT_EQ(more[0], "rotation_deg-0.0_seed-3");
  EXPECT_EQ(more[2], "rotation_deg-10.0_seed-3");
  EXPECT_EQ(study::value_slug("\"regular_polygon\""), "regular_polygon");
  EXPECT_EQ(study::value_slug("[0.1, 0.05]"), "0.1_0.05");
}

}  // namespace

namespace {

// The example studies parse and every case's scene loads (the plate clearance, the target count
// and the shapes of every case are checked by the scene loader).
TEST(StudyFile, ExampleStudiesParseAndTheirScenesLoad) {
  const std::filesystem::path dir = std::filesystem::path(SPHFRAC_SOURCE_DIR) / "cases/studies";
  for (const char* name :
       {"square_tilt", "rectangles", "annuli", "disc_resolution", "disc_resolution_small", "polygons"}) {
    SCOPED_TRACE(name);
    auto s = study::read_study_file(dir / (std::string(name) + ".toml"));
    s.out = std::filesystem::temp_directory_path() / ("sphfrac_study_examples_" + std::to_string(::getpid()));
    const auto plan = study::expand_cases(s);
    ASSERT_NE(s.seed_axis(), nullptr);
    EXPECT_EQ(s.seed_axis()->values.size(), 5u);
    EXPECT_EQ(plan.cases.size(), plan.points.size() * 5);
    EXPECT_EQ(study::load_case_scenes(s, plan).size(), plan.cases.size());
  }
}

}  // namespace

namespace {

TEST(StudyFile, PlotValuesNameTheCasesAndGiveTheNumbers) {
  const auto s = parse(R"(
base = "b.toml"
[[axes]]
key = "bodies.0.rotation_deg"
label = "tilt"
values = [45.0, 30.0]
plot_values = [0, 15]
)");
  EXPECT_EQ(s.axes[0].shown, (std::vector<std::string>{"0", "15"}));
  EXPECT_EQ(*s.axes[0].numbers[1], 15.0);
  const auto plan = study::expand_cases(s);
  EXPECT_EQ(plan.cases[1].name, "tilt-15");
  EXPECT_EQ(plan.cases[1].overrides.back(), "bodies.0.rotation_deg=30.0");
  EXPECT_EQ(error_of("base = \"b\"\n[[axes]]\nkey = \"a\"\nvalues = [1, 2]\nplot_values = [1]\n").first,
            "axes[0].plot_values");
  EXPECT_EQ(
      error_of("base = \"b\"\n[[axes]]\nkey = \"a\"\nvalues = [1, 2]\nplot_values = [1, \"x\"]\n").first,
      "axes[0].plot_values");
}

}  // namespace
