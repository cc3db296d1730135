// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The server-side pipeline of Fig. 6 (paper §3.1): constraint extraction, normalisation to
/// [0, 1] (§3.2), wavelet transform (§2.1), global and local oracles (§2.2–2.3), channel
/// ordering (Fig. 7), quantisation (eq. 8), entropy coding (§3.2), lossless constraints (§3.3),
/// and the .swv stream.
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/oracle/local_oracle.hpp"
#include "splinewave/stream/swv_format.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace splinewave::compress {

enum class OracleMethod { Greedy, Magnitude, None };

/// What decides how many coefficients survive (and, for PSNR / rate, the quantisation bits).
enum class TargetKind {
  All,         ///< keep every coefficient (only quantisation loses information)
  KeepFraction,///< value = fraction of all coefficients kept (0, 1]
  Count,       ///< value = number of coefficients kept
  L2Error,     ///< value = L2 error bound in data units (RMS over the domain)
  Psnr,        ///< value = target PSNR in dB over the samples (20 log10(range / RMSE))
  Bpp          ///< value = bits per value of the whole stream; met from below within 2 %
};

struct CompressSettings {
  int order = 4;
  int levels = -1;            ///< −1: wavelet::defaultLevels (rate / PSNR targets also try one more and keep the better)
  int quantBits = 12;         ///< 2…31; 0 = choose (PSNR and rate targets search it)
  OracleMethod oracle = OracleMethod::Greedy;
  stream::Coder coder = stream::Coder::Paper; ///< §3.2 coder, or the context-modelling coder
  /// Let the target choose the coder (resolvedCoder()); `coder` is then the choice for the
  /// targets the rule leaves to it.
  bool coderAuto = false;
  TargetKind target = TargetKind::All;
  double targetValue = 0.0;
  std::vector<oracle::Region> regions;            ///< local oracle (sample-index coordinates)
  std::vector<constraint::Polyline> constraints;  ///< values are filled in from the data if empty
};

/// The coder a compression with \p settings uses: `coder`, unless `coderAuto`, where a PSNR
/// target without local-oracle regions takes the bit-plane coder (measured smaller than the
/// context coder at 11 of the 12 anchor PSNRs of docs/benchmarks-compression.md, and 5–10× faster
/// on the MRI: its target is met by truncation, not by a search), and every other target `coder`.
stream::Coder resolvedCoder(const CompressSettings& settings);

struct CompressReport {
  std::vector<std::size_t> dims;
  stream::Coder coder = stream::Coder::Paper; ///< the coder used (resolvedCoder())
  bool usedOracle = false; ///< whether the oracle chose the kept coefficients (not with no target, nor a bit-plane cut)
  std::uint64_t originalBytes = 0;   ///< at the source value type
  std::uint64_t compressedBytes = 0;
  double ratio = 0, bitsPerValue = 0;
  double psnrDb = 0, rmse = 0, maxAbsError = 0; ///< over valid samples, data units
  std::size_t keptCoefficients = 0, totalCoefficients = 0;
  int levels = 0, quantBits = 0;
  struct Channel {
    std::uint64_t bytes = 0;
    std::size_t coefficients = 0, nonzero = 0;
  };
  std::vector<Channel> channels;
  std::map<std::string, double> timingsMs; ///< per stage
};

/// Compresses \p grid into a .swv stream. Throws InvalidArgument for bad settings (naming the
/// option) and for grids without a valid sample.
std::vector<std::uint8_t> compressGrid(const grid::Grid& grid, const CompressSettings& settings,
                                       CompressReport* report = nullptr);
/// The same stream, taking \p grid's values: they are kept in the narrowest type that holds
/// them exactly (grid::CompactSamples) and the float64 vector is freed, so the whole compression
/// of an 8- or 16-bit grid stays within a few bytes a sample beyond its transform. A grid with
/// no-data cells or non-finite values is compressed as by the overload above.
std::vector<std::uint8_t> compressGrid(grid::Grid&& grid, const CompressSettings& settings,
                                       CompressReport* report = nullptr);

/// Error statistics of \p decoded against \p original over samples valid in \p original.
struct ErrorStats {
  double psnrDb = 0, rmse = 0, maxAbsError = 0, range = 0;
};
ErrorStats compareGrids(const grid::Grid& original, const grid::Grid& decoded);
/// compareGrids() of \p decoded as `decompress` writes it: each value rounded (and clamped) to
/// \p original's source type (grid::Grid::outputValue), without a copy of the grid.
ErrorStats compareWritten(const grid::Grid& original, const grid::Grid& decoded);

} // namespace splinewave::compress
