#pragma once
// Chooses the OpenMP thread count of each step by measuring. Results do not depend on it (every
// sweep is a gather, every sum over particles serial: tests/unit/solver/test_thread_independence),
// so the choice is free to follow the machine: on an idle machine two threads roughly halve a step,
// but when another process holds the second core, every barrier waits for a descheduled thread and
// a step takes several times longer than on one thread. The tuner runs a short window of steps on
// each candidate count, keeps the faster, and probes the other again now and then (less often each
// time it loses), so a run recovers when the machine's load changes.
#include <omp.h>

#include <algorithm>
#include <cstdint>

namespace sim {

/// Runs the OpenMP regions started in its scope on `threads` threads, and puts the caller's
/// setting back at the end (also when an exception leaves the scope).
class ScopedThreads {
 public:
  explicit ScopedThreads(int threads) : before_(omp_get_max_threads()) { omp_set_num_threads(threads); }
  ~ScopedThreads() { omp_set_num_threads(before_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int before_;
};

class ThreadTuner {
 public:
  /// `fixed` > 0 pins the count; 0 chooses between 1 and `most` (default: the OpenMP maximum,
  /// OMP_NUM_THREADS or all cores).
  explicit ThreadTuner(int fixed = 0, int most = omp_get_max_threads()) : available_(std::max(1, most)) {
    pin(fixed);
  }
  void pin(int fixed) {
    fixed_ = fixed;
    most_ = fixed > 0 ? fixed : available_;
    current_ = most_;
    phase_ = Phase::measure_current;
    window_steps_ = 0;
    window_seconds_ = 0;
    ran_ = 0;
  }
  /// Threads for the next step.
  int threads() const { return current_; }
  /// Steps run on more than one thread so far (for the run summary).
  std::int64_t parallel_steps() const { return parallel_steps_; }

  /// The wall time the step on threads() took.
  void record(double seconds) {
    if (current_ > 1) ++parallel_steps_;
    if (fixed_ > 0 || most_ == 1) return;
    if (skip_ > 0) {  // the first steps after a switch pay for waking threads and cold caches
      --skip_;
      return;
    }
    window_seconds_ += seconds;
    if (++window_steps_ < kWindow) return;
    const double mean = window_seconds_ / window_steps_;
    window_steps_ = 0;
    window_seconds_ = 0;
    switch (phase_) {
      case Phase::measure_current:  // then try the other count
        mean_current_ = mean;
        probe();
        break;
      case Phase::measure_other:
        if (mean < kBetter * mean_current_) {
          reference_ = mean;  // the other count won: keep it, probe again soon
          run_steps_ = kFirstRun;
        } else {
          reference_ = mean_current_;  // lost: go back, probe it less often
          switch_to(other());
          run_steps_ = std::min(2 * run_steps_, kLongestRun);
        }
        phase_ = Phase::run;
        ran_ = 0;
        break;
      case Phase::run:
        // Probe when it is time, or at once when steps became much slower (the load changed).
        ran_ += kWindow;
        if (const bool slowed = mean > kWorse * reference_; slowed || ran_ >= run_steps_) {
          if (slowed) run_steps_ = kFirstRun;
          mean_current_ = mean;
          probe();
        }
        break;
    }
  }

 private:
  enum class Phase { measure_current, measure_other, run };
  static constexpr int kWindow = 8;         ///< steps measured per candidate
  static constexpr int kFirstRun = 256;     ///< steps before the next probe
  static constexpr int kLongestRun = 2048;  ///< probes at least this often
  static constexpr double kBetter = 0.95;   ///< the other count must be 5 % faster to win
  static constexpr double kWorse = 1.5;     ///< this much slower than when chosen: probe now
  int other() const { return current_ == 1 ? most_ : 1; }
  void probe() {
    switch_to(other());
    phase_ = Phase::measure_other;
  }
  void switch_to(int threads) {
    current_ = threads;
    skip_ = 1;
  }

  int available_ = 1, fixed_ = 0, most_ = 1, current_ = 1;
  Phase phase_ = Phase::measure_current;
  int window_steps_ = 0, skip_ = 0, run_steps_ = kFirstRun, ran_ = 0;
  double window_seconds_ = 0, mean_current_ = 0, reference_ = 0;
  std::int64_t parallel_steps_ = 0;
};

}  // namespace sim
