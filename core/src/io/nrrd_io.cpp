// SPDX-License-Identifier: AGPL-3.0-or-later
// NRRD reader and writer (teem's NRRD file format specification, NRRD0001–NRRD0005).
#include "splinewave/io/nrrd_io.hpp"

#include "path_util.hpp"
#include "sample_payload.hpp"
#include "text_header.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/io/medical_affine.hpp"
#include "splinewave/io/output_values.hpp"

#include <array>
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

std::optional<ValueType> nrrdType(const std::string& name) {
  static const std::map<std::string, ValueType> types = {
      {"signed char", ValueType::Int8},     {"int8", ValueType::Int8},           {"int8_t", ValueType::Int8},
      {"uchar", ValueType::UInt8},          {"unsigned char", ValueType::UInt8}, {"uint8", ValueType::UInt8},
      {"uint8_t", ValueType::UInt8},        {"short", ValueType::Int16},         {"short int", ValueType::Int16},
      {"signed short", ValueType::Int16},   {"signed short int", ValueType::Int16}, {"int16", ValueType::Int16},
      {"int16_t", ValueType::Int16},        {"ushort", ValueType::UInt16},       {"unsigned short", ValueType::UInt16},
      {"unsigned short int", ValueType::UInt16}, {"uint16", ValueType::UInt16}, {"uint16_t", ValueType::UInt16},
      {"int", ValueType::Int32},            {"signed int", ValueType::Int32},    {"int32", ValueType::Int32},
      {"int32_t", ValueType::Int32},        {"uint", ValueType::UInt32},         {"unsigned int", ValueType::UInt32},
      {"uint32", ValueType::UInt32},        {"uint32_t", ValueType::UInt32},     {"float", ValueType::Float32},
      {"double", ValueType::Float64}};
  const auto it = types.find(name);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

const char* nrrdTypeName(ValueType t) {
  switch (t) {
  case ValueType::Int8: return "int8";
  case ValueType::UInt8: return "uint8";
  case ValueType::Int16: return "int16";
  case ValueType::UInt16: return "uint16";
  case ValueType::Int32: return "int32";
  case ValueType::UInt32: return "uint32";
  case ValueType::Float32: return "float";
  case ValueType::Float64: return "double";
  }
  return "double";
}

/// "(x,y,z)" → numbers; throws naming the field.
std::vector<double> parseVector(const std::string& path, const HeaderField& f, const std::string& text,
                                std::size_t expected) {
  const std::string t = trim(text);
  if (t.size() < 2 || t.front() != '(' || t.back() != ')')
    throw FileError(path, where(f) + "'" + text + "' is not a vector like (1,0,0)");
  std::string inner = t.substr(1, t.size() - 2);
  for (char& c : inner)
    if (c == ',') c = ' ';
  HeaderField inside = f;
  inside.value = inner;
  return parseNumbers(path, inside, int(expected));
}

/// The vectors of a "space directions" value: one "(…)" or "none" per axis.
std::vector<std::optional<std::vector<double>>> parseDirections(const std::string& path, const HeaderField& f,
                                                                std::size_t axes, std::size_t spaceDim) {
  std::vector<std::optional<std::vector<double>>> out;
  std::string v = f.value;
  std::size_t i = 0;
  while (i < v.size()) {
    while (i < v.size() && (v[i] == ' ' || v[i] == '\t')) ++i;
    if (i >= v.size()) break;
    if (v.compare(i, 4, "none") == 0) {
      out.emplace_back(std::nullopt);
      i += 4;
      continue;
    }
    const auto close = v.find(')', i);
    if (v[i] != '(' || close == std::string::npos)
      throw FileError(path, where(f) + "'" + v.substr(i) + "' is neither a vector like (1,0,0) nor none");
    out.emplace_back(parseVector(path, f, v.substr(i, close - i + 1), spaceDim));
    i = close + 1;
  }
  if (out.size() != axes)
    throw FileError(path, where(f) + std::to_string(out.size()) + " entries for " + std::to_string(axes) + " axes");
  return out;
}

struct Header {
  std::vector<HeaderField> fields;
  std::uint64_t dataOffset = 0; ///< byte after the blank line (attached data)
};

Header readHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open for reading");
  Header h;
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD000", 0) != 0 || line.size() < 8)
    throw FileError(path, "not a NRRD file: line 1 must be the magic NRRD0001 … NRRD0005");
  const int version = line[7] - '0';
  if (version < 1 || version > 5) throw FileError(path, "line 1: unsupported NRRD version '" + trim(line) + "'");
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (number > 10000) throw FileError(path, "header has no end (no blank line within 10000 lines)");
    const std::string t = trim(line);
    if (t.empty()) break;
    if (t[0] == '#') continue;
    const auto kv = t.find(":=");
    const auto colon = t.find(": ");
    if (kv != std::string::npos && (colon == std::string::npos || kv < colon)) continue; // key/value pairs
    if (colon == std::string::npos)
      throw FileError(path, "line " + std::to_string(number) + ": '" + t + "' is not a 'field: value' line");
    h.fields.push_back({number, lower(t.substr(0, colon)), trim(t.substr(colon + 2))});
  }
  h.dataOffset = in.eof() ? fs::file_size(path) : std::uint64_t(in.tellg());
  return h;
}

} // namespace

