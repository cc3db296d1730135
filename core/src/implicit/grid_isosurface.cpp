// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.2: isosurfaces by marching tetrahedra with crossings from the binary search on the
// B-spline volume (eq. 12), here on the full-resolution Kuhn tetrahedralization streamed one
// layer of cubes at a time; and the baselines of Figs. 19, 20 (marching tetrahedra and marching
// cubes with linear interpolation). Every lattice edge's crossing is computed once.
#include "splinewave/implicit/grid_isosurface.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/case_tables.hpp"
#include "splinewave/implicit/edge_crossing.hpp"
#include "splinewave/implicit/lattice_edge_spline.hpp"

#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <limits>
#include <memory>
#include <optional>

namespace splinewave::implicit {

grid::NdArray latticeValues(const wavelet::BSplineField& field, const std::vector<std::size_t>& dims) {
  if (dims.size() != field.rank()) throw InvalidArgument("dims: must have the field's rank");
  std::vector<std::vector<double>> coords(dims.size());
  for (std::size_t a = 0; a < dims.size(); ++a)
    for (std::size_t i = 0; i < dims[a]; ++i) coords[a].push_back(double(i));
  return field.evaluateLattice(coords);
}

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// The surface of the cube layers k0 … k1 − 1, vertices numbered locally in order of first use.
/// Vertices on the bottom plane z = k0 are listed in \p shared (slab index, local id) when
/// \p bottomShared (another chunk, below, makes them first); \p topSlab receives the top plane's
/// slab (slab index → local id, kNone where unused).
struct Chunk {
  IndexedSurface surface;
  std::vector<std::pair<std::size_t, std::uint32_t>> shared;
  std::vector<std::uint32_t> topSlab;
  std::vector<std::uint32_t> global; ///< local id → output id
};

struct Extraction {
  std::size_t nx, ny, nz, plane;
  const double* f;
  const std::uint8_t* inside;
  const LatticeEdgeSpline* spline;
  const CubeCaseTable* table;
  double tau;

