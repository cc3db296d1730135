// SPDX-License-Identifier: AGPL-3.0-or-later
// .swv header and channel index: serialisation and hostile-input validation (paper Table 2;
// DESIGN.md "Bitstream"; byte layout in docs/swv-format.md).
#include "splinewave/stream/swv_format.hpp"

#include "splinewave/codec/crc32.hpp"
#include "splinewave/codec/huffman_table.hpp"
#include "splinewave/error.hpp"
#include "splinewave/codec/byte_io.hpp"
#include "splinewave/codec/channel_coding.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <cmath>

#include <zlib.h>

namespace splinewave::stream {

wavelet::PyramidLayout StreamHeader::layout() const {
  wavelet::PyramidLayout l;
  l.order = order;
  l.levels = levels;
  for (auto n : coarseIntervals) l.coarseIntervals.push_back(n);
  return l;
}

std::vector<std::size_t> StreamHeader::activeDims() const {
  std::vector<std::size_t> d;
  for (auto n : originalDims)
    if (n > 1) d.push_back(std::size_t(n));
  return d;
}

std::uint64_t StreamHeader::streamSize() const {
  std::uint64_t end = headerSize;
  end = std::max(end, mask.offset + mask.length);
  for (const auto& c : channels) end = std::max(end, c.offset + c.length);
  end = std::max(end, constraints.offset + constraints.length);
  return end;
}

namespace {
void putSection(codec::ByteWriter& w, const Section& s) {
  w.put<std::uint64_t>(s.offset);
  w.put<std::uint64_t>(s.length);
  w.put<std::uint32_t>(s.crc);
}
/// LEB128 unsigned varint (7 bits a byte, low first), at most 10 bytes.
void putVarint(codec::ByteWriter& w, std::uint64_t v) {
  while (v >= 0x80) {
    w.put<std::uint8_t>(std::uint8_t(v | 0x80));
    v >>= 7;
  }
  w.put<std::uint8_t>(std::uint8_t(v));
}
std::uint64_t getVarint(codec::ByteReader& r, const char* field) {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64 && r.status().ok; shift += 7) {
    const auto b = r.get<std::uint8_t>(field);
    v |= std::uint64_t(b & 0x7F) << shift;
    if (!(b & 0x80)) return v;
  }
  if (r.status().ok) r.fail(std::string(field) + ": varint longer than 10 bytes", 1);
  return 0;
}
void putCompactSection(codec::ByteWriter& w, const Section& s) {
  putVarint(w, s.length);
  w.put<std::uint32_t>(s.crc);
}
Section getCompactSection(codec::ByteReader& r, const char* field) {
  Section s;
  s.length = getVarint(r, field);
  s.crc = r.get<std::uint32_t>(field);
  return s;
}
Section getSection(codec::ByteReader& r, const char* field) {
  Section s;
  s.offset = r.get<std::uint64_t>(field);
  s.length = r.get<std::uint64_t>(field);
  s.crc = r.get<std::uint32_t>(field);
  return s;
}
} // namespace

