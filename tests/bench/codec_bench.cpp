// SPDX-License-Identifier: AGPL-3.0-or-later
// Speed of the §3.2 coefficient coder and the §3.3 double coder. Items = coefficients / doubles.
#include <benchmark/benchmark.h>

#include <random>

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/codec/double_coder.hpp"

namespace {

using namespace splinewave::codec;

/// n quantized coefficients, a fraction `density` nonzero with magnitudes up to 2^bits.
std::vector<std::int32_t> sparseCoefficients(std::size_t n, double density, int bits) {
  std::mt19937_64 rng(42);
  std::bernoulli_distribution nonzero(density);
  std::vector<std::int32_t> values(n, 0);
  for (auto& v : values) {
    if (!nonzero(rng)) continue;
    const auto magnitude = static_cast<std::int32_t>(1 + rng() % (std::uint64_t{1} << bits));
    v = (rng() & 1) ? -magnitude : magnitude;
  }
  return values;
}

void decodeArgs(benchmark::internal::Benchmark* b) {
  // density in per mille, magnitude bits
  for (int perMille : {10, 50, 200, 1000}) b->Args({perMille, 8});
}

void BM_DecodeChannel(benchmark::State& state) {
  const auto values =
      sparseCoefficients(1 << 22, static_cast<double>(state.range(0)) / 1000.0,
                         static_cast<int>(state.range(1)));
  SymbolHistogram histogram{};
  accumulateHistogram(values, histogram);
  const HuffmanTable table = buildTable(histogram);
  const auto bytes = encodeChannel(table, values);
  std::vector<std::int32_t> out;
  for (auto _ : state) {
    const Status status = decodeChannel(table, bytes, values.size(), out);
    if (!status.ok) state.SkipWithError(status.message.c_str());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(values.size()));
  state.counters["bits/coef"] = static_cast<double>(bytes.size() * 8) / static_cast<double>(values.size());
}
BENCHMARK(BM_DecodeChannel)->Apply(decodeArgs)->Unit(benchmark::kMillisecond);

void BM_EncodeChannel(benchmark::State& state) {
  const auto values =
      sparseCoefficients(1 << 22, static_cast<double>(state.range(0)) / 1000.0,
                         static_cast<int>(state.range(1)));
  for (auto _ : state) {
    SymbolHistogram histogram{};
    accumulateHistogram(values, histogram);
    const HuffmanTable table = buildTable(histogram);
    auto bytes = encodeChannel(table, values);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(values.size()));
}
BENCHMARK(BM_EncodeChannel)->Apply(decodeArgs)->Unit(benchmark::kMillisecond);

void BM_DecodeDoubles(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> step(0.0, 1.0);
  std::vector<double> values(1 << 18);
  double x = 0;
  for (auto& v : values) v = x += step(rng);
  const auto bytes = encodeDoubles(values);
  std::vector<double> out;
  for (auto _ : state) {
    const Status status = decodeDoubles(bytes, values.size(), out);
    if (!status.ok) state.SkipWithError(status.message.c_str());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(values.size()));
  state.counters["bytes/double"] = static_cast<double>(bytes.size()) / static_cast<double>(values.size());
}
BENCHMARK(BM_DecodeDoubles)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