  void run(std::size_t k0, std::size_t k1, bool bottomShared, Chunk& chunk) const {
    const auto& edges = cubeEdges();
    IndexedSurface& out = chunk.surface;
    // Edge → vertex caches for the slab of the cube layer's bottom (z = k) and top (z = k + 1),
    // 7 directions per lattice point. Only the slots used are reset.
    std::vector<std::uint32_t> bottom(plane * 7, kNone), top(plane * 7, kNone);
    std::vector<std::size_t> bottomUsed, topUsed;
    std::size_t k = k0;
    auto vertex = [&](std::size_t i, std::size_t j, const CubeEdge& e) -> std::uint32_t {
      const std::size_t ox = i + (e.from & 1), oy = j + ((e.from >> 1) & 1), oz = k + ((e.from >> 2) & 1);
      const bool upper = (e.from >> 2) & 1;
      const std::size_t index = (ox + nx * oy) * 7 + (e.dir - 1);
      std::uint32_t& slot = (upper ? top : bottom)[index];
      if (slot != kNone) return slot;
      (upper ? topUsed : bottomUsed).push_back(index);
      const std::size_t p0 = ox + nx * oy + plane * oz;
      const std::size_t p1 = p0 + (e.dir & 1) + nx * ((e.dir >> 1) & 1) + plane * ((e.dir >> 2) & 1);
      const bool in0 = inside[p0] != 0;
      const double t = spline ? spline->crossing({ox, oy, oz}, e.dir, in0, tau) : linearCrossing(f[p0], f[p1], tau);
      slot = std::uint32_t(out.points.size());
      if (!upper && (e.dir & 4u) == 0 && k == k0 && bottomShared) chunk.shared.emplace_back(index, slot); // in-plane
      out.points.push_back({double(ox) + t * (e.dir & 1), double(oy) + t * ((e.dir >> 1) & 1),
                            double(oz) + t * ((e.dir >> 2) & 1)});
      return slot;
    };
    // A lattice column (i, j…j+1, k…k+1) as 4 bits y + 2z; a cube's case interleaves two columns.
    static constexpr unsigned kSpread[16] = {0x00, 0x01, 0x04, 0x05, 0x10, 0x11, 0x14, 0x15,
                                             0x40, 0x41, 0x44, 0x45, 0x50, 0x51, 0x54, 0x55};
    for (; k < k1; ++k) {
      for (std::size_t j = 0; j + 1 < ny; ++j) {
        const std::uint8_t* r00 = &inside[nx * j + plane * k];
        const std::uint8_t *r10 = r00 + nx, *r01 = r00 + plane, *r11 = r00 + plane + nx;
        unsigned left = unsigned(r00[0]) | unsigned(r10[0]) << 1 | unsigned(r01[0]) << 2 | unsigned(r11[0]) << 3;
        for (std::size_t i = 0; i + 1 < nx; ++i) {
          const unsigned right =
              unsigned(r00[i + 1]) | unsigned(r10[i + 1]) << 1 | unsigned(r01[i + 1]) << 2 | unsigned(r11[i + 1]) << 3;
          const unsigned bits = kSpread[left] | kSpread[right] << 1;
          left = right;
          if (bits == 0 || bits == 255) continue;
          for (std::uint32_t t = table->offset[bits]; t < table->offset[bits + 1]; ++t) {
            const auto& tri = table->triangles[t];
            out.triangles.push_back({vertex(i, j, edges[tri[0]]), vertex(i, j, edges[tri[1]]), vertex(i, j, edges[tri[2]])});
          }
        }
      }
      if (k + 1 == k1) break; // keep the top slab for the chunk above
      // The top slab becomes the next layer's bottom; its in-plane edges stay valid, the vertical
      // ones were never filled (they start at the top slab and belong to the next layer).
      for (std::size_t index : bottomUsed) bottom[index] = kNone;
      bottomUsed.clear();
      bottom.swap(top);
      bottomUsed.swap(topUsed);
    }
    chunk.topSlab = std::move(top);
  }
};

/// The extraction over the inside flags; \p f (the lattice's values) only for the linear methods.
void extractSurface(const double* f, const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                    const wavelet::BSplineField* field, double tau, Method method, unsigned threads, const SurfaceSink& sink);

/// A sink that collects the pieces into \p out.
SurfaceSink collectInto(IndexedSurface& out) {
  return [&out](std::span<const std::array<double, 3>> points, std::span<const std::array<std::uint32_t, 3>> triangles) {
    out.points.insert(out.points.end(), points.begin(), points.end());
    out.triangles.insert(out.triangles.end(), triangles.begin(), triangles.end());
  };
}

} // namespace

IndexedSurface gridIsosurface(const grid::NdArray& values, const wavelet::BSplineField* field, double tau,
                              Method method, unsigned threads) {
  if (values.rank() != 3) throw InvalidArgument("values: a 3-D grid is required");
  return gridIsosurface(values.data, {values.dims[0], values.dims[1], values.dims[2]}, field, tau, method, threads);
}

IndexedSurface gridIsosurface(std::span<const double> values, const std::array<std::size_t, 3>& dims,
                              const wavelet::BSplineField* field, double tau, Method method, unsigned threads) {
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  if (nx < 2 || ny < 2 || nz < 2) throw InvalidArgument("values: every extent must be at least 2");
  if (values.size() != nx * ny * nz) throw InvalidArgument("values: not dims[0] · dims[1] · dims[2] of them");
  const double* f = values.data();
  std::vector<std::uint8_t> inside(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) inside[i] = f[i] > tau;
  IndexedSurface out;
  extractSurface(f, inside, dims, field, tau, method, threads, collectInto(out));
  return out;
}

IndexedSurface gridIsosurface(const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                              const wavelet::BSplineField& field, double tau, Method method, unsigned threads) {
  IndexedSurface out;
  gridIsosurface(inside, dims, field, tau, method, collectInto(out), threads);
  return out;
}

