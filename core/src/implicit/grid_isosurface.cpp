// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.2: isosurfaces by marching tetrahedra with crossings from the binary search on the
// B-spline volume (eq. 12), here on the full-resolution Kuhn tetrahedralization, and marching
// cubes with the same crossings; and the baselines of Figs. 19, 20 (marching tetrahedra and
// marching cubes with linear interpolation). Chunks of cube layers run in parallel, each in two
// passes (count, then fill in place — the scheme of Schroeder et al.'s Flying Edges); every
// crossed lattice edge's crossing is computed once, on the B-spline's edge polynomial.
#include "splinewave/implicit/grid_isosurface.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/case_tables.hpp"
#include "splinewave/implicit/edge_crossing.hpp"
#include "splinewave/implicit/lattice_edge_spline.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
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

/// The edge directions a case table uses (dir bits as in CubeEdge), in-plane ones (no step
/// along z) first; slot[dir] is a direction's position among them — the layout of a plane's
/// edge → vertex ids, count() per lattice point.
struct EdgeSlots {
  std::vector<unsigned> inPlane, upward;
  std::array<std::uint8_t, 8> slot{};
  std::size_t count() const { return inPlane.size() + upward.size(); }
};

EdgeSlots edgeSlots(const CubeCaseTable& table) {
  bool used[8] = {};
  for (const auto& tri : table.triangles)
    for (std::uint8_t e : tri) used[cubeEdges()[e].dir] = true;
  EdgeSlots s;
  for (unsigned d = 1; d < 8; ++d)
    if (used[d]) (d & 4u ? s.upward : s.inPlane).push_back(d);
  std::uint8_t n = 0;
  for (unsigned d : s.inPlane) s.slot[d] = n++;
  for (unsigned d : s.upward) s.slot[d] = n++;
  return s;
}

/// Where the 0 / 1 flags a[0…8) and b[0…8) differ: bit 0 of each differing byte.
inline std::uint64_t differenceWord(const std::uint8_t* a, const std::uint8_t* b) {
  std::uint64_t x, y;
  std::memcpy(&x, a, 8);
  std::memcpy(&y, b, 8);
  return x ^ y;
}

/// Calls f(i) for every i < n with a[i] ≠ b[i], in increasing order.
template <class F>
void forEachDifference(const std::uint8_t* a, const std::uint8_t* b, std::size_t n, F&& f) {
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (std::uint64_t d = differenceWord(a + i, b + i); d != 0; d &= d - 1) f(i + std::size_t(std::countr_zero(d)) / 8);
  for (; i < n; ++i)
    if (a[i] != b[i]) f(i);
}

std::size_t countDifferences(const std::uint8_t* a, const std::uint8_t* b, std::size_t n) {
  std::size_t count = 0, i = 0;
  // One bit per byte: the byte sum (by a multiply into the top byte) counts them.
  for (; i + 8 <= n; i += 8) count += std::size_t((differenceWord(a + i, b + i) * 0x0101010101010101ull) >> 56);
  for (; i < n; ++i) count += a[i] != b[i];
  return count;
}

/// A lattice row's cubes that can be crossed: a row of flags is constant before its first
/// change (`first`, the first i with a[i] ≠ a[i + 1]) and after its last (`last`).
struct RowTrim {
  std::uint32_t first, last; ///< first ≥ n − 1 (and last = 0) when the row is constant
  std::uint8_t front, back;  ///< a[0], a[n − 1]
};

RowTrim rowTrim(const std::uint8_t* a, std::size_t n) {
  RowTrim t{std::uint32_t(n - 1), 0, a[0], a[n - 1]};
  bool any = false;
  forEachDifference(a, a + 1, n - 1, [&](std::size_t i) {
    if (!any) t.first = std::uint32_t(i);
    t.last = std::uint32_t(i);
    any = true;
  });
  return t;
}

/// Per chunk of cube layers [k0, k1): the vertices it makes, its triangles, and the crossed
/// in-plane edges of its bottom plane (made by the chunk below when k0 > 0).
struct ChunkCount {
  std::size_t k0 = 0, k1 = 0;
  std::size_t vertices = 0, triangles = 0, bottomInPlane = 0;
};

/// Where a chunk writes: its points from global id `firstId` on, its triangles.
struct ChunkOutput {
  std::array<double, 3>* points;
  std::array<std::uint32_t, 3>* triangles;
  std::uint32_t firstId;
};

