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

#include <cstdint>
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

IndexedSurface gridIsosurface(const grid::NdArray& values, const wavelet::BSplineField* field, double tau,
                              Method method) {
  if (values.rank() != 3) throw InvalidArgument("values: a 3-D grid is required");
  const std::size_t nx = values.dims[0], ny = values.dims[1], nz = values.dims[2];
  if (nx < 2 || ny < 2 || nz < 2) throw InvalidArgument("values: every extent must be at least 2");
  std::optional<LatticeEdgeSpline> spline;
  if (method == Method::BSpline) {
    if (field == nullptr) throw InvalidArgument("field: the B-spline method needs a field");
    spline.emplace(*field, std::array<std::size_t, 3>{nx, ny, nz});
  }
  const CubeCaseTable& table = method == Method::MarchingCubes ? marchingCubesTable() : kuhnTetrahedraTable();
  const auto& edges = cubeEdges();
  const std::size_t plane = nx * ny;
  const double* f = values.data.data();

  std::vector<std::uint8_t> inside(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) inside[i] = f[i] > tau;

  IndexedSurface out;
  // Edge → vertex caches for the slab of the cube layer's bottom (z = k) and top (z = k + 1),
  // 7 directions per lattice point; kNone = not computed yet. Only the slots used are reset.
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> bottom(plane * 7, kNone), top(plane * 7, kNone);
  std::vector<std::size_t> bottomUsed, topUsed;

  auto vertex = [&](std::size_t i, std::size_t j, std::size_t k, const CubeEdge& e) -> std::uint32_t {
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
    out.points.push_back({double(ox) + t * (e.dir & 1), double(oy) + t * ((e.dir >> 1) & 1),
                          double(oz) + t * ((e.dir >> 2) & 1)});
    return slot;
  };

  // A lattice column (i, j…j+1, k…k+1) as 4 bits y + 2z; a cube's case interleaves two columns.
  static constexpr unsigned kSpread[16] = {0x00, 0x01, 0x04, 0x05, 0x10, 0x11, 0x14, 0x15,
                                           0x40, 0x41, 0x44, 0x45, 0x50, 0x51, 0x54, 0x55};
  for (std::size_t k = 0; k + 1 < nz; ++k) {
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
        for (std::uint32_t t = table.offset[bits]; t < table.offset[bits + 1]; ++t) {
          const auto& tri = table.triangles[t];
          out.triangles.push_back({vertex(i, j, k, edges[tri[0]]), vertex(i, j, k, edges[tri[1]]),
                                   vertex(i, j, k, edges[tri[2]])});
        }
      }
    }
    // The top slab becomes the next layer's bottom; its in-plane edges stay valid, the vertical
    // ones were never filled (they start at the top slab and belong to the next layer).
    for (std::size_t index : bottomUsed) bottom[index] = kNone;
    bottomUsed.clear();
    bottom.swap(top);
    bottomUsed.swap(topUsed);
  }
  if (out.points.size() > std::numeric_limits<std::uint32_t>::max())
    throw InvalidArgument("values: more than 2^32 isosurface vertices");
  return out;
}

} // namespace splinewave::implicit
