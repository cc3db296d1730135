// SPDX-License-Identifier: AGPL-3.0-or-later
// Raw binary + JSON sidecar reader and writer (see raw_io.hpp).
#include "splinewave/io/raw_io.hpp"

#include "path_util.hpp"
#include "sample_payload.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/io/output_values.hpp"
#include "splinewave/io/sample_codec.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace splinewave::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using detail::endsWith;

std::string dimsText(const std::vector<std::uint64_t>& dims) {
  std::string s;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    if (i) s += 'x';
    s += std::to_string(dims[i]);
  }
  return s;
}

std::vector<double> readNumberArray(const json& j, const char* key, std::size_t rank,
                                    double fallback, const std::string& path) {
  if (!j.contains(key) || j[key].is_null()) return std::vector<double>(rank, fallback);
  const json& a = j[key];
  if (!a.is_array() || a.size() != rank)
    throw FileError(path, std::string("sidecar field \"") + key + "\" must be an array of " +
                              std::to_string(rank) + " numbers (one per dim)");
  std::vector<double> out;
  for (const json& v : a) {
    if (!v.is_number()) throw FileError(path, std::string("sidecar field \"") + key + "\" holds a non-number");
    out.push_back(v.get<double>());
  }
  return out;
}

} // namespace

RawPaths rawPaths(const std::string& path) {
  std::string base = path;
  if (endsWith(path, ".raw") || endsWith(path, ".json")) base = fs::path(path).replace_extension().string();
  return {base + ".raw", base + ".json"};
}