/// The extraction, flying-edges fashion (Schroeder et al., "Flying Edges", 2015: count, then
/// fill preallocated output; the cube walk trimmed to where rows change): every crossed lattice
/// edge gets one vertex, numbered in one sweep over the planes — plane 0's in-plane edges, then
/// for each cube layer k the edges rising from plane k and the in-plane edges of plane k + 1,
/// each plane row by row, direction by direction, x increasing. The numbering does not depend on
/// how the layers are split between threads, and a chunk's triangles only use vertices of the
/// chunks below and its own.
struct Extraction {
  std::size_t nx, ny, nz, plane;
  const double* f;
  const std::uint8_t* inside;
  const LatticeEdgeSpline* spline;
  const CubeCaseTable* table;
  EdgeSlots slots;
  double tau;
  /// Per cube edge: its start corner's offset in a plane's ids, and whether it starts on the top plane.
  std::array<std::size_t, 19> idOffset{};
  std::array<std::uint8_t, 19> onTop{};

  Extraction(std::size_t nx_, std::size_t ny_, std::size_t nz_, const double* f_, const std::uint8_t* inside_,
             const LatticeEdgeSpline* spline_, const CubeCaseTable* table_, double tau_)
      : nx(nx_), ny(ny_), nz(nz_), plane(nx_ * ny_), f(f_), inside(inside_), spline(spline_), table(table_),
        slots(edgeSlots(*table_)), tau(tau_) {
    const auto& edges = cubeEdges();
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const unsigned from = edges[e].from;
      idOffset[e] = ((from & 1u) + nx * ((from >> 1) & 1u)) * slots.count() + slots.slot[edges[e].dir];
      onTop[e] = std::uint8_t((from >> 2) & 1u);
    }
  }

  /// Calls fn(a, b, n, j, dir) for each row j of plane z and each direction of \p dirs whose
  /// edges stay in the lattice, in numbering order: a, b the flags at the edges' two ends, n the
  /// edges in the row.
  template <class F>
  void forEachEdgeRow(std::size_t z, const std::vector<unsigned>& dirs, F&& fn) const {
    for (std::size_t j = 0; j < ny; ++j)
      for (unsigned d : dirs) {
        const std::size_t dx = d & 1u, dy = (d >> 1) & 1u, dz = (d >> 2) & 1u;
        if (j + dy >= ny || z + dz >= nz) continue;
        const std::uint8_t* a = inside + nx * j + plane * z;
        fn(a, a + dx + nx * dy + plane * dz, nx - dx, j, d);
      }
  }

  /// Calls fn(i, j, dir) for the crossed edges of \p dirs starting on plane z, in numbering order.
  template <class F>
  void forEachCrossed(std::size_t z, const std::vector<unsigned>& dirs, F&& fn) const {
    forEachEdgeRow(z, dirs, [&](const std::uint8_t* a, const std::uint8_t* b, std::size_t n, std::size_t j, unsigned d) {
      forEachDifference(a, b, n, [&](std::size_t i) { fn(i, j, d); });
    });
  }

  std::size_t countCrossed(std::size_t z, const std::vector<unsigned>& dirs) const {
    std::size_t count = 0;
    forEachEdgeRow(z, dirs, [&](const std::uint8_t* a, const std::uint8_t* b, std::size_t n, std::size_t, unsigned) {
      count += countDifferences(a, b, n);
    });
    return count;
  }

  /// Calls fn(i, j, bits) for the cubes of layer k with a case other than 0 and 255, row by row;
  /// \p trims: the row trims of planes k (first ny) and k + 1 (next ny).
  template <class F>
  void forEachCrossedCube(std::size_t k, const std::vector<RowTrim>& trims, F&& fn) const {
    // A lattice column (i, j…j+1, k…k+1) as 4 bits y + 2z; a cube's case interleaves two columns.
    static constexpr unsigned kSpread[16] = {0x00, 0x01, 0x04, 0x05, 0x10, 0x11, 0x14, 0x15,
                                             0x40, 0x41, 0x44, 0x45, 0x50, 0x51, 0x54, 0x55};
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      const RowTrim* t[4] = {&trims[j], &trims[j + 1], &trims[ny + j], &trims[ny + j + 1]};
      // Before every row's first change all four are constant: no crossing there if they agree.
      const bool frontSame = t[0]->front == t[1]->front && t[0]->front == t[2]->front && t[0]->front == t[3]->front;
      const bool backSame = t[0]->back == t[1]->back && t[0]->back == t[2]->back && t[0]->back == t[3]->back;
      std::size_t lo = 0, hi = nx - 1; // cubes [lo, hi)
      if (frontSame) lo = std::min({t[0]->first, t[1]->first, t[2]->first, t[3]->first});
      if (backSame) hi = std::size_t(std::max({t[0]->last, t[1]->last, t[2]->last, t[3]->last})) + 1;
      if (frontSame && backSame && lo >= nx - 1) continue; // four constant, equal rows
      const std::uint8_t* r00 = &inside[nx * j + plane * k];
      const std::uint8_t *r10 = r00 + nx, *r01 = r00 + plane, *r11 = r00 + plane + nx;
      unsigned left = unsigned(r00[lo]) | unsigned(r10[lo]) << 1 | unsigned(r01[lo]) << 2 | unsigned(r11[lo]) << 3;
      for (std::size_t i = lo; i < hi; ++i) {
        const unsigned right =
            unsigned(r00[i + 1]) | unsigned(r10[i + 1]) << 1 | unsigned(r01[i + 1]) << 2 | unsigned(r11[i + 1]) << 3;
        const unsigned bits = kSpread[left] | kSpread[right] << 1;
        left = right;
        if (bits != 0 && bits != 255) fn(i, j, bits);
      }
    }
  }

  void trimPlane(std::size_t z, RowTrim* out) const {
    for (std::size_t j = 0; j < ny; ++j) out[j] = rowTrim(inside + nx * j + plane * z, nx);
  }

  ChunkCount count(std::size_t k0, std::size_t k1) const {
    ChunkCount c{k0, k1};
    if (k0 == 0)
      c.vertices += countCrossed(0, slots.inPlane);
    else
      c.bottomInPlane = countCrossed(k0, slots.inPlane);
    std::vector<RowTrim> trims(2 * ny);
    trimPlane(k0, trims.data());
    for (std::size_t k = k0; k < k1; ++k) {
      c.vertices += countCrossed(k, slots.upward) + countCrossed(k + 1, slots.inPlane);
      trimPlane(k + 1, trims.data() + ny);
      forEachCrossedCube(k, trims, [&](std::size_t, std::size_t, unsigned bits) {
        c.triangles += table->offset[bits + 1] - table->offset[bits];
      });
      std::copy(trims.begin() + std::ptrdiff_t(ny), trims.end(), trims.begin());
    }
    return c;
  }

  /// The crossings' points of \p edges, written to out[0 …); \p edges is emptied.
  void crossingPoints(std::vector<LatticeEdgeSpline::Edge>& edges, std::vector<double>& t,
                      std::array<double, 3>* out) const {
    t.resize(edges.size());
    if (spline) {
      spline->crossings(edges, tau, t.data());
    } else {
      for (std::size_t e = 0; e < edges.size(); ++e) {
        const auto& [p, dir, interior0] = edges[e];
        const std::size_t p0 = p[0] + nx * p[1] + plane * p[2];
        t[e] = linearCrossing(f[p0], f[p0 + (dir & 1u) + nx * ((dir >> 1) & 1u) + plane * ((dir >> 2) & 1u)], tau);
      }
    }
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto& [p, dir, interior0] = edges[e];
      out[e] = {double(p[0]) + t[e] * double(dir & 1u), double(p[1]) + t[e] * double((dir >> 1) & 1u),
                double(p[2]) + t[e] * double((dir >> 2) & 1u)};
    }
    edges.clear();
  }

  /// Fills the chunk's vertices and triangles (counted by count()) into \p out.
  void fill(const ChunkCount& c, const ChunkOutput& out) const {
    const std::size_t slotsPerPoint = slots.count();
    // Edge → vertex ids of the bottom and top planes of the current cube layer; only crossed
    // edges' slots are ever written or read.
    std::unique_ptr<std::uint32_t[]> bottom(new std::uint32_t[plane * slotsPerPoint]);
    std::unique_ptr<std::uint32_t[]> top(new std::uint32_t[plane * slotsPerPoint]);
    std::uint32_t next = out.firstId;
    std::array<double, 3>* point = out.points;
    std::vector<LatticeEdgeSpline::Edge> edges; // the crossed edges of one plane, then their points
    std::vector<double> t;
    // Numbers the crossed edges of \p dirs starting on plane z, then makes their points (the
    // B-spline's searches run side by side, LatticeEdgeSpline::crossings()).
    auto make = [&](std::uint32_t* ids, std::size_t z, const std::vector<unsigned>& dirs) {
      forEachCrossed(z, dirs, [&](std::size_t i, std::size_t j, unsigned dir) {
        ids[(i + nx * j) * slotsPerPoint + slots.slot[dir]] = next++;
        edges.push_back({{i, j, z}, dir, inside[i + nx * j + plane * z] != 0});
      });
      const std::size_t made = edges.size();
      crossingPoints(edges, t, point);
      point += made;
    };
    if (c.k0 == 0) {
      make(bottom.get(), 0, slots.inPlane);
    } else { // the chunk below made these: only their ids
      std::uint32_t id = out.firstId - std::uint32_t(c.bottomInPlane);
      forEachCrossed(c.k0, slots.inPlane, [&](std::size_t i, std::size_t j, unsigned dir) {
        bottom[(i + nx * j) * slotsPerPoint + slots.slot[dir]] = id++;
      });
    }
    std::vector<RowTrim> trims(2 * ny);
    trimPlane(c.k0, trims.data());
    std::array<std::uint32_t, 3>* tri = out.triangles;
    for (std::size_t k = c.k0; k < c.k1; ++k) {
      make(bottom.get(), k, slots.upward);
      make(top.get(), k + 1, slots.inPlane);
      trimPlane(k + 1, trims.data() + ny);
      const std::uint32_t* planes[2] = {bottom.get(), top.get()};
      forEachCrossedCube(k, trims, [&](std::size_t i, std::size_t j, unsigned bits) {
        const std::size_t base = (i + nx * j) * slotsPerPoint;
        for (std::uint32_t t = table->offset[bits]; t < table->offset[bits + 1]; ++t) {
          const auto& e = table->triangles[t];
          *tri++ = {planes[onTop[e[0]]][base + idOffset[e[0]]], planes[onTop[e[1]]][base + idOffset[e[1]]],
                    planes[onTop[e[2]]][base + idOffset[e[2]]]};
        }
      });
      std::copy(trims.begin() + std::ptrdiff_t(ny), trims.end(), trims.begin());
      bottom.swap(top); // the top plane's in-plane ids stay; its rising edges come next
    }
    if (point != out.points + c.vertices || tri != out.triangles + c.triangles)
      throw InvalidArgument("gridIsosurface: the fill disagrees with the count (internal error)");
  }
};

