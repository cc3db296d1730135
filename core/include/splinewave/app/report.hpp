// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The reports of the application layer: one JSON object per operation (the keys the command
/// line prints with --json and the studio's Statistics panel shows), stage timings, helpers.
#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace splinewave::app {

/// What an operation reports: values (counts, errors, settings used) and timings in ms per stage.
struct Report {
  nlohmann::json values = nlohmann::json::object();
  nlohmann::json timings = nlohmann::json::object();
};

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

/// A double for JSON: non-finite values (an infinite PSNR of a lossless result) become null.
nlohmann::json jsonNumber(double v);

/// "403x344".
std::string dimsString(const std::vector<std::size_t>& dims);

} // namespace splinewave::app
