// SPDX-License-Identifier: AGPL-3.0-or-later
// A stream's constraint polylines from its header and constraints section (see stream_constraints.hpp).
#include "splinewave/stream/stream_constraints.hpp"

#include "splinewave/codec/crc32.hpp"
#include "splinewave/stream/swv_format.hpp"

#include <string>

namespace splinewave::stream {

codec::Status readStreamConstraints(std::span<const std::uint8_t> bytes, std::vector<constraint::Polyline>& out) {
  out.clear();
  const std::uint32_t headerSize = peekHeaderSize(bytes);
  if (headerSize == 0 || headerSize > bytes.size())
    return codec::Status::failure("header: the stream ends before its header (" + std::to_string(bytes.size()) + " bytes)",
                                  bytes.size());
  StreamHeader h;
  if (codec::Status st = parseHeader(bytes, h); !st.ok) return st;
  const Section& s = h.constraints;
  if (s.length == 0) return codec::Status::success();
  if (s.offset > bytes.size() || s.length > bytes.size() - s.offset)
    return codec::Status::failure("constraints: the section ends at byte " + std::to_string(s.offset + s.length) +
                                      ", the stream at " + std::to_string(bytes.size()),
                                  bytes.size());
  const auto section = bytes.subspan(std::size_t(s.offset), std::size_t(s.length));
  if (const std::uint32_t crc = codec::crc32(section); crc != s.crc)
    return codec::Status::failure("constraints: CRC mismatch (stored " + std::to_string(s.crc) + ", computed " +
                                      std::to_string(crc) + ")",
                                  s.offset);
  codec::Status st = constraint::decodeConstraints(section, out);
  if (!st.ok) {
    st.message = "constraints: " + st.message;
    st.byteOffset += s.offset;
    out.clear();
  }
  return st;
}

} // namespace splinewave::stream
