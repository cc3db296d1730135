// SPDX-License-Identifier: AGPL-3.0-or-later
// One-pass application of two banded operators along an axis (paper §2.1, Fig. 3): their sum
// A·x_a + B·x_b (reconstruction, c_{j+1} = P c_j + Q d_j) or their stack [A; B]·x
// (decomposition's right-hand sides PtPhi·c_{j+1} and QtPhi·c_{j+1}). Both perform exactly the
// floating-point operations of the two BandedRows::applyAlongAxis calls they replace, element
// by element in the same order, so results are bit-identical; what they save is a second sweep
// over the data and, along axis 0, the second transposing gather (and for the sum the
// gather/scatter of the partial output).
#include "splinewave/wavelet/banded.hpp"

#include "banded_row_kernels.hpp"

#include <algorithm>
#include <cassert>

namespace splinewave::wavelet {

namespace {

constexpr std::size_t kBlock = detail::kLineBlock; // as BandedRows::applyAlongAxis
using detail::contiguousRow;
using detail::stridedRow;

std::vector<double>& scratch(int which) {
  thread_local std::vector<double> buffers[2];
  return buffers[which];
}

} // namespace

void applySumAlongAxis(const BandedRows& a, std::size_t aRow0, const BandedRows& b, std::size_t bRow0,
                       const double* in, const AxisLines& inLines, double* out, const AxisLines& outLines) {
  assert(a.rows() == b.rows());
  assert(inLines.inner == outLines.inner && inLines.outer == outLines.outer);
  const std::size_t inner = inLines.inner, rows = a.rows();
  std::size_t oStart = 0;
  if (inner == 1 && inLines.outer >= kBlock) {
    // applyAlongAxis transposes kBlock lines into a scratch buffer and runs the strided kernel
    // with inner == kBlock on it; so does this, for both operators on one gathered block.
    const std::size_t lo = std::min(aRow0, bRow0), hi = std::max(aRow0 + a.cols(), bRow0 + b.cols());
    const std::size_t count = hi - lo;
    auto& bin = scratch(0);
    auto& bout = scratch(1);
    bin.resize(count * kBlock);
    bout.resize(rows * kBlock);
    const double* binA = bin.data() + (aRow0 - lo) * kBlock;
    const double* binB = bin.data() + (bRow0 - lo) * kBlock;
    for (; oStart + kBlock <= inLines.outer; oStart += kBlock) {
      for (std::size_t l = 0; l < kBlock; ++l) {
        const double* line = in + (oStart + l) * inLines.lineLength + lo;
        for (std::size_t r = 0; r < count; ++r) bin[r * kBlock + l] = line[r];
      }
      for (std::size_t r = 0; r < rows; ++r) {
        double* y = bout.data() + r * kBlock;
        stridedRow(a, r, binA, y, kBlock, false);
        stridedRow(b, r, binB, y, kBlock, true);
      }
      for (std::size_t l = 0; l < kBlock; ++l) {
        double* line = out + (oStart + l) * outLines.lineLength;
        for (std::size_t r = 0; r < rows; ++r) line[r] = bout[r * kBlock + l];
      }
    }
  }
  for (std::size_t o = oStart; o < inLines.outer; ++o) {
    const double* inLine = in + o * inLines.lineLength * inner;
    double* outLine = out + o * outLines.lineLength * inner;
    if (inner == 1) {
      for (std::size_t r = 0; r < rows; ++r) {
        const double s = contiguousRow(a, r, inLine + aRow0);
        outLine[r] = s + contiguousRow(b, r, inLine + bRow0);
      }
      continue;
    }
    for (std::size_t r = 0; r < rows; ++r) {
      double* y = outLine + r * inner;
      stridedRow(a, r, inLine + aRow0 * inner, y, inner, false);
      stridedRow(b, r, inLine + bRow0 * inner, y, inner, true);
    }
  }
}

void applyStackedAlongAxis(const BandedRows& a, const BandedRows& b, const double* in, const AxisLines& inLines,
                           double* out, const AxisLines& outLines, std::size_t bOutRow0) {
  assert(a.cols() == b.cols());
  assert(inLines.inner == outLines.inner && inLines.outer == outLines.outer);
  const std::size_t inner = inLines.inner, cols = a.cols();
  std::size_t oStart = 0;
  if (inner == 1 && inLines.outer >= kBlock) {
    auto& bin = scratch(0);
    auto& bout = scratch(1);
    bin.resize(cols * kBlock);
    bout.resize((a.rows() + b.rows()) * kBlock);
    double* boutB = bout.data() + a.rows() * kBlock;
    for (; oStart + kBlock <= inLines.outer; oStart += kBlock) {
      for (std::size_t l = 0; l < kBlock; ++l) {
        const double* line = in + (oStart + l) * inLines.lineLength;
        for (std::size_t r = 0; r < cols; ++r) bin[r * kBlock + l] = line[r];
      }
      for (std::size_t r = 0; r < a.rows(); ++r) stridedRow(a, r, bin.data(), bout.data() + r * kBlock, kBlock, false);
      for (std::size_t r = 0; r < b.rows(); ++r) stridedRow(b, r, bin.data(), boutB + r * kBlock, kBlock, false);
      for (std::size_t l = 0; l < kBlock; ++l) {
        double* line = out + (oStart + l) * outLines.lineLength;
        for (std::size_t r = 0; r < a.rows(); ++r) line[r] = bout[r * kBlock + l];
        for (std::size_t r = 0; r < b.rows(); ++r) line[bOutRow0 + r] = boutB[r * kBlock + l];
      }
    }
  }
  for (std::size_t o = oStart; o < inLines.outer; ++o) {
    const double* inLine = in + o * inLines.lineLength * inner;
    double* outLine = out + o * outLines.lineLength * inner;
    if (inner == 1) {
      for (std::size_t r = 0; r < a.rows(); ++r) outLine[r] = contiguousRow(a, r, inLine);
      for (std::size_t r = 0; r < b.rows(); ++r) outLine[bOutRow0 + r] = contiguousRow(b, r, inLine);
      continue;
    }
    for (std::size_t r = 0; r < a.rows(); ++r) stridedRow(a, r, inLine, outLine + r * inner, inner, false);
    for (std::size_t r = 0; r < b.rows(); ++r) stridedRow(b, r, inLine, outLine + (bOutRow0 + r) * inner, inner, false);
  }
}

} // namespace splinewave::wavelet
