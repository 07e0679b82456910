// Solver throughput on the paper disc with all of its physics on, at three resolutions:
// particle-steps per second, pair interactions per second, and the split of a step by part.
// Steps are taken from the start of the impact (contact and damage active), 1 and 2 threads.
// Each size times a fixed window of steps (see register_size below).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "bench/pass_model.hpp"
#include "sim/build.hpp"
#include "sim/scene/scene_toml.hpp"

namespace {

const std::string kDisc = std::string(SPHFRAC_SOURCE_DIR) + "/cases/paper/disc.toml";
// The 3D peer rock at its own spacing (about 20,000 particles; its centre is set for that spacing).
const std::string kSphere = std::string(SPHFRAC_SOURCE_DIR) + "/bench/peers/sphere.toml";

template <int D>
void time_steps(benchmark::State& state, const sim::Scene& scene, int threads) {
  auto solver = sim::build_solver<D>(scene);
  solver->set_threads(threads);                 // the count asked for, not the tuner's choice
  for (int k = 0; k < 20; ++k) solver->step();  // into contact
  const auto before = solver->time_by_part();
  std::int64_t steps = 0;
  std::vector<bench::PassWork> work;  // summed over the timed steps
  for (auto _ : state) {
    solver->step();
    ++steps;
    const auto now = bench::pass_work(*solver);
    if (work.empty())
      for (const auto& w : now) work.push_back({w.part});
    for (std::size_t q = 0; q < now.size(); ++q) {
      work[q].flops += now[q].flops;
      work[q].bytes += now[q].bytes;
    }
  }
  const double n = double(solver->particles().size());
  state.counters["particles"] = n;
  state.counters["particle_steps/s"] = benchmark::Counter(n * double(steps), benchmark::Counter::kIsRate);
  state.counters["pairs/s"] =
      benchmark::Counter(double(solver->pairs().pairs()) * double(steps), benchmark::Counter::kIsRate);
  const auto& nl = solver->pairs();
  state.counters["bytes/particle"] = double(solver->particles().bytes() + nl.bytes()) / n;
  const auto after = solver->time_by_part();
  double total = 0;
  for (std::size_t q = 0; q < after.size(); ++q) total += after[q].second - before[q].second;
  for (std::size_t q = 0; q < after.size(); ++q)
    state.counters["%" + after[q].first] = 100 * (after[q].second - before[q].second) / total;
  for (const auto& w : work) {  // per step, for the roofline
    state.counters["flops:" + w.part] = w.flops / double(steps);
    state.counters["bytes:" + w.part] = w.bytes / double(steps);
  }
  omp_set_num_threads(omp_get_num_procs());
}

void BM_PaperDiscStep(benchmark::State& state) {
  const int threads = int(state.range(1));
  omp_set_num_threads(threads);
  time_steps<2>(state, sim::load_scene(kDisc, {"target_count=" + std::to_string(state.range(0))}), threads);
}

void BM_SphereStep(benchmark::State& state) {
  const int threads = int(state.range(0));
  omp_set_num_threads(threads);
  time_steps<3>(state, sim::load_scene(kSphere), threads);
}

// A fixed window of steps per size (not Google Benchmark's "as many as fit in min_time"): the state
// evolves step by step (the disc fragments, the pair count falls), so 1 and 2 threads, and every
// repetition, must time the same steps to be comparable.
void register_size(long particles, int steps) {
  benchmark::RegisterBenchmark("BM_PaperDiscStep", BM_PaperDiscStep)
      ->Args({particles, 1})
      ->Args({particles, 2})
      ->ArgNames({"particles", "threads"})
      ->Iterations(steps)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}
const int kRegistered = (register_size(2029, 400), register_size(20000, 40), register_size(80000, 12), 0);
BENCHMARK(BM_SphereStep)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
