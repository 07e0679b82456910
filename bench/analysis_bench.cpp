// Fragment labelling at scale: the target is 1,000,000 particles in a few seconds.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "analysis/graph/fragment_graph.hpp"
#include "analysis/report/analysis_result.hpp"

namespace {

// An n x n square (dim 2) or n x n x n cubic (dim 3) lattice with half of the particles fully
// damaged: many fragments.
analysis::ParticleSet damaged_lattice(int n, bool with_spacing, int dim = 2) {
  analysis::ParticleSet p;
  p.dim = dim;
  const double dx = 0.002;
  if (with_spacing) p.spacing = dx;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < (dim == 3 ? n : 1); ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        p.id.push_back(std::int64_t(p.x.size()));
        p.x.emplace_back(i * dx, j * dx, k * dx);
        p.v.emplace_back(0.0, -100.0, 0.0);
        p.mass.push_back(std::pow(dx, dim) * 2300.0);
        p.damage.push_back(u(rng) < 0.5 ? 1.0 : 0.0);
      }
  return p;
}

void label(benchmark::State& state, const analysis::ParticleSet& p) {
  int count = 0;
  for (auto _ : state) {
    const auto labels = analysis::label_fragments(p);
    count = labels.count;
    benchmark::DoNotOptimize(labels.label.data());
  }
  state.counters["particles"] = double(p.size());
  state.counters["fragments"] = count;
}

void BM_LabelFragments(benchmark::State& state) {
  label(state, damaged_lattice(int(state.range(0)), state.range(1) != 0));
}
// range(0) = lattice side, range(1) = 1 if the spacing is known, 0 to estimate it (kd-tree).
BENCHMARK(BM_LabelFragments)->Args({1000, 1})->Args({1000, 0})->Unit(benchmark::kMillisecond)->Iterations(3);
// 10^7 particles (issue 15: the analysis of a multi-process run's snapshot on one node, target
// under 20 s; 2D lattice, 4 neighbours within 1.5 dx): about 1 GB, one iteration.
BENCHMARK(BM_LabelFragments)->Args({3163, 1})->Unit(benchmark::kMillisecond)->Iterations(1);

// The same at 10^7 particles in 3D: a 216^3 cubic lattice, 6 neighbours within 1.5 dx.
void BM_LabelFragments3D(benchmark::State& state) {
  label(state, damaged_lattice(int(state.range(0)), true, 3));
}
BENCHMARK(BM_LabelFragments3D)->Arg(216)->Unit(benchmark::kMillisecond)->Iterations(1);

// The whole snapshot analysis: labels, per-fragment properties and hulls, statistics.
void BM_Analyze(benchmark::State& state) {
  const auto p = damaged_lattice(int(state.range(0)), true);
  for (auto _ : state) {
    const auto r = analysis::analyze(p);
    benchmark::DoNotOptimize(r.rock.fragment_count);
  }
  state.counters["particles"] = double(p.size());
}
BENCHMARK(BM_Analyze)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
