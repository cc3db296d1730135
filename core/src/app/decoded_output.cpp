// SPDX-License-Identifier: AGPL-3.0-or-later
// A decoded stream written slab by slab (see decoded_output.hpp).
#include "splinewave/app/decoded_output.hpp"

#include "splinewave/app/view_lattice.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/io/grid_writer.hpp"

#include <chrono>

namespace splinewave::app {

DecodedOutputTimes writeDecodedGrid(const stream::StreamDecoder& decoder, std::size_t channels, const std::string& path) {
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const auto start = Clock::now();
  const auto writer = io::openGridWriter(decoder.gridShape(), path);
  DecodedOutputTimes times;
  decoder.evaluateSlabs(channels, [&](std::size_t, std::span<const double> values) {
    const auto t0 = Clock::now();
    writer->append(values);
    times.writeMs += ms(Clock::now() - t0);
  });
  const auto t0 = Clock::now();
  writer->finish();
  times.writeMs += ms(Clock::now() - t0);
  times.evaluateMs = ms(Clock::now() - start) - times.writeMs;
  return times;
}

DecodedOutputTimes writeDecodedView(const stream::StreamDecoder& decoder, std::size_t channels,
                                    const grid::SubLattice& lattice, const std::string& path) {
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
  const auto start = Clock::now();
  const grid::Grid view = evaluateView(decoder, viewField(decoder, channels, lattice), lattice);
  DecodedOutputTimes times;
  times.evaluateMs = ms(Clock::now() - start);
  const auto t0 = Clock::now();
  io::writeGrid(view, path);
  times.writeMs = ms(Clock::now() - t0);
  return times;
}

} // namespace splinewave::app
