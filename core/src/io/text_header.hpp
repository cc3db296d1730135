// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Parsing of the short "key: value" / "Key = Value" text headers of NRRD and MetaImage
// (internal to core/src/io). Every error names the file, the line and the field.
#include <cstdint>
#include <string>
#include <vector>

namespace splinewave::io::detail {

/// One header field: its 1-based line number, key (as written) and value (trimmed).
struct HeaderField {
  int line = 0;
  std::string key, value;
};

/// \p s without leading and trailing spaces, tabs and carriage returns.
std::string trim(const std::string& s);

/// \p s in lower case (ASCII).
std::string lower(std::string s);

/// Whitespace-separated words of \p s.
std::vector<std::string> words(const std::string& s);

/// Error text prefix "line N: field 'KEY': " for \p f.
std::string where(const HeaderField& f);

/// The numbers of \p f's value (whitespace separated, or as many as \p expected when ≥ 0).
/// Throws FileError(\p path, where(f) + …) for a word that is not a finite number or a wrong count.
std::vector<double> parseNumbers(const std::string& path, const HeaderField& f, int expected = -1);

/// The non-negative integers of \p f's value (as parseNumbers, but whole numbers ≥ \p minimum).
std::vector<std::uint64_t> parseCounts(const std::string& path, const HeaderField& f, int expected = -1,
                                       std::uint64_t minimum = 0);

/// The one integer of \p f's value (may be negative).
std::int64_t parseInteger(const std::string& path, const HeaderField& f);

} // namespace splinewave::io::detail
