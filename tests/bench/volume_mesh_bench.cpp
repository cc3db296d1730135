// SPDX-License-Identifier: AGPL-3.0-or-later
// Volume meshing on the real MRI (paper §4.2, §6 Fig. 19): progressive octree refinement per
// arriving channel, and tetrahedralization of the kept vertices with TetGen (exact and
// jittered) against the conforming octree split; plus TetGen on a bare 65³ grid.
// Paper settings: 20 % of the coefficients (KeepFraction 0.2), ε0 = 0.1 of the value range
// with ε(s) = ε0 · e^(M−s). Each benchmark runs once (one core); a markdown table follows.
// Run: build/bin/volume_mesh_bench [--eps=0.1] [--benchmark_filter=Split]
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/mesh/octree_refiner.hpp"
#include "splinewave/mesh/octree_tet_split.hpp"
#include "splinewave/mesh/tetgen_tetrahedralize.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/util/allocator_tuning.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace splinewave;
using Clock = std::chrono::steady_clock;

double g_eps = 0.1;
std::vector<std::string> g_rows;
bool g_mriUsed = false; ///< set once the MRI was prepared

double ms(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
/// Process CPU time in ms (single-threaded work: the machine is shared, wall time is noisy).
double cpuMs() { return 1000.0 * double(std::clock()) / CLOCKS_PER_SEC; }

/// The MRI compressed at the paper's settings and decoded (cached).
struct Prepared {
  std::unique_ptr<stream::StreamDecoder> decoder;
  std::size_t bytes = 0;
  double range = 0;
};

const Prepared* prepared() {
  g_mriUsed = true;
  static Prepared p;
  static bool tried = false;
  if (tried) return p.decoder ? &p : nullptr;
  tried = true;
  const std::string path = std::string(SPLINEWAVE_SAMPLE_DATA_DIR) + "/volume/colin27_t1_1mm.nii.gz";
  if (!std::filesystem::exists(path)) return nullptr;
  const grid::Grid g = io::readGrid(path);
  compress::CompressSettings cs;
  cs.target = compress::TargetKind::KeepFraction;
  cs.targetValue = 0.2;
  const auto bytes = compress::compressGrid(g, cs);
  p.decoder = std::make_unique<stream::StreamDecoder>();
  p.decoder->feed(bytes);
  p.bytes = bytes.size();
  p.range = p.decoder->header().valueMax - p.decoder->header().valueMin;
  return &p;
}

/// Progressive refinement of the decoded MRI, one step per channel (ε0 relative to the range);
/// with \p record, one table row per channel.
std::unique_ptr<mesh::OctreeRefiner> runProgressive(const Prepared& p, bool record) {
  mesh::OctreeRefineSettings s;
  s.epsilon = g_eps;
  s.relativeEpsilon = true;
  s.valueRange = p.range;
  const auto& plan = p.decoder->plan();
  auto r = std::make_unique<mesh::OctreeRefiner>(plan.sampleDims, plan.layout.levels, s);
  for (std::size_t c = 1; c <= p.decoder->channelsDecoded(); ++c) {
    const auto t0 = Clock::now();
    const auto field = p.decoder->field(c);
    const double fieldMs = ms(t0);
    const double c0 = cpuMs();
    const auto rep = r->addLevel(field);
    const double cpu = cpuMs() - c0;
    if (!record) continue;
    char row[300];
    std::snprintf(row, sizeof row,
                  "| refine channel %zu (level %d) | ε = %.3g | %zu leaves, %zu kept | %.0f ms CPU (wall: lattice %.1f + "
                  "refine %.1f ms; decoder.field %.0f ms more) |",
                  c, rep.level, rep.epsilon, rep.leaves, rep.keptVertices, cpu, rep.evaluateMs, rep.refineMs, fieldMs);
    g_rows.push_back(row);
  }
  return r;
}

/// The refiner after all channels; cached.
const mesh::OctreeRefiner* refined(bool record = false) {
  static std::unique_ptr<mesh::OctreeRefiner> r;
  if (r) return r.get();
  const Prepared* p = prepared();
  if (!p) return nullptr;
  r = runProgressive(*p, record);
  return r.get();
}

void progressiveRefinement(benchmark::State& state) {
  prepared(); // compression and decoding are not part of this benchmark
  for (auto _ : state) {
    const mesh::OctreeRefiner* r = refined(true);
    if (!r) {
      state.SkipWithError("missing sample data volume/colin27_t1_1mm.nii.gz");
      return;
    }
    state.counters["kept"] = double(r->tree().keptCount());
  }
}

void report(const char* method, const mesh::TetMesh& m, double t, double cpu, const std::string& extra) {
  // Validity: every volume positive, and their sum against the box (N0 − 1)(N1 − 1)(N2 − 1).
  double minVolume = 1e300;
  std::array<double, 3> hi{0, 0, 0};
  for (std::size_t i = 0; i < m.tetCount(); ++i) minVolume = std::min(minVolume, mesh::signedVolume(m, i));
  for (const auto& p : m.points)
    for (int k = 0; k < 3; ++k) hi[std::size_t(k)] = std::max(hi[std::size_t(k)], p[std::size_t(k)]);
  const double box = hi[0] * hi[1] * hi[2];
  char row[400];
  std::snprintf(row, sizeof row,
                "| %s | %zu points | %zu tetrahedra (min volume %.3g, total / box − 1 = %.1e) | %.0f ms CPU (%.0f ms wall) %s|",
                method, m.pointCount(), m.tetCount(), minVolume, mesh::totalVolume(m) / box - 1, cpu, t, extra.c_str());
  g_rows.push_back(row);
}

const char* perturbationName(mesh::TetgenPerturbation p) {
  return p == mesh::TetgenPerturbation::None ? "exact" : p == mesh::TetgenPerturbation::Jitter ? "jittered" : "weighted";
}

void tetgenMri(benchmark::State& state, mesh::TetgenPerturbation perturbation) {
  const mesh::OctreeRefiner* r = refined();
  if (!r) {
    state.SkipWithError("missing sample data");
    return;
  }
  for (auto _ : state) {
    mesh::TetgenOptions o;
    o.perturbation = perturbation;
    mesh::TetgenReport rep;
    const auto t0 = Clock::now();
    const double c0 = cpuMs();
    const mesh::TetMesh m = mesh::tetgenTetrahedralize(*r, o, &rep);
    const double t = ms(t0), cpu = cpuMs() - c0;
    char name[64], extra[160];
    std::snprintf(name, sizeof name, "MRI TetGen, %s", perturbationName(perturbation));
    std::snprintf(extra, sizeof extra, "(TetGen %.0f ms, %zu flat dropped, %zu points unused) ", rep.tetgenMs, rep.droppedFlat,
                  rep.unusedPoints);
    report(name, m, t, cpu, extra);
    state.counters["tets"] = double(m.tetCount());
  }
}

void splitMri(benchmark::State& state) {
  const mesh::OctreeRefiner* r = refined();
  if (!r) {
    state.SkipWithError("missing sample data");
    return;
  }
  for (auto _ : state) {
    mesh::OctreeTetSplitReport rep;
    const auto t0 = Clock::now();
    const double c0 = cpuMs();
    const mesh::TetMesh m = mesh::octreeTetSplit(*r, &rep);
    const double t = ms(t0), cpu = cpuMs() - c0;
    char extra[160];
    std::snprintf(extra, sizeof extra, "(balance %.0f ms, %zu balance splits, %zu Steiner points) ", rep.balanceMs,
                  rep.balanceSplits, rep.steinerPoints);
    report("MRI octree split", m, t, cpu, extra);
    state.counters["tets"] = double(m.tetCount());
  }
}

void oneShotMri(benchmark::State& state, mesh::OneShotCheck check) {
  const Prepared* p = prepared();
  if (!p) {
    state.SkipWithError("missing sample data");
    return;
  }
  const auto field = p->decoder->field(p->decoder->channelsDecoded());
  for (auto _ : state) {
    mesh::OctreeRefineSettings s;
    s.epsilon = g_eps;
    s.relativeEpsilon = true;
    s.valueRange = p->range;
    const auto& plan = p->decoder->plan();
    mesh::OctreeRefiner r(plan.sampleDims, plan.layout.levels, s);
    const double c0 = cpuMs();
    const auto rep = r.refineOneShot(field, check);
    const double refineCpu = cpuMs() - c0;
    const double c1 = cpuMs();
    const mesh::TetMesh m = mesh::octreeTetSplit(r);
    const double splitCpu = cpuMs() - c1;
    char row[300];
    std::snprintf(row, sizeof row,
                  "| one-shot, %s check | ε = %.3g | %zu kept → split %zu points, %zu tetrahedra | refine %.0f ms CPU, split %.0f "
                  "ms CPU |",
                  check == mesh::OneShotCheck::PiecewiseLinear ? "piecewise-linear (guaranteed)" : "trilinear all-samples",
                  rep.epsilon, rep.keptVertices, m.pointCount(), m.tetCount(), refineCpu, splitCpu);
    g_rows.push_back(row);
  }
}

void tetgenGrid(benchmark::State& state, mesh::TetgenPerturbation perturbation) {
  for (auto _ : state) {
    std::vector<std::array<double, 3>> pts;
    std::vector<double> vals;
    for (int z = 0; z < 65; ++z)
      for (int y = 0; y < 65; ++y)
        for (int x = 0; x < 65; ++x) pts.push_back({double(x), double(y), double(z)}), vals.push_back(0);
    mesh::TetgenOptions o;
    o.perturbation = perturbation;
    mesh::TetgenReport rep;
    const auto t0 = Clock::now();
    const double c0 = cpuMs();
    const mesh::TetMesh m = mesh::tetgenTetrahedralize(pts, vals, o, &rep);
    const double cpu = cpuMs() - c0;
    char name[64], extra[160];
    std::snprintf(name, sizeof name, "65³ grid TetGen, %s", perturbationName(perturbation));
    std::snprintf(extra, sizeof extra, "(TetGen %.0f ms, %zu flat dropped, %zu points unused) ", rep.tetgenMs, rep.droppedFlat,
                  rep.unusedPoints);
    report(name, m, ms(t0), cpu, extra);
  }
}

void summary() {
  if (const Prepared* p = g_mriUsed ? prepared() : nullptr) {
    char row[200];
    std::snprintf(row, sizeof row, "MRI 181×217×181, KeepFraction 0.2 → %zu bytes, M = %d, ε0 = %g × range (%g)", p->bytes,
                  p->decoder->plan().layout.levels, g_eps, p->range);
    std::printf("\n%s\n\n", row);
  }
  std::printf("| step | setting | result | time |\n| --- | --- | --- | --- |\n");
  for (const auto& r : g_rows) std::printf("%s\n", r.c_str());
}

} // namespace

int main(int argc, char** argv) {
  util::tuneAllocator(argv);
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--eps=", 6) == 0)
      g_eps = std::atof(argv[i] + 6);
    else
      args.push_back(argv[i]);
  }
  int n = int(args.size());
  benchmark::RegisterBenchmark("MriProgressiveRefine", progressiveRefinement)->Iterations(1)->Unit(benchmark::kMillisecond);
  using P = mesh::TetgenPerturbation;
  for (P p : {P::None, P::Jitter, P::Weights})
    benchmark::RegisterBenchmark((std::string("MriTetgen_") + perturbationName(p)).c_str(), tetgenMri, p)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("MriOctreeSplit", splitMri)->Iterations(1)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("MriOneShotTrilinear", oneShotMri, mesh::OneShotCheck::AllSamples)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("MriOneShotPiecewiseLinear", oneShotMri, mesh::OneShotCheck::PiecewiseLinear)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  for (P p : {P::None, P::Jitter, P::Weights})
    benchmark::RegisterBenchmark((std::string("Grid65Tetgen_") + perturbationName(p)).c_str(), tetgenGrid, p)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  summary();
  return 0;
}
