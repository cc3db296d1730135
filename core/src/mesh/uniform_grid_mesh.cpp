// SPDX-License-Identifier: AGPL-3.0-or-later
// Full-lattice triangulation and Kuhn tetrahedralization of a uniform grid (the "uniform grid"
// baseline of paper §4.2; the full-resolution input of §5).
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include "splinewave/error.hpp"

#include <cstdint>
#include <limits>
#include <string>

namespace splinewave::mesh {
namespace {

void checkDims(const std::vector<std::size_t>& dims, std::size_t rank, std::size_t valueCount) {
  if (dims.size() != rank)
    throw InvalidArgument("dims: expected " + std::to_string(rank) + " axes, got " +
                          std::to_string(dims.size()));
  std::size_t count = 1;
  for (std::size_t d : dims) {
    if (d < 2) throw InvalidArgument("dims: every extent must be at least 2");
    count *= d;
  }
  if (valueCount != count)
    throw InvalidArgument("values: expected " + std::to_string(count) + " values, got " +
                          std::to_string(valueCount));
}

} // namespace

TriMesh uniformGridTriMesh(const std::vector<std::size_t>& dims, std::span<const double> values) {
  checkDims(dims, 2, values.size());
  const std::size_t nx = dims[0], ny = dims[1];
  TriMesh mesh;
  const auto value = valueProperty(mesh);
  mesh.reserve(nx * ny, 3 * nx * ny, 2 * nx * ny);
  std::vector<OpenMesh::VertexHandle> v(nx * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t id = i + nx * j;
      v[id] = mesh.add_vertex(TriMesh::Point(double(i), double(j), values[id]));
      mesh.property(value, v[id]) = values[id];
    }
  for (std::size_t j = 0; j + 1 < ny; ++j)
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      const std::size_t a = i + nx * j, b = a + 1, c = a + nx, d = a + nx + 1;
      mesh.add_face(v[a], v[b], v[d]);
      mesh.add_face(v[a], v[d], v[c]);
    }
  return mesh;
}

const std::array<std::array<int, 4>, 6>& kuhnTetrahedra() {
  // Path 0 → e_a → e_a + e_b → 7 for each permutation (a, b, c) of the axes: its orientation
  // det[e_a, e_a + e_b, 1] is the permutation's sign, so the odd ones list their middle two
  // vertices swapped (the edge set, and so the path property, is unchanged).
  static const std::array<std::array<int, 4>, 6> tets = [] {
    std::array<std::array<int, 4>, 6> out{};
    const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    for (int p = 0; p < 6; ++p) {
      const int v1 = 1 << perms[p][0], v2 = v1 | (1 << perms[p][1]);
      if (p < 3)
        out[std::size_t(p)] = {0, v1, v2, 7};
      else
        out[std::size_t(p)] = {0, v2, v1, 7};
    }
    return out;
  }();
  return tets;
}

TetMesh uniformGridTetMesh(const std::vector<std::size_t>& dims, std::span<const double> values) {
  checkDims(dims, 3, values.size());
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  if (nx * ny * nz > std::numeric_limits<std::uint32_t>::max())
    throw InvalidArgument("dims: more than 2^32 points");
  TetMesh mesh;
  mesh.points.reserve(nx * ny * nz);
  mesh.values.assign(values.begin(), values.end());
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) mesh.points.push_back({double(i), double(j), double(k)});
  const std::size_t offset[8] = {0, 1, nx, nx + 1, nx * ny, nx * ny + 1, nx * ny + nx, nx * ny + nx + 1};
  const auto& kuhn = kuhnTetrahedra();
  mesh.tets.reserve(6 * (nx - 1) * (ny - 1) * (nz - 1));
  for (std::size_t k = 0; k + 1 < nz; ++k)
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i) {
        const std::size_t base = i + nx * (j + ny * k);
        for (const auto& t : kuhn)
          mesh.tets.push_back({std::uint32_t(base + offset[t[0]]), std::uint32_t(base + offset[t[1]]),
                               std::uint32_t(base + offset[t[2]]), std::uint32_t(base + offset[t[3]])});
      }
  return mesh;
}

} // namespace splinewave::mesh