std::vector<std::uint8_t> serializeHeader(StreamHeader& h) {
  codec::ByteWriter w;
  const bool bitplane = h.coder == Coder::Bitplane;
  w.putBytes(kMagic);
  w.put<std::uint16_t>(bitplane ? kBitplaneVersion : kVersion);
  w.put<std::uint32_t>(0); // headerSize, patched below
  w.put<std::uint8_t>(std::uint8_t(h.originalDims.size()));
  w.put<std::uint8_t>(std::uint8_t(h.coarseIntervals.size()));
  w.put<std::uint8_t>(std::uint8_t(h.order));
  w.put<std::uint8_t>(std::uint8_t(h.levels));
  w.put<std::uint8_t>(std::uint8_t(h.quantBits));
  w.put<std::uint8_t>(std::uint8_t(h.coder));
  w.put<std::uint8_t>(std::uint8_t(h.oracle));
  w.put<std::uint8_t>(std::uint8_t(h.sourceType));
  for (auto d : h.originalDims) w.put<std::uint64_t>(d);
  for (auto n : h.coarseIntervals) w.put<std::uint32_t>(n);
  w.put<double>(h.valueMin);
  w.put<double>(h.valueMax);
  w.put<double>(h.coeffMin);
  w.put<double>(h.coeffMax);
  w.put<std::uint32_t>(std::uint32_t(h.bandWeights.size()));
  for (double x : h.bandWeights) w.put<double>(x);
  for (double x : h.spacing) w.put<double>(x);
  for (double x : h.origin) w.put<double>(x);
  const std::span<const std::uint8_t> meta(reinterpret_cast<const std::uint8_t*>(h.metadataJson.data()),
                                          h.metadataJson.size());
  if (!bitplane) {
    w.put<std::uint32_t>(std::uint32_t(meta.size()));
    w.putBytes(meta);
    w.putBytes(h.huffmanTable);
    putSection(w, h.mask);
    w.put<std::uint32_t>(std::uint32_t(h.channels.size()));
    for (const auto& c : h.channels) putSection(w, c);
    putSection(w, h.constraints);
  } else {
    // Version 2 is compact (a bit-plane stream at 0.25 bits per value is a few kB): the metadata
    // zlib-compressed, no Huffman table, sections as varint length + CRC (offsets follow from
    // the order the sections tile the stream in).
    uLongf zlen = compressBound(uLong(meta.size()));
    std::vector<std::uint8_t> z(zlen);
    if (compress2(z.data(), &zlen, meta.data(), uLong(meta.size()), 9) != Z_OK) throw Error("zlib failed on the metadata");
    z.resize(zlen);
    w.put<std::uint32_t>(std::uint32_t(meta.size()));
    w.put<std::uint32_t>(std::uint32_t(z.size()));
    w.putBytes(z);
    putCompactSection(w, h.mask);
    w.put<std::uint32_t>(std::uint32_t(h.channels.size()));
    for (const auto& c : h.channels) putCompactSection(w, c);
    putCompactSection(w, h.constraints);
  }
  if (bitplane) {
    // Pass table: per channel i8 top plane, varint pass count, varint deltas of the pass ends.
    for (std::size_t c = 0; c < h.channels.size(); ++c) {
      const codec::BitplanePasses p = c < h.passes.size() ? h.passes[c] : codec::BitplanePasses{};
      w.put<std::int8_t>(std::int8_t(p.topPlane));
      putVarint(w, p.ends.size());
      std::uint64_t last = 0;
      for (auto e : p.ends) putVarint(w, e - last), last = e;
    }
  }
  h.headerSize = std::uint32_t(w.size() + 4);
  w.patch<std::uint32_t>(6, h.headerSize);
  w.put<std::uint32_t>(codec::crc32(w.bytes()));
  return std::move(w.bytes());
}

std::uint32_t peekHeaderSize(std::span<const std::uint8_t> prefix) {
  if (prefix.size() < 10) return 0;
  std::uint32_t size;
  std::memcpy(&size, prefix.data() + 6, 4);
  return size;
}

