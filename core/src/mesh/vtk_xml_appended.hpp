// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// VTK XML files with raw appended data (file format 1.0, UInt64 headers, little endian), written
// as a stream, shared by the .vtu and .vtp writers (internal to core/src/mesh).
#include "buffered_file.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/world_geometry.hpp"
#include "splinewave/util/atomic_file.hpp"

#include <bit>
#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace splinewave::mesh::detail {

static_assert(std::endian::native == std::endian::little, "the VTK XML writers assume a little-endian host");

/// `<DataArray type=… Name=… NumberOfComponents=… format="appended" offset=…/>`; \p name may be empty.
inline std::string dataArrayXml(const char* vtkType, const std::string& name, int components, std::uint64_t offset) {
  std::ostringstream s;
  s << "<DataArray type=\"" << vtkType << "\"";
  if (!name.empty()) s << " Name=\"" << name << "\"";
  if (components != 1) s << " NumberOfComponents=\"" << components << "\"";
  s << " format=\"appended\" offset=\"" << offset << "\"/>";
  return s.str();
}

/// The file's text before the appended bytes, and after them.
inline std::string appendedFileHead(const char* dataSetType, const std::string& body) {
  return std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"") + dataSetType +
         "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" + dataSetType + ">\n" + body +
         "  </" + dataSetType + ">\n  <AppendedData encoding=\"raw\">\n   _";
}
inline constexpr const char* kAppendedFileTail = "\n  </AppendedData>\n</VTKFile>\n";

/// A VTK XML file with raw appended data, streamed (meshes can be too large to copy): every array is declared first (its
/// size fixes the offsets the XML names), the XML written, then each array's values given in
/// the declared order, one startArray() each. Memory: a buffer of about 1 MB.
class VtkXmlAppendedStream {
public:
  /// The DataArray element of the next array, \p count values of T.
  template <class T>
  std::string declare(const char* vtkType, const std::string& name, std::uint64_t count, int components = 1) {
    const std::uint64_t offset = m_declaredBytes;
    m_bytes.push_back(count * sizeof(T));
    m_declaredBytes += sizeof(std::uint64_t) + m_bytes.back();
    return dataArrayXml(vtkType, name, components, offset);
  }
  /// Creates \p path's temporary and writes the XML (\p body: the <Piece> element).
  void begin(const std::string& path, const char* dataSetType, const std::string& body) {
    m_file.emplace(path);
    m_out = std::make_unique<BufferedFile>(m_file->tempPath(), path);
    m_out->text = appendedFileHead(dataSetType, body);
  }
  /// Starts the next declared array (writes its byte count).
  void startArray() {
    m_out->put(m_bytes.at(m_next++));
  }
  template <class T>
  void put(const T& v) {
    m_out->put(v);
    m_written += sizeof v;
  }
  /// Closes the file and renames it into place; throws FileError when a write failed.
  void finish() {
    std::uint64_t expected = 0;
    for (std::uint64_t b : m_bytes) expected += b;
    if (m_next != m_bytes.size() || m_written != expected)
      throw InvalidArgument(m_file->targetPath() + ": the VTK arrays' bytes do not match their declared sizes (internal error)");
    m_out->text += kAppendedFileTail;
    m_out->close();
    m_file->commit();
  }

private:
  std::vector<std::uint64_t> m_bytes;
  std::uint64_t m_declaredBytes = 0, m_written = 0;
  std::size_t m_next = 0;
  std::optional<util::AtomicFile> m_file;
  std::unique_ptr<BufferedFile> m_out;
};

/// The two arrays every writer starts with, as declared: the points' values, then their world
/// coordinates (3 components).
inline void putValuesAndPoints(VtkXmlAppendedStream& file, const MeshContent& content, const WorldTransform& transform) {
  file.startArray();
  forEachWorldPoint(content, transform, [&](const std::array<double, 3>&, double value) { file.put(value); });
  file.startArray();
  forEachWorldPoint(content, transform, [&](const std::array<double, 3>& p, double) {
    for (double x : p) file.put(x);
  });
}

} // namespace splinewave::mesh::detail
