// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Shared pieces of the compress / decompress / info subcommands: whole-file reads and atomic
// writes of byte buffers, stage timing, and the --json output (exactly one object on stdout).
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace splinewave::cli {

/// Reads all of \p path. Throws FileError ("file not found", "cannot read", ...).
std::vector<std::uint8_t> readFileBytes(const std::string& path);

/// Writes \p bytes to \p path atomically (temporary + rename). Throws FileError.
void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

/// "403x344".
std::string dimsString(const std::vector<std::size_t>& dims);

/// Milliseconds since construction / the last lap().
class Stopwatch {
public:
  Stopwatch() : m_start(std::chrono::steady_clock::now()) {}
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - m_start).count();
    m_start = now;
    return ms;
  }

private:
  std::chrono::steady_clock::time_point m_start;
};

/// Prints \p report as one JSON object (indented, non-finite numbers as null) and a newline on
/// stdout.
void printJson(const nlohmann::json& report);

/// A double for JSON: non-finite values (an infinite PSNR of a lossless result) become null.
nlohmann::json jsonNumber(double v);

} // namespace splinewave::cli