codec::Status parseHeader(std::span<const std::uint8_t> bytes, StreamHeader& h) {
  h = StreamHeader{};
  codec::ByteReader r(bytes);
  auto magic = r.getBytes(4, "magic");
  if (!r.status().ok) return r.status();
  if (!std::equal(magic.begin(), magic.end(), kMagic.begin())) return codec::Status::failure("not a .swv stream (bad magic)", 0);
  const auto version = r.get<std::uint16_t>("version");
  if (r.status().ok && version != kVersion && version != kBitplaneVersion)
    return codec::Status::failure("unsupported .swv version " + std::to_string(version) + " (this build reads " +
                                      std::to_string(kVersion) + " and " + std::to_string(kBitplaneVersion) + ")", 4);
  h.headerSize = r.get<std::uint32_t>("headerSize");
  if (!r.status().ok) return r.status();
  if (h.headerSize < 64 || h.headerSize > (1u << 24)) return codec::Status::failure("headerSize out of range", 6);
  if (bytes.size() < h.headerSize)
    return codec::Status::failure("truncated header: " + std::to_string(bytes.size()) + " of " +
                                      std::to_string(h.headerSize) + " bytes", bytes.size());
  // Header CRC first: anything below is then at least not random corruption.
  std::uint32_t stored;
  std::memcpy(&stored, bytes.data() + h.headerSize - 4, 4);
  const std::uint32_t actual = codec::crc32(bytes.first(h.headerSize - 4));
  if (stored != actual) return codec::Status::failure("header CRC mismatch", h.headerSize - 4);
  codec::ByteReader hr(bytes.first(h.headerSize - 4));
  hr.getBytes(10, "prefix");
  const auto rank = hr.get<std::uint8_t>("originalRank");
  if (rank == 0 || rank > kMaxRank) return codec::Status::failure("originalRank must be 1…8", 10);
  const auto active = hr.get<std::uint8_t>("activeRank");
  if (active == 0 || active > rank) return codec::Status::failure("activeRank out of range", 11);
  h.order = hr.get<std::uint8_t>("order");
  if (h.order < 2 || h.order > 12) return codec::Status::failure("order must be 2…12", 12);
  h.levels = hr.get<std::uint8_t>("levels");
  if (h.levels > 30) return codec::Status::failure("levels > 30", 13);
  h.quantBits = hr.get<std::uint8_t>("quantBits");
  if (h.quantBits < 2 || h.quantBits > 31) return codec::Status::failure("quantBits must be 2…31", 14);
  const auto coder = hr.get<std::uint8_t>("coder");
  if (coder > std::uint8_t(Coder::Bitplane)) return codec::Status::failure("unknown coder " + std::to_string(coder), 15);
  if ((coder == std::uint8_t(Coder::Bitplane)) != (version == kBitplaneVersion))
    return codec::Status::failure("coder " + std::to_string(coder) + " in a version-" + std::to_string(version) +
                                      " stream (the bit-plane coder, and only it, needs version 2)",
                                  15);
  h.coder = Coder(coder);
  const auto oracle = hr.get<std::uint8_t>("oracle");
  if (oracle > 2) return codec::Status::failure("unknown oracle " + std::to_string(oracle), 16);
  h.oracle = OracleKind(oracle);
  const auto type = hr.get<std::uint8_t>("sourceType");
  if (type > std::uint8_t(grid::ValueType::Float64)) return codec::Status::failure("unknown sourceType", 17);
  h.sourceType = grid::ValueType(type);
  std::vector<std::uint64_t> dims(rank);
  for (auto& d : dims) d = hr.get<std::uint64_t>("originalDims");
  if (!hr.status().ok) return hr.status();
  if (!grid::checkedSampleCount(dims)) return codec::Status::failure("originalDims: a dim is 0 or their product exceeds 2^34", 18);
  h.originalDims = dims;
  if (h.activeDims().size() != active) return codec::Status::failure("activeRank does not match originalDims", 11);
  for (std::size_t a = 0; a < active; ++a) h.coarseIntervals.push_back(hr.get<std::uint32_t>("coarseIntervals"));
  if (!hr.status().ok) return hr.status();
  try {
    const auto plan = wavelet::planTransform(h.activeDims(), h.order, h.levels);
    for (std::size_t a = 0; a < active; ++a)
      if (plan.layout.coarseIntervals[a] != h.coarseIntervals[a])
        return codec::Status::failure("coarseIntervals inconsistent with dims, order and levels", 18 + 8 * rank);
  } catch (const Error& e) {
    return codec::Status::failure(std::string("levels/order do not fit the dims: ") + e.what(), 13);
  }
  h.valueMin = hr.get<double>("valueMin");
  h.valueMax = hr.get<double>("valueMax");
  h.coeffMin = hr.get<double>("coeffMin");
  h.coeffMax = hr.get<double>("coeffMax");
  if (!hr.status().ok) return hr.status();
  if (!std::isfinite(h.valueMin) || !std::isfinite(h.valueMax) || !(h.valueMax >= h.valueMin) ||
      !std::isfinite(h.coeffMin) || !std::isfinite(h.coeffMax) || h.coeffMax < h.coeffMin)
    return codec::Status::failure("normalisation or coefficient range not finite / ordered", hr.position() - 32);
  const auto weightCount = hr.get<std::uint32_t>("weightArr count");
  const std::size_t expected = 1 + std::size_t(h.levels) * ((std::size_t(1) << active) - 1);
  if (weightCount != expected) {
    hr.fail("weightArr count " + std::to_string(weightCount) + " != " + std::to_string(expected), 4);
    return hr.status();
  }
  for (std::size_t i = 0; i < weightCount; ++i) {
    const double w = hr.get<double>("weightArr");
    if (hr.status().ok && !(w > 0 && std::isfinite(w))) {
      hr.fail("weightArr entry not positive and finite", 8);
      return hr.status();
    }
    h.bandWeights.push_back(w);
  }
  for (std::size_t a = 0; a < rank; ++a) h.spacing.push_back(hr.get<double>("spacing"));
  for (std::size_t a = 0; a < rank; ++a) h.origin.push_back(hr.get<double>("origin"));
  const bool compact = h.coder == Coder::Bitplane;
  const auto metaLen = hr.get<std::uint32_t>("metadata length");
  if (hr.status().ok && metaLen > kMaxMetadataBytes) {
    hr.fail("metadata length too large", 4);
    return hr.status();
  }
  if (compact) {
    const auto zLen = hr.get<std::uint32_t>("compressed metadata length");
    if (hr.status().ok && zLen > 2 * kMaxMetadataBytes) {
      hr.fail("compressed metadata length too large", 4);
      return hr.status();
    }
    const std::size_t at = hr.position();
    auto z = hr.getBytes(zLen, "compressed metadata");
    if (!hr.status().ok) return hr.status();
    std::string json(metaLen, '\0');
    uLongf len = uLongf(metaLen);
    if (metaLen > 0 && (uncompress(reinterpret_cast<Bytef*>(json.data()), &len, z.data(), uLong(z.size())) != Z_OK ||
                        len != metaLen))
      return codec::Status::failure("metadata: corrupt zlib data", at);
    h.metadataJson = std::move(json);
    h.huffmanTable = codec::unusedHuffmanTable();
    h.mask = getCompactSection(hr, "mask section");
    const auto channelCount = hr.get<std::uint32_t>("channel count");
    if (hr.status().ok && channelCount != std::uint32_t(h.levels) + 1) {
      hr.fail("channel count " + std::to_string(channelCount) + " != levels + 1", 4);
      return hr.status();
    }
    for (std::size_t c = 0; c < channelCount && hr.status().ok; ++c) h.channels.push_back(getCompactSection(hr, "channel index"));
    h.constraints = getCompactSection(hr, "constraints section");
    // Offsets: the sections tile the stream from the end of the header on.
    std::uint64_t offset = h.headerSize;
    auto place = [&](Section& sec) {
      sec.offset = offset;
      offset += std::min<std::uint64_t>(sec.length, std::uint64_t(1) << 41);
    };
    place(h.mask);
    for (auto& c : h.channels) place(c);
    place(h.constraints);
  } else {
    auto meta = hr.getBytes(metaLen, "metadata");
    h.metadataJson.assign(meta.begin(), meta.end());
  }
  auto table = compact ? std::span<const std::uint8_t>{} : hr.getBytes(codec::kTableBytes, "huffTable");
  if (!hr.status().ok) return hr.status();
  if (!compact) {
    codec::HuffmanTable parsed;
    const std::size_t tableOffset = hr.position() - codec::kTableBytes;
    if (auto st = codec::parseTable(table, parsed); !st.ok)
      return codec::Status::failure("invalid Huffman table: " + st.message, tableOffset + st.byteOffset);
    h.huffmanTable.assign(table.begin(), table.end());
    h.mask = getSection(hr, "mask section");
    const auto channelCount = hr.get<std::uint32_t>("channel count");
    if (hr.status().ok && channelCount != std::uint32_t(h.levels) + 1) {
      hr.fail("channel count " + std::to_string(channelCount) + " != levels + 1", 4);
      return hr.status();
    }
    for (std::size_t c = 0; c < channelCount && hr.status().ok; ++c) h.channels.push_back(getSection(hr, "channel index"));
    h.constraints = getSection(hr, "constraints section");
  }
  if (h.coder == Coder::Bitplane) {
    for (std::size_t c = 0; c < h.channels.size() && hr.status().ok; ++c) {
      const std::size_t at = hr.position();
      codec::BitplanePasses p;
      p.topPlane = hr.get<std::int8_t>("pass table top plane");
      const std::uint64_t count = getVarint(hr, "pass table count");
      if (!hr.status().ok) break;
      if (p.topPlane < -1 || p.topPlane > codec::kBitplaneMaxPlane || count > codec::bitplanePassCount(p.topPlane))
        return codec::Status::failure("channel " + std::to_string(c) + " pass table: top plane " +
                                          std::to_string(p.topPlane) + " with " + std::to_string(count) + " passes",
                                      at);
      std::uint64_t end = 0;
      for (std::uint64_t i = 0; i < count && hr.status().ok; ++i) {
        const std::uint64_t delta = getVarint(hr, "pass table end");
        end += delta;
        if (hr.status().ok && (end > h.channels[c].length || end < 5))
          return codec::Status::failure("channel " + std::to_string(c) + " pass " + std::to_string(i) + " ends at " +
                                            std::to_string(end) + ", outside its " +
                                            std::to_string(h.channels[c].length) + "-byte segment",
                                        at);
        p.ends.push_back(end);
      }
      h.passes.push_back(std::move(p));
    }
  }
  if (!hr.status().ok) return hr.status();
  if (hr.position() != h.headerSize - 4) return codec::Status::failure("header has trailing bytes", hr.position());
  // Sections must tile the stream in order: header, mask, channels, constraints.
  std::uint64_t expectOffset = h.headerSize;
  auto checkSection = [&](const Section& s, const std::string& name) {
    if (s.offset != expectOffset || s.length > (std::uint64_t(1) << 40))
      return codec::Status::failure(name + " section offset/length invalid", 0);
    expectOffset += s.length;
    return codec::Status::success();
  };
  if (auto st = checkSection(h.mask, "mask"); !st.ok) return st;
  for (std::size_t c = 0; c < h.channels.size(); ++c)
    if (auto st = checkSection(h.channels[c], "channel " + std::to_string(c)); !st.ok) return st;
  if (auto st = checkSection(h.constraints, "constraints"); !st.ok) return st;
  if (h.constraints.length > kMaxConstraintBytes) return codec::Status::failure("constraints section too large", 0);
  return codec::Status::success();
}

} // namespace splinewave::stream
