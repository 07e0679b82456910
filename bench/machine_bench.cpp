// The machine's two roofs for the roofline of docs/performance.md, on 1 and 2 threads:
// - memory bandwidth: a STREAM triad a = b + s c over three arrays of 128 MiB each (far beyond
//   any cache), counted as STREAM does, 24 bytes an element;
// - arithmetic: independent multiply-add chains in double precision, compiled with the build's
//   flags (the portable x86-64 build: SSE2, two doubles a vector, no fused multiply-add). The
//   chains are many enough to hide the latency of both units, so this is the rate the portable
//   build can reach at best, not the CPU's AVX peak.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstddef>
#include <vector>

namespace {

constexpr std::size_t kTriadElements = std::size_t{1} << 24;

void BM_StreamTriad(benchmark::State& state) {
  const int threads = int(state.range(0));
  omp_set_num_threads(threads);
  std::vector<double> a(kTriadElements), b(kTriadElements), c(kTriadElements);
  const auto n = static_cast<long>(kTriadElements);
#pragma omp parallel for schedule(static)  // first touch by the thread that will stream the page
  for (long i = 0; i < n; ++i) a[i] = 0.0, b[i] = 1.0, c[i] = 2.0;
  const double s = 3.0;
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["bytes/s"] =
      benchmark::Counter(24.0 * double(n) * double(state.iterations()), benchmark::Counter::kIsRate);
  omp_set_num_threads(omp_get_num_procs());
}

// 24 chains: 12 SSE2 registers, enough to keep both the multiply and the add unit busy through
// their latency; more would spill to the stack.
constexpr int kChains = 24;
constexpr long kRounds = 1 << 22;

void BM_MultiplyAdd(benchmark::State& state) {
  const int threads = int(state.range(0));
  omp_set_num_threads(threads);
  for (auto _ : state) {
#pragma omp parallel
    {
      double x[kChains];
      for (int k = 0; k < kChains; ++k) x[k] = 1.0 + 1e-3 * k;
      const double m = 0.999999, d = 1e-6;  // a fixed point near 1: no overflow, no denormals
      for (long r = 0; r < kRounds; ++r)
        for (int k = 0; k < kChains; ++k) x[k] = x[k] * m + d;
      benchmark::DoNotOptimize(x);
    }
  }
  state.counters["flops/s"] = benchmark::Counter(
      2.0 * kChains * double(kRounds) * threads * double(state.iterations()), benchmark::Counter::kIsRate);
  omp_set_num_threads(omp_get_num_procs());
}

BENCHMARK(BM_StreamTriad)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MultiplyAdd)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
