// SPDX-License-Identifier: AGPL-3.0-or-later
// Cubic decomposition (samples → pyramid: pad, interpolate, decompose) and reconstruction
// (pyramid → samples) throughput on 2-D and 3-D grids. Linear time means bytes/s stays flat
// across sizes. Run: build/bin/wavelet_bench --benchmark_counters_tabular=true
#include "splinewave/util/allocator_tuning.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace splinewave;

namespace {

grid::NdArray smoothField(const std::vector<std::size_t>& dims) {
  grid::NdArray a(dims);
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::size_t rest = i;
    double s = 0.0;
    for (std::size_t ax = 0; ax < dims.size(); ++ax) {
      s += std::sin(0.05 * double(rest % dims[ax]) * double(ax + 1));
      rest /= dims[ax];
    }
    a.data[i] = s;
  }
  return a;
}

std::vector<std::size_t> dimsFor(const benchmark::State& state) {
  std::vector<std::size_t> dims(std::size_t(state.range(1)), std::size_t(state.range(0)));
  return dims;
}

void BM_Decompose(benchmark::State& state) {
  const auto dims = dimsFor(state);
  const auto plan = wavelet::planTransform(dims, 4);
  const auto samples = smoothField(dims);
  for (auto _ : state) {
    auto pyr = wavelet::forwardTransform(samples, plan);
    benchmark::DoNotOptimize(pyr.coarse.data.data());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(samples.size() * sizeof(double)));
  state.counters["ns_per_sample"] = benchmark::Counter(double(samples.size()) * 1e-9,
                                                       benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Reconstruct(benchmark::State& state) {
  const auto dims = dimsFor(state);
  const auto plan = wavelet::planTransform(dims, 4);
  const auto samples = smoothField(dims);
  const auto pyr = wavelet::forwardTransform(samples, plan);
  for (auto _ : state) {
    auto out = wavelet::inverseTransform(pyr, plan, plan.layout.levels);
    benchmark::DoNotOptimize(out.data.data());
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(samples.size() * sizeof(double)));
  state.counters["ns_per_sample"] = benchmark::Counter(double(samples.size()) * 1e-9,
                                                       benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {257, 513, 1025, 2049, 4097}) b->Args({n, 2});
  for (int n : {65, 129, 257}) b->Args({n, 3});
  b->Unit(benchmark::kMillisecond); // CPU time: the rates are per core
}

} // namespace

BENCHMARK(BM_Decompose)->Apply(sizes);
BENCHMARK(BM_Reconstruct)->Apply(sizes);
int main(int argc, char** argv) {
  splinewave::util::tuneAllocator(argv); // as the splinewave executables do (re-executes once)
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