/// Runs job(c) for c = 0 … n − 1 on \p threads threads (the calling one included); rethrows the
/// first exception after every thread has stopped.
template <class Job>
void parallelFor(std::size_t n, unsigned threads, Job&& job) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex mutex;
  auto worker = [&] {
    try {
      for (std::size_t c; !stop && (c = next.fetch_add(1)) < n;) job(c);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      stop = true;
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads && t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

/// Checks that the flags are 0 or 1 (what the extraction's bit arithmetic needs).
void checkFlags(const std::vector<std::uint8_t>& inside) {
  const auto bad = std::find_if(inside.begin(), inside.end(), [](std::uint8_t v) { return v > 1; });
  if (bad != inside.end())
    throw InvalidArgument("inside: flag " + std::to_string(bad - inside.begin()) + " is " + std::to_string(*bad) +
                          ", not 0 or 1");
}

/// The flags overloads' arguments: a B-spline method, dims ≥ 2 and as many 0 / 1 flags.
void checkFlagsOverload(const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims, Method method) {
  if (method != Method::BSpline && method != Method::BSplineCubes)
    throw InvalidArgument("method: only the B-spline methods place crossings without the lattice's values");
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) throw InvalidArgument("values: every extent must be at least 2");
  if (inside.size() != dims[0] * dims[1] * dims[2]) throw InvalidArgument("inside: not dims[0] · dims[1] · dims[2] flags");
  checkFlags(inside);
}

/// The extraction over the 0 / 1 inside flags; \p f (the lattice's values) only for the linear
/// methods. \p sink null: the surface goes into \p out, allocated once at its exact size;
/// otherwise chunk by chunk to \p sink.
void extractSurface(const double* f, const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                    const wavelet::BSplineField* field, double tau, Method method, unsigned threads,
                    const SurfaceSink* sink, IndexedSurface* out);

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
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const double* f = values.data();
  std::vector<std::uint8_t> inside(values.size());
  const std::size_t plane = nx * ny;
  parallelFor(nz, threads, [&](std::size_t z) {
    for (std::size_t i = plane * z; i < plane * (z + 1); ++i) inside[i] = f[i] > tau;
  });
  IndexedSurface out;
  extractSurface(f, inside, dims, field, tau, method, threads, nullptr, &out);
  return out;
}

