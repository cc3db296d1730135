// SPDX-License-Identifier: AGPL-3.0-or-later
// Sample data of NRRD / MetaImage files: raw, deflate (zlib) and text (see sample_payload.hpp).
#include "sample_payload.hpp"

#include "text_header.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/io/output_values.hpp"
#include "splinewave/io/sample_codec.hpp"

#include <zlib.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace splinewave::io::detail {

namespace {

std::string describe(const std::string& headerPath, const PayloadSource& s) {
  return s.file == headerPath ? std::string("the data after the header") : "data file " + s.file;
}

std::vector<unsigned char> inflateAll(const std::string& headerPath, const PayloadSource& s,
                                      const std::vector<unsigned char>& packed, std::uint64_t needed) {
  std::vector<unsigned char> out(std::size_t(needed + s.skipAfterDecoding));
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) throw FileError(headerPath, "zlib: cannot start decompression");
  z.next_in = const_cast<unsigned char*>(packed.data());
  std::size_t inDone = 0, outDone = 0;
  int rc = Z_OK;
  constexpr std::size_t kChunk = std::size_t(1) << 30;
  while (outDone < out.size()) {
    const std::size_t inLeft = packed.size() - inDone, outLeft = out.size() - outDone;
    z.next_in = const_cast<unsigned char*>(packed.data()) + inDone;
    z.avail_in = uInt(std::min(inLeft, kChunk));
    z.next_out = out.data() + outDone;
    z.avail_out = uInt(std::min(outLeft, kChunk));
    const uInt inBefore = z.avail_in, outBefore = z.avail_out;
    rc = inflate(&z, Z_NO_FLUSH);
    inDone += inBefore - z.avail_in;
    outDone += outBefore - z.avail_out;
    if (rc == Z_STREAM_END || (rc != Z_OK && rc != Z_BUF_ERROR)) break;
    if (rc == Z_BUF_ERROR && inDone == packed.size()) break;
  }
  const std::string message = z.msg ? z.msg : "";
  inflateEnd(&z);
  if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR)
    throw FileError(headerPath, "corrupt compressed data in " + describe(headerPath, s) + " (zlib: " +
                                    (message.empty() ? std::to_string(rc) : message) + ")");
  if (outDone < out.size())
    throw FileError(headerPath, "compressed data in " + describe(headerPath, s) + " end after " +
                                    std::to_string(outDone) + " decompressed bytes; the header needs " +
                                    std::to_string(out.size()));
  out.erase(out.begin(), out.begin() + std::ptrdiff_t(s.skipAfterDecoding));
  return out;
}

} // namespace

std::vector<double> readPayload(const std::string& headerPath, const PayloadSource& s, grid::ValueType type,
                                bool bigEndian, std::uint64_t count) {
  std::ifstream in(s.file, std::ios::binary);
  if (!in) throw FileError(headerPath, "cannot open " + describe(headerPath, s));
  std::error_code ec;
  const std::uint64_t fileSize = std::filesystem::file_size(s.file, ec);
  if (ec) throw FileError(headerPath, "cannot read the size of " + describe(headerPath, s));
  in.seekg(std::streamoff(s.offset));
  for (std::uint64_t l = 0; l < s.lineSkip; ++l) {
    std::string skipped;
    if (!std::getline(in, skipped))
      throw FileError(headerPath, describe(headerPath, s) + " has fewer than the " + std::to_string(s.lineSkip) +
                                      " lines to skip");
  }
  const std::uint64_t start = std::uint64_t(in.tellg());
  const std::uint64_t sampleSize = grid::valueTypeSize(type);
  std::vector<double> values(static_cast<std::size_t>(count));
  const bool swap = bigEndian == hostIsLittleEndian();
  if (s.encoding == PayloadEncoding::Raw) {
    const std::uint64_t needed = count * sampleSize;
    const std::uint64_t begin = s.fromEnd ? (fileSize >= needed ? fileSize - needed : 0) : start;
    if (fileSize < begin || fileSize - begin < needed)
      throw FileError(headerPath, describe(headerPath, s) + " holds " + std::to_string(fileSize > begin ? fileSize - begin : 0) +
                                      " bytes, but the header needs " + std::to_string(needed) + " (" +
                                      std::to_string(count) + " samples of " + grid::valueTypeName(type) + ")");
    in.seekg(std::streamoff(begin));
    std::vector<unsigned char> buf;
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    for (std::size_t done = 0; done < values.size();) {
      const std::size_t n = std::min<std::size_t>(kChunk, values.size() - done);
      buf.resize(n * sampleSize);
      if (!in.read(reinterpret_cast<char*>(buf.data()), std::streamsize(buf.size())))
        throw FileError(headerPath, "reading " + describe(headerPath, s) + " failed");
      decodeSamples(buf.data(), n, type, swap, values.data() + done);
      done += n;
    }
    return values;
  }
  std::vector<unsigned char> packed(std::size_t(fileSize > start ? fileSize - start : 0));
  in.read(reinterpret_cast<char*>(packed.data()), std::streamsize(packed.size()));
  if (s.encoding == PayloadEncoding::Deflate) {
    const std::vector<unsigned char> bytes = inflateAll(headerPath, s, packed, count * sampleSize);
    decodeSamples(bytes.data(), values.size(), type, swap, values.data());
    return values;
  }
  // Text: whitespace-separated numbers.
  const char* p = reinterpret_cast<const char*>(packed.data());
  const char* end = p + packed.size();
  for (std::size_t i = 0; i < values.size(); ++i) {
    while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t' || *p == ',')) ++p;
    if (p == end)
      throw FileError(headerPath, describe(headerPath, s) + " holds " + std::to_string(i) +
                                      " numbers, but the header needs " + std::to_string(count));
    const auto r = std::from_chars(p, end, values[i]);
    if (r.ec != std::errc())
      throw FileError(headerPath, describe(headerPath, s) + ": sample " + std::to_string(i) + " is not a number");
    p = r.ptr;
  }
  return values;
}

