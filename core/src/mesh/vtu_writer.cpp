// SPDX-License-Identifier: AGPL-3.0-or-later
// VTK XML UnstructuredGrid writer (VTK file format 1.0, appended raw binary, UInt64 headers).
#include "splinewave/mesh/vtu_writer.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace splinewave::mesh {

namespace {

static_assert(std::endian::native == std::endian::little, "the VTU writer assumes a little-endian host");

constexpr std::uint8_t kVtkPolyLine = 4, kVtkTriangle = 5, kVtkTetra = 10;

struct Cells {
  std::vector<double> points; // xyz, world
  std::vector<double> values;
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;

  void close(std::uint8_t type) {
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(type);
  }
  std::int64_t addPoint(const std::array<double, 3>& p, double value) {
    points.insert(points.end(), p.begin(), p.end());
    values.push_back(value);
    return static_cast<std::int64_t>(values.size() - 1);
  }
};

void addTriangles(Cells& c, const TriMesh& mesh, const WorldTransform& t) {
  const auto value = findValueProperty(mesh);
  const auto base = static_cast<std::int64_t>(c.values.size());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    c.addPoint(t.apply({p[0], p[1], p[2]}), value.is_valid() ? mesh.property(value, v) : p[2]);
  }
  const bool flip = t.mirrors();
  for (auto f : mesh.faces()) {
    std::array<std::int64_t, 3> ids{};
    int n = 0;
    for (auto fv : mesh.fv_range(f)) ids[n++] = base + fv.idx();
    if (flip) std::swap(ids[1], ids[2]);
    c.connectivity.insert(c.connectivity.end(), ids.begin(), ids.end());
    c.close(kVtkTriangle);
  }
}

void addTetrahedra(Cells& c, const TetMesh& mesh, const WorldTransform& t) {
  if (mesh.values.size() != mesh.points.size())
    throw InvalidArgument("TetMesh: " + std::to_string(mesh.values.size()) + " values for " +
                          std::to_string(mesh.points.size()) + " points");
  const auto base = static_cast<std::int64_t>(c.values.size());
  for (std::size_t i = 0; i < mesh.points.size(); ++i) c.addPoint(t.apply(mesh.points[i]), mesh.values[i]);
  const bool flip = t.mirrors();
  for (const auto& tet : mesh.tets) {
    std::array<std::int64_t, 4> ids{base + tet[0], base + tet[1], base + tet[2], base + tet[3]};
    if (flip) std::swap(ids[2], ids[3]);
    c.connectivity.insert(c.connectivity.end(), ids.begin(), ids.end());
    c.close(kVtkTetra);
  }
}

void addTriangleSet(Cells& c, const TriangleSet& set, const WorldTransform& t) {
  const auto base = static_cast<std::int64_t>(c.values.size());
  for (const auto& p : set.points) c.addPoint(t.apply(p), set.value);
  const bool flip = t.mirrors();
  for (const auto& tri : set.triangles) {
    std::array<std::int64_t, 3> ids{base + tri[0], base + tri[1], base + tri[2]};
    if (flip) std::swap(ids[1], ids[2]);
    c.connectivity.insert(c.connectivity.end(), ids.begin(), ids.end());
    c.close(kVtkTriangle);
  }
}

void addLines(Cells& c, std::span<const Polyline3> lines, const WorldTransform& t) {
  for (const Polyline3& line : lines) {
    if (line.points.empty()) continue;
    const std::int64_t first = static_cast<std::int64_t>(c.values.size());
    for (const auto& p : line.points) c.connectivity.push_back(c.addPoint(t.apply(p), line.value));
    if (line.closed && line.points.size() > 2) c.connectivity.push_back(first);
    c.close(kVtkPolyLine);
  }
}

/// Appends one raw block (UInt64 byte count, then the bytes) and returns its offset.
template <class T> std::uint64_t appendBlock(std::string& data, const std::vector<T>& v) {
  const std::uint64_t offset = data.size();
  const std::uint64_t bytes = v.size() * sizeof(T);
  data.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  if (bytes > 0) data.append(reinterpret_cast<const char*>(v.data()), bytes);
  return offset;
}

} // namespace

void writeVtu(const std::string& path, const VtuContent& content, const WorldTransform& transform) {
  Cells c;
  if (content.triangles != nullptr) addTriangles(c, *content.triangles, transform);
  if (content.tetrahedra != nullptr) addTetrahedra(c, *content.tetrahedra, transform);
  for (const TriangleSet& set : content.triangleSets) addTriangleSet(c, set, transform);
  addLines(c, content.lines, transform);
  if (c.types.empty()) throw InvalidArgument(path + ": nothing to export (no cells)");

  std::string data;
  const std::uint64_t oValues = appendBlock(data, c.values);
  const std::uint64_t oPoints = appendBlock(data, c.points);
  const std::uint64_t oConn = appendBlock(data, c.connectivity);
  const std::uint64_t oOffsets = appendBlock(data, c.offsets);
  const std::uint64_t oTypes = appendBlock(data, c.types);

  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << c.values.size() << "\" NumberOfCells=\"" << c.types.size() << "\">\n"
      << "      <PointData Scalars=\"value\">\n"
      << "        <DataArray type=\"Float64\" Name=\"value\" format=\"appended\" offset=\"" << oValues << "\"/>\n"
      << "      </PointData>\n"
      << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" << oPoints
      << "\"/>\n"
      << "      </Points>\n"
      << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"" << oConn << "\"/>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"" << oOffsets << "\"/>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" << oTypes << "\"/>\n"
      << "      </Cells>\n"
      << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "  <AppendedData encoding=\"raw\">\n   _";
  const std::string head = xml.str();
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";

  util::AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    out.write(head.data(), static_cast<std::streamsize>(head.size()));
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    out.write(tail.data(), static_cast<std::streamsize>(tail.size()));
    out.close();
    if (!out) throw FileError(path, "write failed (disk full?)");
  }
  file.commit();
}

} // namespace splinewave::mesh
