// The thread tuner on made-up step times: it must settle on the faster count, leave a count that
// became slow (another process took the second core), and never move when pinned.
#include <gtest/gtest.h>

#include <functional>

#include "sim/core/thread_tuner.hpp"

namespace {

/// Runs `steps` steps whose wall time is cost(threads, step); returns the share run threaded.
double threaded_share(sim::ThreadTuner& tuner, int steps, const std::function<double(int, int)>& cost,
                      int from = 0) {
  int threaded = 0;
  for (int k = from; k < from + steps; ++k) {
    threaded += tuner.threads() > 1;
    tuner.record(cost(tuner.threads(), k));
  }
  return double(threaded) / steps;
}

TEST(ThreadTuner, KeepsTwoThreadsWhenTheyAreFaster) {
  sim::ThreadTuner tuner(0, 2);
  EXPECT_GT(threaded_share(tuner, 4000, [](int t, int) { return t == 2 ? 0.6e-3 : 1e-3; }), 0.9);
}

TEST(ThreadTuner, FallsBackToOneThreadWhenTwoAreSlower) {
  sim::ThreadTuner tuner(0, 2);
  // Two threads 5x slower, as with the other core busy: the probes cost a few per cent at most.
  EXPECT_LT(threaded_share(tuner, 4000, [](int t, int) { return t == 2 ? 5e-3 : 1e-3; }), 0.05);
}

TEST(ThreadTuner, LeavesTwoThreadsSoonAfterTheOtherCoreIsTaken) {
  sim::ThreadTuner tuner(0, 2);
  // Idle machine for 1,000 steps, then another process takes a core.
  auto cost = [](int t, int k) { return t == 1 ? 1e-3 : (k < 1000 ? 0.6e-3 : 5e-3); };
  threaded_share(tuner, 1000, cost);
  ASSERT_EQ(tuner.threads(), 2);
  int k = 1000;
  while (tuner.threads() == 2 && k < 1100) tuner.record(cost(tuner.threads(), k++));
  EXPECT_LT(k, 1000 + 20) << "still on two threads";
  // ... and goes back once the machine is idle again: within the longest probe interval, however
  // long the load lasted.
  threaded_share(tuner, 10000, cost, 1100);
  auto idle = [](int t, int) { return t == 2 ? 0.6e-3 : 1e-3; };
  threaded_share(tuner, 2100, idle);
  EXPECT_GT(threaded_share(tuner, 2000, idle), 0.9);
}

TEST(ThreadTuner, PinnedCountNeverChanges) {
  sim::ThreadTuner tuner(2, 2);
  EXPECT_EQ(threaded_share(tuner, 2000, [](int t, int) { return t == 2 ? 5e-3 : 1e-3; }), 1.0);
  tuner.pin(1);
  EXPECT_EQ(threaded_share(tuner, 2000, [](int t, int) { return t == 2 ? 0.1e-3 : 1e-3; }), 0.0);
}

TEST(ThreadTuner, OneAvailableThreadIsNeverProbed) {
  sim::ThreadTuner tuner(0, 1);
  EXPECT_EQ(threaded_share(tuner, 2000, [](int, int) { return 1e-3; }), 0.0);
}

}  // namespace