IndexedSurface gridIsosurface(const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                              const wavelet::BSplineField& field, double tau, Method method, unsigned threads) {
  IndexedSurface out;
  checkFlagsOverload(inside, dims, method);
  extractSurface(nullptr, inside, dims, &field, tau, method, threads, nullptr, &out);
  return out;
}

void gridIsosurface(const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                    const wavelet::BSplineField& field, double tau, Method method, const SurfaceSink& sink,
                    unsigned threads) {
  checkFlagsOverload(inside, dims, method);
  extractSurface(nullptr, inside, dims, &field, tau, method, threads, &sink, nullptr);
}

namespace {

void extractSurface(const double* f, const std::vector<std::uint8_t>& inside, const std::array<std::size_t, 3>& dims,
                    const wavelet::BSplineField* field, double tau, Method method, unsigned threads,
                    const SurfaceSink* sink, IndexedSurface* out) {
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  std::optional<LatticeEdgeSpline> spline;
  if (method == Method::BSpline || method == Method::BSplineCubes) {
    if (field == nullptr) throw InvalidArgument("field: the B-spline method needs a field");
    spline.emplace(*field, std::array<std::size_t, 3>{nx, ny, nz});
  }
  const Extraction ex(nx, ny, nz, f, inside.data(), spline ? &*spline : nullptr,
                      method == Method::MarchingCubes || method == Method::BSplineCubes ? &marchingCubesTable()
                                                                                         : &kuhnTetrahedraTable(),
                      tau);
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t layers = nz - 1;
  const std::size_t chunks = std::min<std::size_t>(layers, threads == 1 ? 1 : 4 * std::size_t(threads));

  // Pass 1: every chunk's vertices and triangles; their sums place each chunk's output.
  std::vector<ChunkCount> counts(chunks);
  parallelFor(chunks, threads, [&](std::size_t c) { counts[c] = ex.count(c * layers / chunks, (c + 1) * layers / chunks); });
  std::vector<std::uint32_t> firstId(chunks + 1, 0);
  std::vector<std::size_t> firstTriangle(chunks + 1, 0);
  for (std::size_t c = 0; c < chunks; ++c) {
    if (firstId[c] + counts[c].vertices >= std::numeric_limits<std::uint32_t>::max())
      throw InvalidArgument("values: more than 2^32 − 1 isosurface vertices");
    firstId[c + 1] = firstId[c] + std::uint32_t(counts[c].vertices);
    firstTriangle[c + 1] = firstTriangle[c] + counts[c].triangles;
  }

  // Pass 2: each chunk fills its part.
  if (out != nullptr) {
    out->points.resize(firstId[chunks]);
    out->triangles.resize(firstTriangle[chunks]);
    parallelFor(chunks, threads, [&](std::size_t c) {
      ex.fill(counts[c], {out->points.data() + firstId[c], out->triangles.data() + firstTriangle[c], firstId[c]});
    });
    return;
  }
  // Streamed: a chunk's pieces go to the sink in order, as soon as every chunk below is out.
  struct Piece {
    IndexedSurface surface;
    bool ready = false;
  };
  std::vector<Piece> pieces(chunks);
  std::size_t emitted = 0;
  std::mutex mutex; // guards pieces[].ready, emitted and the sink
  parallelFor(chunks, threads, [&](std::size_t c) {
    IndexedSurface part;
    part.points.resize(counts[c].vertices);
    part.triangles.resize(counts[c].triangles);
    ex.fill(counts[c], {part.points.data(), part.triangles.data(), firstId[c]});
    const std::lock_guard<std::mutex> lock(mutex);
    pieces[c].surface = std::move(part);
    pieces[c].ready = true;
    for (; emitted < chunks && pieces[emitted].ready; ++emitted) {
      (*sink)(pieces[emitted].surface.points, pieces[emitted].surface.triangles);
      pieces[emitted].surface = IndexedSurface{};
    }
  });
}

} // namespace

} // namespace splinewave::implicit
