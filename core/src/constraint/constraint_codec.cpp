// SPDX-License-Identifier: AGPL-3.0-or-later
// Lossless constraint compression (paper §3.3, Fig. 11, Table 2 "general header" and "header for
// arithmetic coding"). Section layout (little-endian):
//   u32 polyline count, then per polyline:
//   general header: u8 magic_number 67 ('C'), u64 stream_size (bytes of this polyline after
//   this field), u64 xValues_size, u64 yValues_size, u64 zValues_size, u64 dataValues_size,
//   u8 info (bit 0 closed, bits 1–2 rank), f64 width, u8 field rank + u64 field_dims[],
//   u64 npoints, u64 ndata, f64 xFirstValue, f64 yFirstValue;
//   arithmetic header: f64 arithFirstValue, f64 maxValue, f64 minValue, u32 nIntBits (64: the
//   coder works on the full 64-bit patterns), i64 huffFirstValue (bit pattern of the first value);
//   then the x, y, (z) and data streams (codec::encodeDoubles, XOR-delta + adaptive range coder).
#include "splinewave/constraint/polyline.hpp"

#include "splinewave/codec/double_coder.hpp"
#include "splinewave/error.hpp"
#include "splinewave/codec/byte_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace splinewave::constraint {

void validatePolyline(const Polyline& p, std::size_t index) {
  const std::string name = "constraint polyline " + std::to_string(index);
  if (p.rank != 2 && p.rank != 3) throw InvalidArgument(name + ": vertices need 2 or 3 coordinates");
  if (p.values.empty()) throw InvalidArgument(name + ": has no vertex");
  if (p.coords.size() != p.rank * p.values.size()) throw InvalidArgument(name + ": coordinate count does not match vertex count");
  for (std::size_t v = 0; v < p.values.size(); ++v)
    for (std::size_t a = 0; a < p.rank; ++a)
      if (!std::isfinite(p.coords[v * p.rank + a]))
        throw InvalidArgument(name + ": vertex " + std::to_string(v) + " has a NaN or infinite coordinate");
  if (!std::isfinite(p.width) || p.width < 0) throw InvalidArgument(name + ": width must be finite and ≥ 0");
}

std::vector<std::uint8_t> encodeConstraints(const std::vector<Polyline>& polylines,
                                            const std::vector<std::uint64_t>& fieldDims) {
  codec::ByteWriter w;
  w.put<std::uint32_t>(std::uint32_t(polylines.size()));
  for (std::size_t i = 0; i < polylines.size(); ++i) {
    const Polyline& p = polylines[i];
    validatePolyline(p, i);
    const std::size_t n = p.vertexCount();
    std::vector<std::vector<std::uint8_t>> streams;
    for (std::size_t a = 0; a < p.rank; ++a) {
      std::vector<double> axis(n);
      for (std::size_t v = 0; v < n; ++v) axis[v] = p.coords[v * p.rank + a];
      streams.push_back(codec::encodeDoubles(axis));
    }
    streams.push_back(codec::encodeDoubles(p.values));
    w.put<std::uint8_t>(67);
    const std::size_t sizeAt = w.size();
    w.put<std::uint64_t>(0);
    const std::size_t start = w.size();
    w.put<std::uint64_t>(streams[0].size());
    w.put<std::uint64_t>(streams[1].size());
    w.put<std::uint64_t>(p.rank == 3 ? streams[2].size() : 0);
    w.put<std::uint64_t>(streams.back().size());
    w.put<std::uint8_t>(std::uint8_t((p.closed ? 1 : 0) | (p.rank << 1)));
    w.put<double>(p.width);
    w.put<std::uint8_t>(std::uint8_t(fieldDims.size()));
    for (auto d : fieldDims) w.put<std::uint64_t>(d);
    w.put<std::uint64_t>(n);
    w.put<std::uint64_t>(n);
    w.put<double>(p.coords[0]);
    w.put<double>(p.coords[1]);
    const auto [mn, mx] = std::minmax_element(p.values.begin(), p.values.end());
    w.put<double>(p.values[0]);
    w.put<double>(*mx);
    w.put<double>(*mn);
    w.put<std::uint32_t>(64);
    std::int64_t firstBits;
    std::memcpy(&firstBits, &p.values[0], 8);
    w.put<std::int64_t>(firstBits);
    for (const auto& s : streams) w.putBytes(s);
    w.patch<std::uint64_t>(sizeAt, w.size() - start);
  }
  return std::move(w.bytes());
}

