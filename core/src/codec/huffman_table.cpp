// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §3.2 "Coding and Bit Allocation": the 64-entry Huffman table, "generated individually for
// each data set upon compression and transmitted along with the data" (Table 2: huffTable
// integer[64]). The paper defers construction to standard literature; here: optimal
// length-limited codes by package-merge (Larmore & Hirschberg 1990), canonical code assignment
// (as in DEFLATE, RFC 1951 §3.2.2), and a 2^11-entry lookup table + canonical first-code decoding.
#include "splinewave/codec/huffman_table.hpp"

#include <algorithm>
#include <cassert>
#include <string>

namespace splinewave::codec {
namespace {

/// One item of a package-merge list: its weight and how often each symbol occurs in it.
struct Package {
  std::uint64_t weight = 0;
  std::array<std::uint8_t, kSymbolCount> symbolCount{};
};

/// Saturating add so pathological histograms cannot wrap.
std::uint64_t addWeights(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t sum = a + b;
  return sum < a ? ~std::uint64_t{0} : sum;
}

CodeLengths packageMerge(const SymbolHistogram& histogram) {
  CodeLengths lengths{};
  std::vector<Package> leaves;
  for (int s = 0; s < kSymbolCount; ++s) {
    const std::uint64_t count =
        s == kEobSymbol ? std::max<std::uint64_t>(histogram[kEobSymbol], 1)
                        : histogram[static_cast<std::size_t>(s)];
    if (count == 0) continue;
    Package leaf;
    leaf.weight = count;
    leaf.symbolCount[static_cast<std::size_t>(s)] = 1;
    leaves.push_back(leaf);
  }
  if (leaves.size() == 1) {
    for (int s = 0; s < kSymbolCount; ++s)
      if (leaves[0].symbolCount[static_cast<std::size_t>(s)]) lengths[static_cast<std::size_t>(s)] = 1;
    return lengths;
  }
  // Stable sort: equal weights keep symbol order, so the result is deterministic.
  std::stable_sort(leaves.begin(), leaves.end(),
                   [](const Package& a, const Package& b) { return a.weight < b.weight; });

  std::vector<Package> list = leaves;
  for (int level = 1; level < kMaxCodeLength; ++level) {
    std::vector<Package> packages;
    packages.reserve(list.size() / 2);
    for (std::size_t i = 0; i + 1 < list.size(); i += 2) {
      Package p;
      p.weight = addWeights(list[i].weight, list[i + 1].weight);
      for (std::size_t s = 0; s < kSymbolCount; ++s)
        p.symbolCount[s] =
            static_cast<std::uint8_t>(list[i].symbolCount[s] + list[i + 1].symbolCount[s]);
      packages.push_back(p);
    }
    std::vector<Package> merged;
    merged.reserve(leaves.size() + packages.size());
    std::merge(leaves.begin(), leaves.end(), packages.begin(), packages.end(),
               std::back_inserter(merged),
               [](const Package& a, const Package& b) { return a.weight < b.weight; });
    list = std::move(merged);
  }
  // The 2n - 2 cheapest items of the last list; a symbol's code length is how often it occurs.
  const std::size_t take = 2 * leaves.size() - 2;
  for (std::size_t i = 0; i < take && i < list.size(); ++i)
    for (std::size_t s = 0; s < kSymbolCount; ++s)
      lengths[s] = static_cast<std::uint8_t>(lengths[s] + list[i].symbolCount[s]);
  return lengths;
}

} // namespace

Status HuffmanTable::fromLengths(const CodeLengths& lengths, HuffmanTable& out) {
  std::uint64_t kraft = 0; // in units of 2^-kMaxCodeLength
  bool any = false;
  for (int s = 0; s < kSymbolCount; ++s) {
    const int len = lengths[static_cast<std::size_t>(s)];
    if (len > kMaxCodeLength)
      return Status::failure("Huffman table: code length " + std::to_string(len) + " of symbol " +
                                 std::to_string(s) + " exceeds the limit of " +
                                 std::to_string(kMaxCodeLength),
                             0);
    if (len == 0) continue;
    any = true;
    kraft += std::uint64_t{1} << (kMaxCodeLength - len);
  }
  if (!any) return Status::failure("Huffman table: all code lengths are zero", 0);
  if (kraft > (std::uint64_t{1} << kMaxCodeLength))
    return Status::failure("Huffman table: code lengths violate the Kraft inequality "
                           "(over-subscribed prefix code)",
                           0);
  if (lengths[kEobSymbol] == 0)
    return Status::failure("Huffman table: the EOB symbol (31) has no code", 0);

  HuffmanTable table;
  table.m_lengths = lengths;
  // Canonical assignment: count codes per length, first code per length, then in symbol order.
  std::array<std::uint32_t, kMaxCodeLength + 1> count{};
  for (int s = 0; s < kSymbolCount; ++s) ++count[lengths[static_cast<std::size_t>(s)]];
  count[0] = 0;
  std::array<std::uint32_t, kMaxCodeLength + 1> nextCode{};
  std::uint32_t code = 0;
  std::uint32_t index = 0;
  for (int len = 1; len <= kMaxCodeLength; ++len) {
    code = (code + count[static_cast<std::size_t>(len - 1)]) << 1;
    nextCode[static_cast<std::size_t>(len)] = code;
    table.m_firstCode[static_cast<std::size_t>(len)] = code;
    table.m_countOfLength[static_cast<std::size_t>(len)] = count[static_cast<std::size_t>(len)];
    table.m_firstIndex[static_cast<std::size_t>(len)] = index;
    index += count[static_cast<std::size_t>(len)];
  }
  std::array<std::uint32_t, kMaxCodeLength + 1> fill{};
  for (int s = 0; s < kSymbolCount; ++s) {
    const auto len = static_cast<std::size_t>(lengths[static_cast<std::size_t>(s)]);
    if (len == 0) continue;
    table.m_codes[static_cast<std::size_t>(s)] = nextCode[len]++;
    table.m_sortedSymbols[table.m_firstIndex[len] + fill[len]++] = static_cast<std::uint8_t>(s);
  }
  // Direct lookup for codes of up to kLookupBits bits: every kLookupBits-bit pattern that starts
  // with the code maps to (symbol, length).
  for (int s = 0; s < kSymbolCount; ++s) {
    const int len = lengths[static_cast<std::size_t>(s)];
    if (len == 0 || len > kLookupBits) continue;
    const std::uint32_t first = table.m_codes[static_cast<std::size_t>(s)] << (kLookupBits - len);
    const std::uint32_t span = std::uint32_t{1} << (kLookupBits - len);
    const auto entry = static_cast<std::uint16_t>((s << 5) | len);
    for (std::uint32_t i = 0; i < span; ++i) table.m_fastLookup[first + i] = entry;
  }
  out = std::move(table);
  return Status::success();
}

int HuffmanTable::decodeSlow(BitReader& reader) const {
  for (int len = kLookupBits + 1; len <= kMaxCodeLength; ++len) {
    const std::uint32_t offset = reader.peek(len) - m_firstCode[static_cast<std::size_t>(len)];
    if (offset < m_countOfLength[static_cast<std::size_t>(len)]) {
      reader.consume(len);
      return m_sortedSymbols[m_firstIndex[static_cast<std::size_t>(len)] + offset];
    }
  }
  return -1;
}

HuffmanTable buildTable(const SymbolHistogram& histogram) {
  HuffmanTable table;
  const Status status = HuffmanTable::fromLengths(packageMerge(histogram), table);
  (void)status;
  assert(status.ok); // package-merge always yields a complete code within the limit
  return table;
}

void writeTable(const HuffmanTable& table, BitWriter& writer) {
  for (int s = 0; s < kSymbolCount; ++s)
    writer.writeBits(static_cast<std::uint32_t>(table.length(s)), kTableLengthBits);
}

Status readTable(BitReader& reader, HuffmanTable& table) {
  const std::uint64_t start = reader.byteOffset();
  CodeLengths lengths{};
  for (int s = 0; s < kSymbolCount; ++s)
    lengths[static_cast<std::size_t>(s)] = static_cast<std::uint8_t>(reader.readBits(kTableLengthBits));
  if (reader.error())
    return Status::failure("Huffman table: truncated (needs " + std::to_string(kTableBytes) +
                               " bytes)",
                           reader.byteOffset());
  Status status = HuffmanTable::fromLengths(lengths, table);
  if (!status.ok) status.byteOffset = start;
  return status;
}

std::vector<std::uint8_t> serializeTable(const HuffmanTable& table) {
  BitWriter writer;
  writeTable(table, writer);
  return writer.finish();
}

Status parseTable(std::span<const std::uint8_t> bytes, HuffmanTable& table) {
  if (bytes.size() < kTableBytes)
    return Status::failure("Huffman table: truncated (" + std::to_string(bytes.size()) + " of " +
                               std::to_string(kTableBytes) + " bytes)",
                           bytes.size());
  BitReader reader(bytes.first(kTableBytes));
  return readTable(reader, table);
}

} // namespace splinewave::codec