std::string encodePayload(const std::string& path, const std::vector<double>& values, grid::ValueType type,
                          bool compress, bool gzip) {
  std::string raw(values.size() * grid::valueTypeSize(type), '\0');
  encodeSamples(values.data(), values.size(), type, !hostIsLittleEndian(), reinterpret_cast<unsigned char*>(raw.data()));
  if (!compress) return raw;
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw FileError(path, "zlib: cannot start compression");
  std::string out;
  std::vector<unsigned char> buf(std::size_t(1) << 20);
  std::size_t inDone = 0;
  int rc = Z_OK;
  do {
    const std::size_t inLeft = raw.size() - inDone;
    z.next_in = reinterpret_cast<unsigned char*>(raw.data()) + inDone;
    z.avail_in = uInt(std::min<std::size_t>(inLeft, std::size_t(1) << 30));
    const uInt inBefore = z.avail_in;
    const int flush = z.avail_in == inLeft ? Z_FINISH : Z_NO_FLUSH;
    do {
      z.next_out = buf.data();
      z.avail_out = uInt(buf.size());
      rc = deflate(&z, flush);
      out.append(reinterpret_cast<char*>(buf.data()), buf.size() - z.avail_out);
    } while (z.avail_out == 0);
    inDone += inBefore - z.avail_in;
  } while (rc != Z_STREAM_END && rc != Z_STREAM_ERROR);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw FileError(path, "zlib: compression failed");
  return out;
}

grid::ValueType unscaledStorageType(const grid::Grid& g) {
  const bool scaled = g.medical && g.medical->sclSlope != 0 && std::isfinite(g.medical->sclSlope) &&
                      !(g.medical->sclSlope == 1 && g.medical->sclInter == 0);
  if (!scaled) return g.sourceType;
  for (grid::ValueType t : {g.sourceType, grid::ValueType::Int16, grid::ValueType::Int32, grid::ValueType::Float32}) {
    bool fits = true;
    for (std::size_t i = 0; fits && i < g.values.size(); ++i)
      if ((g.noData.empty() || !g.noData[i]) && storableValue(g.values[i], t) != g.values[i]) fits = false;
    if (fits) return t;
  }
  return grid::ValueType::Float64;
}

std::vector<double> valuesToStore(const grid::Grid& g, grid::ValueType type) {
  return valuesWithSentinel(g, noDataSentinel(g, type, true));
}

void flagNanSamples(grid::Grid& g) {
  std::vector<std::uint8_t> mask(g.values.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < g.values.size(); ++i)
    if (std::isnan(g.values[i])) mask[i] = 1, any = true;
  if (any) g.noData = std::move(mask);
}

void writeHeaderAndData(const std::string& path, const std::string& header, const std::string& data, bool detached,
                        const std::string& attachedEnd, const std::string& detachedKey) {
  if (!detached) return util::writeFileAtomically(path, {header, attachedEnd, data});
  const std::filesystem::path dataPath = std::filesystem::path(path).replace_extension(".raw");
  util::writeFileAtomically(dataPath.string(), {data});
  util::writeFileAtomically(path, {header, detachedKey, dataPath.filename().string(), "\n"});
}

} // namespace splinewave::io::detail