grid::Grid readRaw(const std::string& path) {
  const RawPaths paths = rawPaths(path);
  std::error_code ec;
  if (!fs::exists(paths.raw, ec)) throw FileError(paths.raw, "file not found");
  if (!fs::exists(paths.json, ec))
    throw FileError(paths.json, "missing sidecar: raw data " + paths.raw + " needs this JSON description");

  json j;
  {
    std::ifstream in(paths.json, std::ios::binary);
    if (!in) throw FileError(paths.json, "cannot open the sidecar for reading");
    try {
      j = json::parse(in);
    } catch (const json::parse_error& e) {
      throw FileError(paths.json, "malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
    }
  }
  if (!j.is_object()) throw FileError(paths.json, "sidecar must be a JSON object");

  // dims
  if (!j.contains("dims")) throw FileError(paths.json, "sidecar lacks the required field \"dims\"");
  const json& jd = j["dims"];
  if (!jd.is_array() || jd.empty())
    throw FileError(paths.json, "sidecar field \"dims\" must be a non-empty array of positive integers");
  std::vector<std::uint64_t> dims;
  for (const json& d : jd) {
    if (d.is_number_unsigned()) {
      dims.push_back(d.get<std::uint64_t>());
    } else if (d.is_number_integer() && d.get<std::int64_t>() >= 0) {
      dims.push_back(std::uint64_t(d.get<std::int64_t>()));
    } else {
      throw FileError(paths.json, "sidecar field \"dims\" must hold positive integers, found " + d.dump());
    }
  }
  const auto count = grid::checkedSampleCount(dims);
  if (!count)
    throw FileError(paths.json, "invalid dims " + dimsText(dims) +
                                    ": every dim must be at least 1 and the product at most 2^34 samples");

  // type
  if (!j.contains("type")) throw FileError(paths.json, "sidecar lacks the required field \"type\"");
  if (!j["type"].is_string()) throw FileError(paths.json, "sidecar field \"type\" must be a string");
  const std::string typeName = j["type"].get<std::string>();
  const auto type = grid::parseValueType(typeName);
  if (!type)
    throw FileError(paths.json, "unsupported value type \"" + typeName +
                                    "\" (expected uint8, int8, uint16, int16, uint32, int32, float32 or float64)");

  // byte order
  bool bigEndian = false;
  if (j.contains("byte_order")) {
    const json& bo = j["byte_order"];
    if (!bo.is_string() || (bo != "little" && bo != "big"))
      throw FileError(paths.json, "sidecar field \"byte_order\" must be \"little\" or \"big\", found " + bo.dump());
    bigEndian = bo == "big";
  }

  grid::Grid g;
  g.dims.assign(dims.begin(), dims.end());
  g.sourceType = *type;
  g.spacing = readNumberArray(j, "spacing", dims.size(), 1.0, paths.json);
  g.origin = readNumberArray(j, "origin", dims.size(), 0.0, paths.json);
  if (j.contains("no_data")) {
    const json& nd = j["no_data"];
    if (nd.is_null()) g.noDataValue = std::numeric_limits<double>::quiet_NaN();
    else if (nd.is_number()) g.noDataValue = nd.get<double>();
    else throw FileError(paths.json, "sidecar field \"no_data\" must be a number or null");
  }
  if (j.contains("components")) {
    const json& c = j["components"];
    if (!c.is_array()) throw FileError(paths.json, "sidecar field \"components\" must be an array of strings");
    for (const json& name : c) {
      if (!name.is_string()) throw FileError(paths.json, "sidecar field \"components\" must be an array of strings");
      g.components.push_back(name.get<std::string>());
    }
    if (g.components.size() != dims.back())
      throw FileError(paths.json, "sidecar field \"components\" names " + std::to_string(g.components.size()) +
                                      " components but the last dim is " + std::to_string(dims.back()));
  }

  // size check before allocating
  const std::uint64_t sampleSize = grid::valueTypeSize(*type);
  const std::uint64_t expected = *count * sampleSize;
  const std::uint64_t actual = fs::file_size(paths.raw, ec);
  if (ec) throw FileError(paths.raw, "cannot determine the file size: " + ec.message());
  if (actual != expected)
    throw FileError(paths.raw, "size mismatch: sidecar dims " + dimsText(dims) + " of " + typeName + " need " +
                                   std::to_string(expected) + " bytes but the file has " +
                                   std::to_string(actual) + " bytes");

  std::ifstream in(paths.raw, std::ios::binary);
  if (!in) throw FileError(paths.raw, "cannot open for reading");
  g.values.resize(std::size_t(*count));
  const bool swap = bigEndian == hostIsLittleEndian();
  constexpr std::size_t kChunk = std::size_t(1) << 20; // samples per read
  std::vector<unsigned char> buf;
  for (std::size_t done = 0; done < g.values.size();) {
    const std::size_t n = std::min(kChunk, g.values.size() - done);
    buf.resize(n * sampleSize);
    in.read(reinterpret_cast<char*>(buf.data()), std::streamsize(buf.size()));
    if (std::size_t(in.gcount()) != buf.size())
      throw FileError(paths.raw, "read failed after " + std::to_string(done * sampleSize) + " bytes");
    decodeSamples(buf.data(), n, *type, swap, g.values.data() + done);
    done += n;
  }

  // no-data mask
  const bool floatType = isFloatType(*type);
  const bool sentinel = g.noDataValue && !std::isnan(*g.noDataValue);
  if (sentinel || floatType) {
    std::vector<std::uint8_t> mask(g.values.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < g.values.size(); ++i) {
      const double v = g.values[i];
      if ((sentinel && v == *g.noDataValue) || std::isnan(v)) mask[i] = 1, any = true;
    }
    if (any) g.noData = std::move(mask);
  }
  return g;
}

namespace {

/// The samples to NAME.raw chunk by chunk; the JSON sidecar once they are all written.
class RawWriter final : public GridWriter {
public:
  RawWriter(const grid::Grid& g, std::vector<std::uint8_t> noData, const std::string& path)
      : m_paths(rawPaths(path)), m_noData(std::move(noData)), m_count{m_paths.raw, g.size()}, m_tmp(m_paths.raw) {
    checkShapeForWriting(g, m_paths.raw);
    // The sidecar has no slope/intercept: scaled values (a NIfTI or DICOM slope) go out in a
    // type that holds them instead of being clamped to the stored integer type.
    m_type = detail::unscaledStorageType(g);
    m_sentinel = noDataSentinel(g, m_type, true);
    json& j = m_sidecar;
    j["dims"] = g.dims;
    j["type"] = grid::valueTypeName(m_type);
    j["spacing"] = g.spacing.empty() ? std::vector<double>(g.rank(), 1.0) : g.spacing;
    j["origin"] = g.origin.empty() ? std::vector<double>(g.rank(), 0.0) : g.origin;
    j["byte_order"] = "little";
    const bool hasNoData = std::any_of(m_noData.begin(), m_noData.end(), [](std::uint8_t f) { return f != 0; });
    if (hasNoData || g.noDataValue) {
      if (std::isnan(m_sentinel)) j["no_data"] = nullptr;
      else j["no_data"] = m_sentinel;
    }
    if (!g.components.empty()) j["components"] = g.components;
    m_out.open(m_tmp.tempPath(), std::ios::binary | std::ios::trunc);
    if (!m_out) throw FileError(m_paths.raw, "cannot open the temporary file " + m_tmp.tempPath() + " for writing");
  }

  void append(std::span<const double> values) override {
    const std::size_t first = m_count.done;
    m_count.add(values.size());
    const std::size_t sampleSize = grid::valueTypeSize(m_type);
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    for (std::size_t done = 0; done < values.size();) {
      const std::size_t n = std::min(kChunk, values.size() - done);
      m_chunk.assign(values.begin() + std::ptrdiff_t(done), values.begin() + std::ptrdiff_t(done + n));
      if (!m_noData.empty())
        for (std::size_t i = 0; i < n; ++i)
          if (m_noData[first + done + i]) m_chunk[i] = m_sentinel;
      m_buf.resize(n * sampleSize);
      encodeSamples(m_chunk.data(), n, m_type, !hostIsLittleEndian(), m_buf.data());
      m_out.write(reinterpret_cast<const char*>(m_buf.data()), std::streamsize(m_buf.size()));
      done += n;
    }
  }

  void finish() override {
    m_count.checkComplete();
    m_out.close();
    if (!m_out) throw FileError(m_paths.raw, "write failed (disk full?)");
    m_tmp.commit();
    util::AtomicFile tmp(m_paths.json);
    {
      std::ofstream out(tmp.tempPath(), std::ios::binary | std::ios::trunc);
      if (!out) throw FileError(m_paths.json, "cannot open the temporary file " + tmp.tempPath() + " for writing");
      out << m_sidecar.dump(2) << "\n";
      out.close();
      if (!out) throw FileError(m_paths.json, "write failed (disk full?)");
    }
    tmp.commit();
  }

private:
  RawPaths m_paths;
  std::vector<std::uint8_t> m_noData;
  SampleCounter m_count;
  util::AtomicFile m_tmp;
  grid::ValueType m_type = grid::ValueType::Float64;
  double m_sentinel = 0;
  json m_sidecar;
  std::ofstream m_out;
  std::vector<double> m_chunk;
  std::vector<unsigned char> m_buf;
};

} // namespace

std::unique_ptr<GridWriter> openRawWriter(grid::Grid shape, const std::string& path) {
  return makeStreamingWriter<RawWriter>(std::move(shape), path, rawPaths(path).raw);
}

void writeRaw(const grid::Grid& g, const std::string& path) {
  checkGridForWriting(g, rawPaths(path).raw);
  RawWriter w(g, g.noData, path);
  w.append(g.values);
  w.finish();
}

} // namespace splinewave::io
