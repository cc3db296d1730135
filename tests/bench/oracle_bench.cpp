// SPDX-License-Identifier: AGPL-3.0-or-later
// Global oracle speed (paper §2.2): greedy (lazy, band-local updates) and magnitude orders over
// every detail coefficient of the real DEM and MRI volume, in coefficients per second.
// Run: build/bin/oracle_bench [--benchmark_filter=Dem]
#include "splinewave/grid/fill_no_data.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/oracle/greedy_oracle.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

namespace {

using namespace splinewave;

struct Prepared {
  wavelet::TransformPlan plan;
  wavelet::Pyramid pyramid;
};

/// The sample file transformed with cubic wavelets (values normalised to [0, 1]); cached.
const Prepared* prepared(const std::string& relative) {
  static std::map<std::string, Prepared> cache;
  const auto it = cache.find(relative);
  if (it != cache.end()) return &it->second;
  const std::string path = std::string(SPLINEWAVE_SAMPLE_DATA_DIR) + "/" + relative;
  if (!std::filesystem::exists(path)) return nullptr;
  grid::Grid g = io::readGrid(path);
  grid::fillNoData(g);
  const auto [lo, hi] = std::minmax_element(g.values.begin(), g.values.end());
  const double offset = *lo, scale = *hi > *lo ? 1.0 / (*hi - *lo) : 1.0;
  grid::NdArray samples(g.dims);
  for (std::size_t i = 0; i < samples.size(); ++i) samples.data[i] = (g.values[i] - offset) * scale;
  Prepared p;
  p.plan = wavelet::planTransform(g.dims, 4);
  p.pyramid = wavelet::forwardTransform(samples, p.plan);
  return &cache.emplace(relative, std::move(p)).first->second;
}

template <class Oracle>
void runOracle(benchmark::State& state, const std::string& relative, Oracle oracle) {
  const Prepared* p = prepared(relative);
  if (!p) {
    state.SkipWithError(("missing sample data " + relative).c_str());
    return;
  }
  std::size_t rejected = 0;
  for (auto _ : state) {
    const oracle::RejectionOrder order = oracle(p->pyramid);
    rejected = order.size();
    benchmark::DoNotOptimize(order.cumulativeError.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(rejected));
  state.counters["coefficients"] = double(p->plan.layout.coefficientCount());
  state.counters["levels"] = p->plan.layout.levels;
}

const char* kDem = "terrain/jacksboro_fault_dem.tif";
const char* kMri = "volume/colin27_t1_1mm.nii.gz";

void GreedyDem(benchmark::State& s) { runOracle(s, kDem, [](const auto& p) { return oracle::greedyOrder(p); }); }
void MagnitudeDem(benchmark::State& s) { runOracle(s, kDem, [](const auto& p) { return oracle::magnitudeOrder(p); }); }
void GreedyMri(benchmark::State& s) { runOracle(s, kMri, [](const auto& p) { return oracle::greedyOrder(p); }); }
void MagnitudeMri(benchmark::State& s) { runOracle(s, kMri, [](const auto& p) { return oracle::magnitudeOrder(p); }); }

BENCHMARK(GreedyDem)->Unit(benchmark::kMillisecond);
BENCHMARK(MagnitudeDem)->Unit(benchmark::kMillisecond);
BENCHMARK(GreedyMri)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(MagnitudeMri)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
