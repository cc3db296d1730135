// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// VTK XML files with raw appended data (file format 1.0, UInt64 headers, little endian), shared
// by the .vtu and .vtp writers (internal to core/src/mesh).
#include "splinewave/util/atomic_file.hpp"

#include <bit>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace splinewave::mesh::detail {

static_assert(std::endian::native == std::endian::little, "the VTK XML writers assume a little-endian host");

/// Collects appended blocks and the XML that refers to them.
class VtkXmlAppended {
public:
  /// `<DataArray type=… Name=… NumberOfComponents=… format="appended" offset=…/>` for \p v,
  /// whose bytes are appended (UInt64 byte count first). \p name may be empty.
  template <class T>
  std::string array(const char* vtkType, const std::string& name, const std::vector<T>& v, int components = 1) {
    const std::uint64_t offset = m_data.size();
    const std::uint64_t bytes = v.size() * sizeof(T);
    m_data.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    if (bytes > 0) m_data.append(reinterpret_cast<const char*>(v.data()), bytes);
    std::ostringstream s;
    s << "<DataArray type=\"" << vtkType << "\"";
    if (!name.empty()) s << " Name=\"" << name << "\"";
    if (components != 1) s << " NumberOfComponents=\"" << components << "\"";
    s << " format=\"appended\" offset=\"" << offset << "\"/>";
    return s.str();
  }

  /// Writes \p dataSetType's file: the XML header, \p body (the <Piece> element), then the
  /// appended data. Atomic; throws FileError naming \p path.
  void write(const std::string& path, const char* dataSetType, const std::string& body) const {
    const std::string head = std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"") + dataSetType +
                             "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" +
                             dataSetType + ">\n" + body + "  </" + dataSetType +
                             ">\n  <AppendedData encoding=\"raw\">\n   _";
    util::writeFileAtomically(path, {head, m_data, "\n  </AppendedData>\n</VTKFile>\n"});
  }

private:
  std::string m_data;
};

} // namespace splinewave::mesh::detail
