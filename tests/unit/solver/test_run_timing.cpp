// The run's wall time split by what it did (start-up, steps, frames, rows, restart data): the parts
// are measured, add up to no more than the whole, and the solver's split counts the steps alone.
// scripts/performance.sh sets a frame's cost against a step's from these numbers.
#include <gtest/gtest.h>

#include <numeric>

#include "sim/run.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/temp_dir_test.hpp"

namespace {
using namespace testing_support;

class RunTiming : public TempDirTest {
 protected:
  RunTiming() : TempDirTest("sphfrac_run_timing_") {}
};

TEST_F(RunTiming, WallTimeSplitsIntoStartUpStepsAndOutput) {
  auto body = disc(0, 0.03, 0.02);
  body.velocity = {0, -10, 0};
  auto scene = elastic_scene(0.002, kElasticTerms, {body});
  scene.time.end = 2e-5;
  scene.output.every = 4e-6;  // frames at 0, 4, ..., 20 us
  scene.output.dir = dir_.string();
  scene.output.name = "timing";
  scene.source = "timing.toml";
  sim::RunOptions opt;
  opt.checkpoint_every = 0;  // restart data after every step, so that it is timed too
  const auto s = sim::run_scene(scene, opt);

  EXPECT_EQ(s.frames, 6);
  EXPECT_GT(s.steps, 10);
  EXPECT_GT(s.setup_seconds, 0);
  EXPECT_GT(s.step_seconds, 0);
  EXPECT_GT(s.frame_seconds, 0);
  EXPECT_GT(s.row_seconds, 0);
  EXPECT_GT(s.checkpoint_seconds, 0);
  EXPECT_LE(s.setup_seconds + s.step_seconds + s.frame_seconds + s.row_seconds + s.checkpoint_seconds,
            s.wall_seconds);
  // The solver's parts and its health checks happen inside the steps: the set-up's first
  // neighbour search and forces are not counted again.
  const double parts = std::accumulate(s.time_by_part.begin(), s.time_by_part.end(), 0.0,
                                       [](double sum, const auto& part) { return sum + part.second; });
  EXPECT_GT(parts, 0);
  EXPECT_GE(s.health_seconds, 0);
  EXPECT_LE(parts + s.health_seconds, s.step_seconds);
}

}  // namespace