grid::Grid readNrrd(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError(path, "file not found");
  const Header h = readHeader(path);
  std::map<std::string, const HeaderField*> field;
  for (const HeaderField& f : h.fields) {
    std::string key = f.key;
    if (key == "datafile") key = "data file";
    if (key == "lineskip") key = "line skip";
    if (key == "byteskip") key = "byte skip";
    field[key] = &f;
  }
  const auto require = [&](const std::string& key) -> const HeaderField& {
    const auto it = field.find(key);
    if (it == field.end()) throw FileError(path, "missing required field '" + key + "'");
    return *it->second;
  };
  const HeaderField& typeField = require("type");
  const auto type = nrrdType(lower(typeField.value));
  if (!type)
    throw FileError(path, where(typeField) + "unsupported type '" + typeField.value +
                              "' (int8, uint8, int16, uint16, int32, uint32, float, double)");
  const HeaderField& dimField = require("dimension");
  const std::int64_t dimension = parseInteger(path, dimField);
  if (dimension < 1 || dimension > 16) throw FileError(path, where(dimField) + "must be 1 … 16");
  const HeaderField& sizesField = require("sizes");
  const std::vector<std::uint64_t> sizes = parseCounts(path, sizesField, int(dimension), 1);
  const auto count = grid::checkedSampleCount(sizes);
  if (!count) throw FileError(path, where(sizesField) + "more than 2^34 samples");
  const HeaderField& encField = require("encoding");
  const std::string enc = lower(encField.value);
  PayloadSource source;
  if (enc == "raw") source.encoding = PayloadEncoding::Raw;
  else if (enc == "gzip" || enc == "gz") source.encoding = PayloadEncoding::Deflate;
  else if (enc == "text" || enc == "txt" || enc == "ascii") source.encoding = PayloadEncoding::Text;
  else
    throw FileError(path, where(encField) + "unsupported encoding '" + encField.value + "' (raw, gzip, text)");
  bool bigEndian = false;
  if (field.count("endian")) {
    const std::string e = lower(field["endian"]->value);
    if (e != "little" && e != "big") throw FileError(path, where(*field["endian"]) + "must be little or big");
    bigEndian = e == "big";
  } else if (grid::valueTypeSize(*type) > 1 && source.encoding != PayloadEncoding::Text) {
    throw FileError(path, "missing required field 'endian' (type " + typeField.value + " has more than one byte)");
  }

  source.file = path;
  source.offset = h.dataOffset;
  if (field.count("data file")) {
    const HeaderField& df = *field["data file"];
    const std::vector<std::string> w = words(df.value);
    if (w.empty() || w[0] == "LIST" || w.size() > 1)
      throw FileError(path, where(df) + "multiple data files ('" + df.value + "') are not supported");
    fs::path data(df.value);
    if (data.is_relative()) data = fs::path(path).parent_path() / data;
    source.file = data.string();
    source.offset = 0;
    if (!fs::exists(source.file, ec)) throw FileError(path, where(df) + "data file " + source.file + " not found");
    if (detail::endsWith(lower(source.file), ".gz") && source.encoding == PayloadEncoding::Raw)
      throw FileError(path, where(encField) + "raw, but the data file " + source.file + " ends in .gz");
  }
  if (field.count("line skip")) {
    const std::int64_t n = parseInteger(path, *field["line skip"]);
    if (n < 0) throw FileError(path, where(*field["line skip"]) + "must not be negative");
    source.lineSkip = std::uint64_t(n);
  }
  if (field.count("byte skip")) {
    const std::int64_t n = parseInteger(path, *field["byte skip"]);
    if (n == -1 && source.encoding == PayloadEncoding::Raw) source.fromEnd = true;
    else if (n < 0) throw FileError(path, where(*field["byte skip"]) + "must be ≥ 0 (or −1 with raw encoding)");
    else if (source.encoding == PayloadEncoding::Deflate) source.skipAfterDecoding = std::uint64_t(n);
    else source.offset += std::uint64_t(n);
  }

  grid::Grid g;
  g.dims.assign(sizes.begin(), sizes.end());
  g.sourceType = *type;
  g.spacing.assign(g.rank(), 1.0);
  g.origin.assign(g.rank(), 0.0);

  // Geometry: space + space directions + space origin, or spacings + axis mins.
  std::size_t spaceDim = 0;
  std::optional<std::array<double, 3>> toRas; // anatomical space: RAS = toRas ⊙ space coordinates
  if (field.count("space")) {
    const HeaderField& sf = *field["space"];
    const std::string s = lower(sf.value);
    if (s == "right-anterior-superior" || s == "ras") toRas = std::array<double, 3>{1, 1, 1};
    else if (s == "left-posterior-superior" || s == "lps" || s == "scanner-xyz") toRas = std::array<double, 3>{-1, -1, 1};
    else if (s == "left-anterior-superior" || s == "las") toRas = std::array<double, 3>{-1, 1, 1};
    else if (s != "3d-right-handed" && s != "3d-left-handed")
      throw FileError(path, where(sf) + "unsupported space '" + sf.value + "'");
    spaceDim = 3;
  }
  if (field.count("space dimension")) {
    if (spaceDim != 0) throw FileError(path, where(*field["space dimension"]) + "given together with 'space'");
    const std::int64_t n = parseInteger(path, *field["space dimension"]);
    if (n < 1 || n > 16) throw FileError(path, where(*field["space dimension"]) + "must be 1 … 16");
    spaceDim = std::size_t(n);
  }
  if (spaceDim > 0 && field.count("space directions")) {
    const auto dirs = parseDirections(path, *field["space directions"], g.rank(), spaceDim);
    std::size_t spatial = 0;
    while (spatial < dirs.size() && dirs[spatial]) ++spatial;
    for (std::size_t a = spatial; a < dirs.size(); ++a)
      if (dirs[a])
        throw FileError(path, where(*field["space directions"]) + "axis " + std::to_string(a) +
                                  " has a direction after a non-spatial axis ('none'); the spatial axes must come first");
    std::vector<double> origin(spaceDim, 0.0);
    if (field.count("space origin")) origin = parseVector(path, *field["space origin"], field["space origin"]->value, spaceDim);
    if (toRas && spatial == 3) {
      IndexToWorld a;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) a.linear[r][c] = (*toRas)[r] * (*dirs[std::size_t(c)])[std::size_t(r)];
        a.offset[r] = (*toRas)[r] * origin[std::size_t(r)];
      }
      setIndexToWorld(g, a);
    } else {
      for (std::size_t c = 0; c < spatial; ++c) {
        double n2 = 0;
        for (double x : *dirs[c]) n2 += x * x;
        g.spacing[c] = std::sqrt(n2);
        if (c < spaceDim) g.origin[c] = origin[c];
      }
    }
  } else if (field.count("spacings") || field.count("axis mins")) {
    const auto perAxis = [&](const char* key, std::vector<double>& out) {
      if (!field.count(key)) return;
      const HeaderField& f = *field[key];
      const std::vector<std::string> w = words(f.value);
      if (w.size() != g.rank())
        throw FileError(path, where(f) + std::to_string(w.size()) + " entries for " + std::to_string(g.rank()) + " axes");
      for (std::size_t a = 0; a < w.size(); ++a) {
        if (lower(w[a]) == "nan") continue;
        HeaderField one = f;
        one.value = w[a];
        out[a] = parseNumbers(path, one, 1)[0];
      }
    };
    perAxis("spacings", g.spacing);
    perAxis("axis mins", g.origin);
    for (double& s : g.spacing) s = s > 0 ? s : (s < 0 ? -s : 1.0);
  }

  g.values = readPayload(path, source, *type, bigEndian, *count);
  flagNanSamples(g);
  return g;
}

