// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// The sample data of header + data formats (NRRD, MetaImage): raw, deflate-compressed (gzip or
// zlib, told apart by their first bytes) or text, attached after the header or in a detached
// file (internal to core/src/io).
#include "splinewave/grid/grid.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace splinewave::io::detail {

enum class PayloadEncoding { Raw, Deflate, Text };

/// Where and how the samples are stored.
struct PayloadSource {
  std::string file;           ///< the data file (the header file itself when attached)
  std::uint64_t offset = 0;   ///< bytes before the data in the file (after lineSkip lines)
  std::uint64_t lineSkip = 0; ///< lines skipped first (NRRD "line skip")
  bool fromEnd = false;       ///< raw only: the data are the file's last bytes (byte skip -1)
  std::uint64_t skipAfterDecoding = 0; ///< deflate: bytes dropped from the decompressed stream
  PayloadEncoding encoding = PayloadEncoding::Raw;
};

/// Reads \p count samples of \p type (\p bigEndian byte order; ignored for text) as float64.
/// Throws FileError naming \p headerPath and the data file when it is missing, too short (both
/// byte counts stated), corrupt (zlib's message) or holds a word that is not a number.
std::vector<double> readPayload(const std::string& headerPath, const PayloadSource& source, grid::ValueType type,
                                bool bigEndian, std::uint64_t count);

/// The samples of \p values stored as \p type, little endian; deflated with a gzip (\p gzip) or
/// zlib wrapper when \p compress. Throws FileError naming \p path if zlib fails.
std::string encodePayload(const std::string& path, const std::vector<double>& values, grid::ValueType type,
                          bool compress, bool gzip);

/// The type that stores \p g's values without a scaling field (NRRD and MetaImage have none):
/// g.sourceType unless g.medical carries a slope/intercept, else the first of sourceType, int16,
/// int32, float32 that holds every value exactly, or float64.
grid::ValueType unscaledStorageType(const grid::Grid& g);

/// Flags every NaN sample of \p g in g.noData (left empty when there is none).
void flagNanSamples(grid::Grid& g);

/// Writes \p header and \p data: attached, as header + \p attachedEnd + data in \p path; or
/// detached, the data in PATH-with-extension-.raw (written first) and the header +
/// \p detachedKey + that file's name + newline in \p path. Atomic; throws FileError.
void writeHeaderAndData(const std::string& path, const std::string& header, const std::string& data, bool detached,
                        const std::string& attachedEnd, const std::string& detachedKey);

/// \p g's values with no-data cells as NaN (float types) or the type's no-data sentinel.
std::vector<double> valuesToStore(const grid::Grid& g, grid::ValueType type);

} // namespace splinewave::io::detail
