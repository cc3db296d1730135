// SPDX-License-Identifier: AGPL-3.0-or-later
// Terrain meshing on the real DEM (issue 4 benchmarks): triangles against the *true* max
// vertical error (every sample) for ε = 1, 2, 5, 10, 20 m — the quadtree insertion (lossless
// samples, and the default-compressed stream decoded with all channels), a uniform grid, and
// OpenMesh's quadric decimater (bisection on the target count) — then the time to refine per
// arriving channel. Prints markdown tables, then runs the Google Benchmark timings.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/progressive_refiner.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/wavelet/grid_function.hpp"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <string>

using namespace splinewave;

namespace {

const grid::Grid& dem() {
  static const grid::Grid g = io::readGrid(std::string(SPLINEWAVE_SAMPLE_DATA_DIR) + "/terrain/jacksboro_fault_dem.tif");
  return g;
}

const std::vector<std::uint8_t>& demStream() {
  static const std::vector<std::uint8_t> bytes = compress::compressGrid(dem(), compress::CompressSettings{});
  return bytes;
}

// Process CPU time: the code is single-threaded and the machine is shared, so wall time would
// measure the other users' load.
struct CpuClock {
  using time_point = std::clock_t;
  static time_point now() { return std::clock(); }
};
double seconds(CpuClock::time_point t0) { return double(std::clock() - t0) / CLOCKS_PER_SEC; }

mesh::VerticalError trueError(const mesh::TriMesh& m) {
  const grid::Grid& g = dem();
  return mesh::verticalError(m, g.values, g.dims[0], g.dims[1]);
}

// Full-resolution mesh subsampled every k samples (plus the last row and column).
mesh::TriMesh uniformMesh(std::int32_t k) {
  const grid::Grid& g = dem();
  mesh::LatticeValues v{g.dims[0], g.dims[1], 1, g.values};
  std::vector<mesh::LatticeTriangle> tris;
  std::vector<std::int32_t> xs, ys;
  for (std::int32_t x = 0; x < std::int32_t(g.dims[0]) - 1; x += k) xs.push_back(x);
  xs.push_back(std::int32_t(g.dims[0]) - 1);
  for (std::int32_t y = 0; y < std::int32_t(g.dims[1]) - 1; y += k) ys.push_back(y);
  ys.push_back(std::int32_t(g.dims[1]) - 1);
  const std::int32_t n0 = std::int32_t(g.dims[0]);
  for (std::size_t b = 0; b + 1 < ys.size(); ++b)
    for (std::size_t a = 0; a + 1 < xs.size(); ++a) {
      const std::int32_t i00 = xs[a] + n0 * ys[b], i10 = xs[a + 1] + n0 * ys[b];
      const std::int32_t i01 = xs[a] + n0 * ys[b + 1], i11 = xs[a + 1] + n0 * ys[b + 1];
      tris.push_back({{i00, i10, i11}, 0});
      tris.push_back({{i00, i11, i01}, 0});
    }
  return mesh::latticeMesh(tris, v, mesh::LatticeEmbedding::HeightField);
}

// Quadric decimation of the full-grid mesh to \p faces (border vertices locked so the domain stays
// the grid rectangle, normal flips forbidden so the projection stays one-to-one).
mesh::TriMesh decimated(std::size_t faces) {
  mesh::TriMesh m = uniformMesh(1);
  m.request_vertex_status();
  m.request_edge_status();
  m.request_face_status();
  m.request_face_normals();
  m.update_face_normals();
  for (auto v : m.vertices())
    if (m.is_boundary(v)) m.status(v).set_locked(true);
  OpenMesh::Decimater::DecimaterT<mesh::TriMesh> dec(m);
  OpenMesh::Decimater::ModQuadricT<mesh::TriMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<mesh::TriMesh>::Handle flipping;
  dec.add(quadric);
  dec.add(flipping);
  dec.module(quadric).unset_max_err();
  dec.initialize();
  dec.decimate_to_faces(0, faces);
  m.garbage_collection();
  return m;
}

void printErrorTable() {
  const grid::Grid& g = dem();
  std::printf("DEM %zu x %zu, full grid %zu triangles\n\n", g.dims[0], g.dims[1], 2 * (g.dims[0] - 1) * (g.dims[1] - 1));
  stream::StreamDecoder decoder;
  decoder.feed(demStream());
  const wavelet::BSplineField decodedField = decoder.field(decoder.header().channels.size());
  const grid::Grid decodedGrid = decoder.grid(decoder.header().channels.size());
  const auto decodedStats = compress::compareGrids(g, decodedGrid);
  std::printf("default compression: %zu bytes, decoded max |error| %.3f m (samples)\n\n", demStream().size(),
              decodedStats.maxAbsError);
  std::printf("| ε (m) | method | data | triangles | true max error (m) | RMS (m) | time (s) |\n");
  std::printf("|---:|---|---|---:|---:|---:|---:|\n");
  const double hmmTris[] = {227271, 190754, 112409, 56486, 23845}, hmmTime[] = {0.48, 0.40, 0.24, 0.12, 0.07};
  const double martini[] = {245929, 234845, 204127, 143797, 96085};
  const double epsilons[] = {1, 2, 5, 10, 20};
  std::size_t decLo = 1000;
  for (int e = 0; e < 5; ++e) {
    const double eps = epsilons[e];
    auto row = [&](const char* method, const char* data, std::size_t tris, const mesh::VerticalError& err, double t) {
      std::printf("| %g | %s | %s | %zu | %.3f | %.3f | %.3f |\n", eps, method, data, tris, err.maxError, err.rmsError, t);
    };
    for (int variant = 0; variant < 3; ++variant) {
      mesh::InsertionSettings s;
      s.epsilon = eps;
      s.splitTest = variant == 1 ? mesh::SplitTest::NextLevelVertices : mesh::SplitTest::AllSamples;
      s.simplify = variant == 2;
      const char* names[] = {"quadtree, all-sample test", "quadtree, paper test + repair",
                             "quadtree, all-sample test + guaranteed vertex removal"};
      auto t0 = CpuClock::now();
      const mesh::TerrainMesh m = mesh::meshTerrain(g, s);
      const double t = seconds(t0);
      row(names[variant], "lossless samples", m.mesh.n_faces(), trueError(m.mesh), t);
    }
    {
      mesh::InsertionSettings s;
      s.epsilon = eps;
      auto t0 = CpuClock::now();
      const mesh::TerrainMesh m = mesh::meshTerrain(decodedField, g.dims[0], g.dims[1], s);
      const double t = seconds(t0);
      row("quadtree, all-sample test", "decoded .swv (default settings), all channels", m.mesh.n_faces(),
          trueError(m.mesh), t);
      // ε reduced by the compression error, so the true error stays ≤ ε
      s.epsilon = std::max(0.0, eps - decodedStats.maxAbsError);
      t0 = CpuClock::now();
      const mesh::TerrainMesh r = mesh::meshTerrain(decodedField, g.dims[0], g.dims[1], s);
      const double tr = seconds(t0);
      row("quadtree, all-sample test, ε − max decode error", "decoded .swv, all channels", r.mesh.n_faces(),
          trueError(r.mesh), tr);
    }
    {
      std::int32_t best = 1;
      for (std::int32_t k = 2; k <= 64; ++k)
        if (trueError(uniformMesh(k)).maxError <= eps) best = k;
      const mesh::TriMesh u = uniformMesh(best);
      row(("uniform grid, every " + std::to_string(best) + " samples").c_str(), "lossless samples", u.n_faces(),
          trueError(u), 0.0);
    }
    {
      // bisection on the target count: smallest count whose true max error ≤ ε
      std::size_t lo = decLo, hi = 275772;
      auto t0 = CpuClock::now();
      while (hi - lo > std::max<std::size_t>(hi / 100, 16)) {
        const std::size_t mid = (lo + hi) / 2;
        const mesh::VerticalError err = trueError(decimated(mid));
        if (err.maxError <= eps && err.uncovered == 0) hi = mid;
        else lo = mid;
      }
      const double t = seconds(t0);
      const mesh::TriMesh d = decimated(hi);
      const auto t1 = CpuClock::now();
      decimated(hi);
      row("OpenMesh quadric decimater (bisection ±1 %)", "lossless samples", d.n_faces(), trueError(d), seconds(t1));
      std::fprintf(stderr, "decimater bisection for %g m took %.1f s\n", eps, t);
    }
    std::printf("| %g | hmm (Garland–Heckbert), quoted | lossless samples | %.0f | ≤ %g | | %.2f |\n", eps, hmmTris[e], eps,
                hmmTime[e]);
    std::printf("| %g | martini (RTIN), quoted | lossless samples | %.0f | ≤ %g | | |\n", eps, martini[e], eps);
    std::fflush(stdout);
  }
  std::printf("\n");
}

void printProgressiveTable() {
  const grid::Grid& g = dem();
  stream::StreamDecoder decoder;
  decoder.feed(demStream());
  const int M = decoder.plan().layout.levels;
  const wavelet::GridFunction lossless(g);
  for (int source = 0; source < 2; ++source) {
    std::printf("Progressive refinement of the DEM, %s, ε0 = 2 m: time per arriving channel (median of 5 runs; "
                "field = reconstruct the level-s function, refine = evaluate its lattice + grow the tree + "
                "crack-free lattice triangles, TriMesh = build the OpenMesh mesh)\n\n",
                source == 0 ? "decoded .swv stream (default compression)" : "lossless (wavelet::GridFunction)");
    std::printf("| step s | channels | ε(s) (m) | triangles | field (ms) | refine (ms) | TriMesh (ms) |\n"
                "|---:|---:|---:|---:|---:|---:|---:|\n");
    std::vector<std::vector<double>> fieldMs(std::size_t(M) + 1), refineMs(std::size_t(M) + 1), meshMs(std::size_t(M) + 1);
    std::vector<std::size_t> tris(std::size_t(M) + 1);
    std::vector<double> eps(std::size_t(M) + 1);
    for (int run = 0; run < 5; ++run) {
      mesh::ProgressiveSettings s;
      s.epsilon0 = 2.0;
      mesh::ProgressiveRefiner refiner(decoder.plan(), s);
      for (int step = 0; step <= M; ++step) {
        const std::size_t i = std::size_t(step);
        auto t0 = CpuClock::now();
        const wavelet::BSplineField f = source == 0 ? decoder.field(i + 1) : lossless.field(step);
        fieldMs[i].push_back(1e3 * seconds(t0));
        t0 = CpuClock::now();
        tris[i] = refiner.refineLattice(f, step).size();
        refineMs[i].push_back(1e3 * seconds(t0));
        t0 = CpuClock::now();
        benchmark::DoNotOptimize(refiner.mesh().mesh.n_faces());
        meshMs[i].push_back(1e3 * seconds(t0));
        eps[i] = refiner.threshold(step);
      }
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    for (std::size_t i = 0; i <= std::size_t(M); ++i)
      std::printf("| %zu | %zu | %.2f | %zu | %.2f | %.2f | %.2f |\n", i, i + 1, eps[i], tris[i], median(fieldMs[i]),
                  median(refineMs[i]), median(meshMs[i]));
    std::printf("\n");
    std::fflush(stdout);
  }
}

void BM_OneShotDem(benchmark::State& state) {
  mesh::InsertionSettings s;
  s.epsilon = double(state.range(0));
  for (auto _ : state) {
    mesh::TerrainMesh m = mesh::meshTerrain(dem(), s);
    benchmark::DoNotOptimize(m.mesh.n_faces());
  }
}
BENCHMARK(BM_OneShotDem)->Arg(1)->Arg(5)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_ProgressiveAllChannelsDem(benchmark::State& state) {
  stream::StreamDecoder decoder;
  decoder.feed(demStream());
  const int M = decoder.plan().layout.levels;
  std::vector<wavelet::BSplineField> fields;
  for (int step = 0; step <= M; ++step) fields.push_back(decoder.field(std::size_t(step) + 1));
  for (auto _ : state) {
    mesh::ProgressiveSettings s;
    s.epsilon0 = 2.0;
    mesh::ProgressiveRefiner refiner(decoder.plan(), s);
    for (int step = 0; step <= M; ++step) benchmark::DoNotOptimize(refiner.refine(fields[std::size_t(step)], step).mesh.n_faces());
  }
}
BENCHMARK(BM_ProgressiveAllChannelsDem)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
  bool tables = true;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--no-tables") == 0) tables = false;
  if (tables) {
    printProgressiveTable();
    printErrorTable();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