void writeNrrd(const grid::Grid& g, const std::string& path) {
  checkGridForWriting(g, path);
  if (g.rank() > 16) throw FileError(path, "NRRD holds at most 16 axes");
  const ValueType type = unscaledStorageType(g);
  const bool detached = endsWith(lower(path), ".nhdr");
  std::ostringstream h;
  h.precision(17);
  h << "NRRD0004\n# splinewave export\ntype: " << nrrdTypeName(type) << "\ndimension: " << g.rank() << "\nsizes:";
  for (std::size_t d : g.dims) h << ' ' << d;
  h << "\n";
  if (g.rank() == 3) {
    const IndexToWorld a = indexToWorld(g);
    h << "space: right-anterior-superior\nspace directions:";
    for (int c = 0; c < 3; ++c) {
      const auto v = a.column(c);
      h << " (" << v[0] + 0.0 << ',' << v[1] + 0.0 << ',' << v[2] + 0.0 << ')'; // + 0.0: no "-0"
    }
    h << "\nspace origin: (" << a.offset[0] + 0.0 << ',' << a.offset[1] + 0.0 << ',' << a.offset[2] + 0.0 << ")\n";
    h << "kinds: domain domain domain\n";
  } else {
    h << "spacings:";
    for (std::size_t a = 0; a < g.rank(); ++a) h << ' ' << (a < g.spacing.size() ? g.spacing[a] : 1.0);
    h << "\naxis mins:";
    for (std::size_t a = 0; a < g.rank(); ++a) h << ' ' << (a < g.origin.size() ? g.origin[a] : 0.0);
    h << "\n";
  }
  h << "endian: little\nencoding: " << (detached ? "raw" : "gzip") << "\n";
  const std::string data = encodePayload(path, valuesToStore(g, type), type, !detached, true);
  writeHeaderAndData(path, h.str(), data, detached, "\n", "data file: ");
}

} // namespace splinewave::io
