// 3D snapshots are drawn as a mid-plane slice and a projection along z: the slice holds exactly the
// particles within one spacing of the mass centre's z, and `sphfrac snapshots` of a real 3D run
// writes both pictures per quantity (2D runs keep one picture per quantity).
#include "analysis/report/snapshot_views.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "analysis/report/snapshot_pictures.hpp"
#include "tests/support/child_process.hpp"

namespace {

analysis::ParticleSet cube_lattice(int n, double dx) {
  analysis::ParticleSet p;
  p.dim = 3;
  p.spacing = dx;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        p.x.emplace_back(i * dx, j * dx, k * dx + 0.1);
        p.mass.push_back(1.0);
        p.id.push_back(static_cast<std::int64_t>(p.x.size()));
      }
  return p;
}

TEST(SnapshotViews, TwoDimensionalSetIsOneViewOfEveryParticle) {
  auto p = cube_lattice(3, 0.001);
  p.dim = 2;
  const auto views = analysis::snapshot_views(p);
  ASSERT_EQ(views.size(), 1u);
  EXPECT_EQ(views[0].name, "");
  EXPECT_EQ(views[0].members.size(), p.size());
}

TEST(SnapshotViews, ThreeDimensionalSetIsASliceAndAProjection) {
  // Odd count: the mass centre lies on the middle layer, so the slice |dz| < dx is that layer.
  const auto odd = analysis::snapshot_views(cube_lattice(5, 0.001));
  ASSERT_EQ(odd.size(), 2u);
  EXPECT_EQ(odd[0].name, "slice");
  EXPECT_EQ(odd[0].members.size(), 25u);
  EXPECT_NE(odd[0].caption.find("slice |z-102.0|<1.0 mm"), std::string::npos) << odd[0].caption;
  EXPECT_EQ(odd[1].name, "projection");
  EXPECT_EQ(odd[1].members.size(), 125u);
  EXPECT_DOUBLE_EQ(odd[1].radius, 0.0005);
  // Even count: the centre lies between the two middle layers, both within one spacing.
  EXPECT_EQ(analysis::snapshot_views(cube_lattice(4, 0.001))[0].members.size(), 32u);
}

TEST(SnapshotViews, SnapshotsOfA3dRunWriteSliceAndProjection) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "sphfrac-snapshots-3d";
  std::filesystem::remove_all(dir);
  const auto scene = std::string(SPHFRAC_SOURCE_DIR) + "/cases/shapes/convex_polyhedron.toml";
  const auto run =
      testing_support::sphfrac({"run", scene, "--set", "time.end=2e-6", "--set", "spacing=0.004", "--set",
                                "bodies.0.center=[0, 0.025, 0]", "-o", dir.string(), "-q", "--threads", "1"});
  ASSERT_EQ(run.code, 0) << run.output;
  const auto files =
      analysis::write_snapshot_pictures((dir / "convex_polyhedron.h5").string(), dir / "pictures", {});
  std::vector<std::string> names;
  for (const auto& f : files) {
    names.push_back(f.filename().string());
    EXPECT_GT(std::filesystem::file_size(f), 5000u) << f;
  }
  EXPECT_EQ(files.size(), 6u);  // von Mises, damage, speed; each a slice and a projection
  EXPECT_NE(std::find(names.begin(), names.end(), "convex_polyhedron_damage_slice_0002us.png"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "convex_polyhedron_damage_projection_0002us.png"),
            names.end());
}

}  // namespace