void gridIsosurface(const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                    const wavelet::BSplineField& field, double tau, Method method, const SurfaceSink& sink,
                    unsigned threads) {
  if (method != Method::BSpline && method != Method::BSplineCubes)
    throw InvalidArgument("method: only the B-spline methods place crossings without the lattice's values");
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) throw InvalidArgument("values: every extent must be at least 2");
  if (inside.size() != dims[0] * dims[1] * dims[2]) throw InvalidArgument("inside: not dims[0] · dims[1] · dims[2] flags");
  extractSurface(nullptr, inside, dims, &field, tau, method, threads, sink);
}

namespace {

void extractSurface(const double* f, const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                    const wavelet::BSplineField* field, double tau, Method method, unsigned threads, const SurfaceSink& sink) {
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  std::optional<LatticeEdgeSpline> spline;
  if (method == Method::BSpline || method == Method::BSplineCubes) {
    if (field == nullptr) throw InvalidArgument("field: the B-spline method needs a field");
    spline.emplace(*field, std::array<std::size_t, 3>{nx, ny, nz});
  }
  const Extraction ex{nx, ny, nz, nx * ny, f, inside.data(), spline ? &*spline : nullptr,
                      method == Method::MarchingCubes || method == Method::BSplineCubes ? &marchingCubesTable()
                                                                                         : &kuhnTetrahedraTable(), tau};

  // Chunks of cube layers, extracted in parallel and handed to the sink in order as soon as
  // every chunk below is out: a chunk's bottom-plane vertices are the chunk below's top-plane
  // ones (every crossed edge of a plane belongs to cubes on both sides), so dropping them from
  // the chunk above gives exactly the vertex order of one pass over all layers, whatever the
  // number of threads.
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t layers = nz - 1;
  const std::size_t chunks = std::min<std::size_t>(layers, threads == 1 ? 1 : 4 * std::size_t(threads));
  std::vector<Chunk> parts(chunks);
  std::vector<std::uint8_t> extracted(chunks, 0);
  auto layerStart = [&](std::size_t c) { return c * layers / chunks; };
  std::size_t emitted = 0, points = 0; // chunks handed to the sink, and their points
  // Numbers chunk c's vertices after those already out, hands its new points and its triangles
  // to the sink, and frees what the chunk above does not need (the shared top plane stays).
  auto emit = [&](std::size_t c) {
    Chunk& part = parts[c];
    part.global.assign(part.surface.points.size(), kNone);
    for (const auto& [index, local] : part.shared) {
      const std::uint32_t below = parts[c - 1].topSlab[index];
      if (below == kNone) throw InvalidArgument("gridIsosurface: a shared plane vertex is missing (internal error)");
      part.global[local] = parts[c - 1].global[below];
    }
    std::vector<std::array<double, 3>>& p = part.surface.points;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (part.global[i] != kNone) continue; // on the plane below: already out
      if (points >= std::numeric_limits<std::uint32_t>::max() - 2)
        throw InvalidArgument("values: more than 2^32 isosurface vertices");
      part.global[i] = std::uint32_t(points++);
      p[kept++] = p[i];
    }
    p.resize(kept);
    for (auto& t : part.surface.triangles) t = {part.global[t[0]], part.global[t[1]], part.global[t[2]]};
    sink(p, part.surface.triangles);
    part.surface = IndexedSurface{};
    std::vector<std::pair<std::size_t, std::uint32_t>>().swap(part.shared); // released (`= {}` would keep the room)
    if (c > 0) parts[c - 1] = Chunk{};
  };
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex mutex; // guards extracted, emitted, points, failure and the sink
  auto worker = [&] {
    try {
      for (std::size_t c; !stop && (c = next.fetch_add(1)) < chunks;) {
        ex.run(layerStart(c), layerStart(c + 1), c > 0, parts[c]);
        const std::lock_guard<std::mutex> lock(mutex);
        extracted[c] = 1;
        while (!stop && emitted < chunks && extracted[emitted]) emit(emitted++);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      stop = true;
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads && t < chunks; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

} // namespace

} // namespace splinewave::implicit
