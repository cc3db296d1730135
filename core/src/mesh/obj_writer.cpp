// SPDX-License-Identifier: AGPL-3.0-or-later
// OBJ export. The text is formatted here rather than by OpenMesh: OpenMesh 9's OBJ writer goes
// through Vec3f (ExporterT::point), which rounds world coordinates to float — 0.25–0.5 m on a
// UTM northing — so points are printed from the world geometry at 15 significant digits.
// Both writers stream the text through a small buffer: neither the world geometry nor the text
// is held whole (a large isosurface's OBJ is several times its triangles' size in memory).
#include "splinewave/mesh/obj_writer.hpp"

#include "buffered_file.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <charconv>
#include <string>

namespace splinewave::mesh {

namespace {

constexpr const char* kHeader = "# splinewave OBJ export (world coordinates)\n";

void appendNumber(std::string& out, double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 15);
  out.append(buffer, r.ptr);
}

void appendIndex(std::string& out, std::int64_t zeroBased) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, zeroBased + 1);
  out.append(buffer, r.ptr);
}

void appendVertex(std::string& out, const std::array<double, 3>& q) {
  out += 'v';
  for (double x : q) {
    out += ' ';
    appendNumber(out, x);
  }
  out += '\n';
}

void appendFace(std::string& out, const std::array<std::int64_t, 3>& t) {
  out += 'f';
  for (std::int64_t i : t) {
    out += ' ';
    appendIndex(out, i);
  }
  out += '\n';
}

} // namespace

MeshCounts writeObj(const std::string& path, const TriMesh* triangles, std::span<const Polyline3> lines,
                    const WorldTransform& transform, std::span<const TriangleSet> triangleSets) {
  const MeshContent content{triangles, nullptr, lines, triangleSets};
  std::size_t triangleCount = triangles != nullptr ? triangles->n_faces() : 0, lineCount = 0;
  for (const auto& s : triangleSets) triangleCount += s.triangles.size();
  for (const auto& l : lines) lineCount += l.points.empty() ? 0 : 1;
  if (triangleCount == 0 && lineCount == 0)
    throw InvalidArgument(path + ": nothing to export (no triangles and no polylines)");
  util::AtomicFile file(path);
  MeshCounts counts;
  {
    detail::BufferedFile out(file.tempPath(), path);
    out.text = kHeader;
    forEachWorldPoint(content, transform, [&](const std::array<double, 3>& q, double) {
      appendVertex(out.text, q);
      out.flushIfFull();
      ++counts.points;
    });
    forEachWorldTriangle(content, transform, [&](const std::array<std::int64_t, 3>& t) {
      appendFace(out.text, t);
      out.flushIfFull();
      ++counts.triangles;
    });
    forEachWorldLine(content, [&](std::span<const std::int64_t> ids) {
      out.text += 'l';
      for (std::int64_t i : ids) {
        out.text += ' ';
        appendIndex(out.text, i);
      }
      out.text += '\n';
      out.flushIfFull();
      ++counts.polylines;
    });
    out.close();
  }
  file.commit();
  return counts;
}

ObjStreamWriter::ObjStreamWriter(const std::string& path, const WorldTransform& transform)
    : m_transform(transform), m_flip(transform.mirrors()), m_file(path), m_facesFile(path, ".faces"),
      m_points(std::make_unique<detail::BufferedFile>(m_file.tempPath(), path)),
      m_faces(std::make_unique<detail::BufferedFile>(m_facesFile.tempPath(), path)) {
  m_points->text = kHeader;
}

ObjStreamWriter::~ObjStreamWriter() = default;

void ObjStreamWriter::beginSet() { m_setBase = m_counts.points; }

void ObjStreamWriter::points(std::span<const std::array<double, 3>> points) {
  for (const auto& p : points) {
    appendVertex(m_points->text, m_transform.apply(p));
    m_points->flushIfFull();
  }
  m_counts.points += points.size();
}

void ObjStreamWriter::triangles(std::span<const std::array<std::uint32_t, 3>> triangles) {
  const auto base = std::int64_t(m_setBase);
  for (const auto& t : triangles) {
    std::array<std::int64_t, 3> ids{base + t[0], base + t[1], base + t[2]};
    if (m_flip) std::swap(ids[1], ids[2]);
    appendFace(m_faces->text, ids);
    m_faces->flushIfFull();
  }
  m_counts.triangles += triangles.size();
}

MeshCounts ObjStreamWriter::commit() {
  if (m_counts.triangles == 0)
    throw InvalidArgument(m_file.targetPath() + ": nothing to export (no triangles and no polylines)");
  m_faces->close();
  m_points->append(m_facesFile.tempPath());
  m_points->close();
  m_file.commit();
  return m_counts;
}

} // namespace splinewave::mesh
