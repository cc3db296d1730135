// SPDX-License-Identifier: AGPL-3.0-or-later
// MetaImage reader and writer (the MetaIO text header of ITK / VTK, "Key = Value" lines ending
// with ElementDataFile).
#include "splinewave/io/metaimage_io.hpp"

#include "path_util.hpp"
#include "sample_payload.hpp"
#include "text_header.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/io/medical_affine.hpp"
#include "splinewave/io/output_values.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace splinewave::io {

namespace fs = std::filesystem;
using grid::ValueType;
using namespace detail;

namespace {

std::optional<ValueType> metaType(const std::string& name) {
  static const std::map<std::string, ValueType> types = {
      {"MET_CHAR", ValueType::Int8},    {"MET_UCHAR", ValueType::UInt8},  {"MET_SHORT", ValueType::Int16},
      {"MET_USHORT", ValueType::UInt16}, {"MET_INT", ValueType::Int32},   {"MET_UINT", ValueType::UInt32},
      {"MET_LONG", ValueType::Int32},   {"MET_ULONG", ValueType::UInt32}, {"MET_FLOAT", ValueType::Float32},
      {"MET_DOUBLE", ValueType::Float64}};
  const auto it = types.find(name);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

const char* metaTypeName(ValueType t) {
  switch (t) {
  case ValueType::Int8: return "MET_CHAR";
  case ValueType::UInt8: return "MET_UCHAR";
  case ValueType::Int16: return "MET_SHORT";
  case ValueType::UInt16: return "MET_USHORT";
  case ValueType::Int32: return "MET_INT";
  case ValueType::UInt32: return "MET_UINT";
  case ValueType::Float32: return "MET_FLOAT";
  case ValueType::Float64: return "MET_DOUBLE";
  }
  return "MET_DOUBLE";
}

bool parseBool(const std::string& path, const HeaderField& f) {
  const std::string v = lower(f.value);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  throw FileError(path, where(f) + "'" + f.value + "' is not True or False");
}

} // namespace

grid::Grid readMetaImage(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError(path, "file not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open for reading");
  std::map<std::string, HeaderField> field; // by lower-case key
  std::string line;
  int number = 0;
  std::uint64_t dataOffset = 0;
  bool sawDataFile = false;
  while (std::getline(in, line)) {
    ++number;
    if (number > 1000) throw FileError(path, "header has no ElementDataFile line within 1000 lines");
    const std::string t = trim(line);
    if (t.empty()) continue;
    const auto eq = t.find('=');
    if (eq == std::string::npos) {
      if (number == 1) throw FileError(path, "not a MetaImage file: line 1 is not a 'Key = Value' line");
      throw FileError(path, "line " + std::to_string(number) + ": '" + t + "' is not a 'Key = Value' line");
    }
    HeaderField f{number, trim(t.substr(0, eq)), trim(t.substr(eq + 1))};
    if (number == 1 && lower(f.key) != "objecttype" && lower(f.key) != "ndims")
      throw FileError(path, "not a MetaImage file: line 1 must be ObjectType or NDims, found '" + f.key + "'");
    field[lower(f.key)] = f;
    if (lower(f.key) == "elementdatafile") {
      sawDataFile = true;
      dataOffset = std::uint64_t(in.tellg());
      break;
    }
  }
  if (!sawDataFile) throw FileError(path, "missing required field 'ElementDataFile' (it ends the header)");
  const auto require = [&](const char* key, const char* name) -> const HeaderField& {
    const auto it = field.find(key);
    if (it == field.end()) throw FileError(path, std::string("missing required field '") + name + "'");
    return it->second;
  };
  if (field.count("objecttype") && lower(field["objecttype"].value) != "image")
    throw FileError(path, where(field["objecttype"]) + "'" + field["objecttype"].value + "' is not an Image");
  const HeaderField& ndimsField = require("ndims", "NDims");
  const std::int64_t ndims = parseInteger(path, ndimsField);
  if (ndims < 1 || ndims > 16) throw FileError(path, where(ndimsField) + "must be 1 … 16");
  const HeaderField& dimField = require("dimsize", "DimSize");
  const std::vector<std::uint64_t> sizes = parseCounts(path, dimField, int(ndims), 1);
  const auto count = grid::checkedSampleCount(sizes);
  if (!count) throw FileError(path, where(dimField) + "more than 2^34 samples");
  const HeaderField& typeField = require("elementtype", "ElementType");
  const auto type = metaType(typeField.value);
  if (!type)
    throw FileError(path, where(typeField) + "unsupported element type '" + typeField.value +
                              "' (MET_CHAR, MET_UCHAR, MET_SHORT, MET_USHORT, MET_INT, MET_UINT, MET_FLOAT, MET_DOUBLE)");
  if (field.count("elementnumberofchannels") && parseInteger(path, field["elementnumberofchannels"]) != 1)
    throw FileError(path, where(field["elementnumberofchannels"]) + "only single-channel images are supported");
  bool bigEndian = false;
  for (const char* key : {"binarydatabyteordermsb", "elementbyteordermsb"})
    if (field.count(key)) bigEndian = parseBool(path, field[key]);
  if (field.count("binarydata") && !parseBool(path, field["binarydata"]))
    throw FileError(path, where(field["binarydata"]) + "text (BinaryData = False) data are not supported");

  PayloadSource source;
  source.encoding = field.count("compresseddata") && parseBool(path, field["compresseddata"]) ? PayloadEncoding::Deflate
                                                                                              : PayloadEncoding::Raw;
  const HeaderField& df = field["elementdatafile"];
  const std::vector<std::string> dataWords = words(df.value);
  if (lower(df.value) == "local") {
    source.file = path;
    source.offset = dataOffset;
  } else {
    if (dataWords.size() != 1 || lower(dataWords[0]) == "list" || df.value.find('%') != std::string::npos)
      throw FileError(path, where(df) + "multiple data files ('" + df.value + "') are not supported");
    fs::path data(df.value);
    if (data.is_relative()) data = fs::path(path).parent_path() / data;
    source.file = data.string();
    if (!fs::exists(source.file, ec)) throw FileError(path, where(df) + "data file " + source.file + " not found");
  }
  if (field.count("headersize")) {
    const std::int64_t skip = parseInteger(path, field["headersize"]);
    if (skip == -1 && source.encoding == PayloadEncoding::Raw) source.fromEnd = true;
    else if (skip < 0) throw FileError(path, where(field["headersize"]) + "must be ≥ 0 (or −1 for raw data)");
    else source.offset += std::uint64_t(skip);
  }

  grid::Grid g;
  g.dims.assign(sizes.begin(), sizes.end());
  g.sourceType = *type;
  g.spacing.assign(g.rank(), 1.0);
  g.origin.assign(g.rank(), 0.0);
  const auto vectorField = [&](std::initializer_list<const char*> keys, int n) -> std::optional<std::vector<double>> {
    for (const char* key : keys)
      if (field.count(key)) return parseNumbers(path, field[key], n);
    return std::nullopt;
  };
  const int n = int(ndims);
  const auto spacing = vectorField({"elementspacing", "elementsize"}, n);
  const auto offset = vectorField({"offset", "position", "origin"}, n);
  const auto matrix = vectorField({"transformmatrix", "rotation", "orientation"}, n * n);
  if (spacing)
    for (int a = 0; a < n; ++a) {
      if (!((*spacing)[std::size_t(a)] > 0))
        throw FileError(path, where(field.count("elementspacing") ? field["elementspacing"] : field["elementsize"]) +
                                  "spacings must be positive");
      g.spacing[std::size_t(a)] = (*spacing)[std::size_t(a)];
    }
  if (offset)
    for (int a = 0; a < n; ++a) g.origin[std::size_t(a)] = (*offset)[std::size_t(a)];
  if (n == 3) {
    // LPS: TransformMatrix lists each axis's direction (ITK's reading); world = D·diag(s)·i + offset.
    IndexToWorld lps;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        lps.linear[r][c] = (matrix ? (*matrix)[std::size_t(3 * c + r)] : (r == c ? 1.0 : 0.0)) * g.spacing[std::size_t(c)];
    for (int r = 0; r < 3; ++r) lps.offset[r] = g.origin[std::size_t(r)];
    setIndexToWorld(g, lps.flippedXY());
  }

  g.values = readPayload(path, source, *type, bigEndian, *count);
  flagNanSamples(g);
  return g;
}

void writeMetaImage(const grid::Grid& g, const std::string& path) {
  checkGridForWriting(g, path);
  if (g.rank() > 16) throw FileError(path, "MetaImage holds at most 16 axes");
  const ValueType type = unscaledStorageType(g);
  const bool detached = endsWith(lower(path), ".mhd");
  const std::string data = encodePayload(path, valuesToStore(g, type), type, !detached, false);
  std::ostringstream h;
  h.precision(17);
  const std::size_t n = g.rank();
  h << "ObjectType = Image\nNDims = " << n << "\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
    << "CompressedData = " << (detached ? "False" : "True") << "\n";
  if (!detached) h << "CompressedDataSize = " << data.size() << "\n";
  std::vector<double> spacing(n, 1.0), offset(n, 0.0), matrix(n * n, 0.0);
  for (std::size_t a = 0; a < n; ++a) {
    matrix[a * n + a] = 1.0;
    if (a < g.spacing.size()) spacing[a] = g.spacing[a];
    if (a < g.origin.size()) offset[a] = g.origin[a];
  }
  if (n == 3) {
    const IndexToWorld lps = indexToWorld(g).flippedXY();
    for (std::size_t c = 0; c < 3; ++c) {
      const auto v = lps.column(int(c));
      const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      spacing[c] = len > 0 ? len : 1.0;
      for (std::size_t r = 0; r < 3; ++r) matrix[3 * c + r] = len > 0 ? v[r] / len : (r == c ? 1.0 : 0.0);
      offset[c] = lps.offset[c];
    }
  }
  const auto list = [&](const std::vector<double>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) h << (i ? " " : "") << v[i] + 0.0; // + 0.0: no "-0"
    h << "\n";
  };
  h << "TransformMatrix = ";
  list(matrix);
  h << "Offset = ";
  list(offset);
  h << "ElementSpacing = ";
  list(spacing);
  h << "DimSize =";
  for (std::size_t d : g.dims) h << ' ' << d;
  h << "\nElementType = " << metaTypeName(type) << "\n";
  writeHeaderAndData(path, h.str(), data, detached, "ElementDataFile = LOCAL\n", "ElementDataFile = ");
}

} // namespace splinewave::io