codec::Status decodeConstraints(std::span<const std::uint8_t> bytes, std::vector<Polyline>& out) {
  out.clear();
  codec::ByteReader r(bytes);
  const auto count = r.get<std::uint32_t>("polyline count");
  if (!r.status().ok) return r.status();
  // Each polyline needs at least ~100 header bytes: bound the count by the section size.
  if (count > bytes.size() / 64 + 1) return codec::Status::failure("constraints: polyline count exceeds section size", 0);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t at = r.position();
    const std::string name = "constraint polyline " + std::to_string(i);
    if (r.get<std::uint8_t>("magic_number") != 67 && r.status().ok)
      return codec::Status::failure(name + ": bad magic_number", at);
    const auto streamSize = r.get<std::uint64_t>("stream_size");
    if (r.status().ok && streamSize > bytes.size() - r.position())
      return codec::Status::failure(name + ": stream_size past the section end", at + 1);
    std::uint64_t sizes[4];
    for (auto& s : sizes) s = r.get<std::uint64_t>("stream sizes");
    const auto info = r.get<std::uint8_t>("info");
    Polyline p;
    p.closed = info & 1;
    p.rank = std::size_t((info >> 1) & 3);
    if (r.status().ok && p.rank != 2 && p.rank != 3) return codec::Status::failure(name + ": rank must be 2 or 3", r.position() - 1);
    p.width = r.get<double>("width");
    const auto fieldRank = r.get<std::uint8_t>("field_dims rank");
    if (r.status().ok && fieldRank > 8) return codec::Status::failure(name + ": field_dims rank > 8", r.position() - 1);
    for (std::size_t a = 0; a < fieldRank; ++a) r.get<std::uint64_t>("field_dims");
    const auto npoints = r.get<std::uint64_t>("npoints");
    const auto ndata = r.get<std::uint64_t>("ndata");
    r.get<double>("xFirstValue");
    r.get<double>("yFirstValue");
    r.get<double>("arithFirstValue");
    r.get<double>("maxValue");
    r.get<double>("minValue");
    r.get<std::uint32_t>("nIntBits");
    r.get<std::int64_t>("huffFirstValue");
    if (!r.status().ok) return r.status();
    if (npoints != ndata || npoints == 0 || npoints > bytes.size() * 8)
      return codec::Status::failure(name + ": npoints/ndata invalid", at);
    std::vector<std::vector<double>> axes(p.rank + 1);
    const std::uint64_t streamSizes[4] = {sizes[0], sizes[1], p.rank == 3 ? sizes[2] : 0, sizes[3]};
    std::size_t axis = 0;
    for (int s = 0; s < 4; ++s) {
      if (s == 2 && p.rank == 2) {
        if (sizes[2] != 0) return codec::Status::failure(name + ": zValues_size must be 0 for 2-D", at);
        continue;
      }
      const std::size_t streamAt = r.position();
      auto payload = r.getBytes(streamSizes[s], "coordinate stream");
      if (!r.status().ok) return r.status();
      if (auto st = codec::decodeDoubles(payload, std::size_t(npoints), axes[axis]); !st.ok)
        return codec::Status::failure(name + ": " + st.message, streamAt + st.byteOffset);
      ++axis;
    }
    p.coords.resize(p.rank * npoints);
    for (std::size_t v = 0; v < npoints; ++v)
      for (std::size_t a = 0; a < p.rank; ++a) p.coords[v * p.rank + a] = axes[a][v];
    p.values = std::move(axes[p.rank]);
    out.push_back(std::move(p));
  }
  if (r.position() != bytes.size()) return codec::Status::failure("constraints: trailing bytes", r.position());
  return codec::Status::success();
}

} // namespace splinewave::constraint
