// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/stream/component_bundle.hpp"

#include "splinewave/codec/byte_io.hpp"
#include "splinewave/codec/crc32.hpp"
#include "splinewave/error.hpp"

#include <algorithm>

namespace splinewave::stream {

namespace {
constexpr std::size_t kMaxNameBytes = 32;
}

bool isComponentBundle(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= kBundleMagic.size() && std::equal(kBundleMagic.begin(), kBundleMagic.end(), bytes.begin());
}

std::vector<std::uint8_t> writeComponentBundle(const std::vector<std::string>& names,
                                               const std::vector<std::span<const std::uint8_t>>& streams) {
  if (names.size() != streams.size() || names.empty() || names.size() > kMaxBundleComponents)
    throw InvalidArgument("component bundle: " + std::to_string(names.size()) + " names for " +
                          std::to_string(streams.size()) + " streams (1 … 8 components)");
  codec::ByteWriter w;
  w.putBytes(kBundleMagic);
  w.put<std::uint16_t>(kBundleVersion);
  w.put<std::uint8_t>(std::uint8_t(names.size()));
  w.put<std::uint8_t>(0);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty() || names[i].size() > kMaxNameBytes)
      throw InvalidArgument("component bundle: component name \"" + names[i] + "\" must have 1 … 32 bytes");
    w.put<std::uint8_t>(std::uint8_t(names[i].size()));
    w.putBytes(std::span(reinterpret_cast<const std::uint8_t*>(names[i].data()), names[i].size()));
    w.put<std::uint64_t>(streams[i].size());
  }
  w.put<std::uint32_t>(codec::crc32(w.bytes()));
  for (const auto& s : streams) w.putBytes(s);
  return std::move(w.bytes());
}

codec::Status readComponentBundle(std::span<const std::uint8_t> bytes, std::vector<BundleComponent>& components) {
  components.clear();
  codec::ByteReader r(bytes);
  const auto magic = r.getBytes(kBundleMagic.size(), "magic");
  if (r.status().ok && !std::equal(kBundleMagic.begin(), kBundleMagic.end(), magic.begin()))
    return codec::Status::failure("not a component bundle (magic is not \"SWVC\")", 0);
  const auto version = r.get<std::uint16_t>("version");
  if (r.status().ok && version != kBundleVersion) {
    r.fail("unsupported component bundle version " + std::to_string(version) + " (this build reads 1)", 2);
    return r.status();
  }
  const auto count = r.get<std::uint8_t>("component count");
  if (r.status().ok && (count == 0 || count > kMaxBundleComponents)) {
    r.fail("component count " + std::to_string(count) + " outside 1 … 8", 1);
    return r.status();
  }
  r.get<std::uint8_t>("reserved");
  std::uint64_t total = 0;
  std::vector<BundleComponent> parts;
  for (unsigned i = 0; i < count && r.status().ok; ++i) {
    const auto length = r.get<std::uint8_t>("component name length");
    if (r.status().ok && (length == 0 || length > kMaxNameBytes)) {
      r.fail("component " + std::to_string(i) + ": name length " + std::to_string(length) + " outside 1 … 32", 1);
      break;
    }
    const auto name = r.getBytes(length, "component name");
    BundleComponent c;
    c.name.assign(name.begin(), name.end());
    c.length = r.get<std::uint64_t>("component stream length");
    if (r.status().ok && c.length > bytes.size()) {
      r.fail("component \"" + c.name + "\": stream length " + std::to_string(c.length) + " exceeds the file (" +
                 std::to_string(bytes.size()) + " bytes)",
             8);
      break;
    }
    total += c.length;
    parts.push_back(std::move(c));
  }
  if (!r.status().ok) return r.status();
  const std::size_t directoryEnd = r.position();
  const auto crc = r.get<std::uint32_t>("directory CRC");
  if (!r.status().ok) return r.status();
  if (crc != codec::crc32(bytes.first(directoryEnd)))
    return codec::Status::failure("component bundle directory CRC mismatch", directoryEnd);
  std::uint64_t at = r.position();
  if (at + total != bytes.size())
    return codec::Status::failure("component streams end at byte " + std::to_string(at + total) + ", the file has " +
                                      std::to_string(bytes.size()) + " bytes (" +
                                      (at + total > bytes.size() ? "truncated" : "trailing bytes") + ")",
                                  std::min<std::uint64_t>(at + total, bytes.size()));
  for (auto& c : parts) {
    c.offset = at;
    at += c.length;
  }
  components = std::move(parts);
  return {};
}

} // namespace splinewave::stream
