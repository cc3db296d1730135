// SPDX-License-Identifier: AGPL-3.0-or-later
// Banded matrices, banded Cholesky and banded LU (paper §2.1, Fig. 3: linear-time solves).
#include "splinewave/wavelet/banded.hpp"

#include "banded_row_kernels.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace splinewave::wavelet {

void BandedRows::setRow(std::size_t r, std::size_t first, const double* values, std::size_t count) {
  assert(r < m_rows && m_offset[r] == m_values.size());
  assert(count == 0 || first + count <= m_cols);
  m_first[r] = first;
  m_values.insert(m_values.end(), values, values + count);
  m_offset[r + 1] = m_values.size();
}

double BandedRows::at(std::size_t r, std::size_t c) const {
  const std::size_t f = m_first[r];
  if (c < f || c >= f + rowLength(r)) return 0.0;
  return m_values[m_offset[r] + (c - f)];
}

std::size_t BandedRows::nonzerosInRow(std::size_t r) const {
  const double* v = rowValues(r);
  return std::size_t(std::count_if(v, v + rowLength(r), [](double x) { return x != 0.0; }));
}

std::vector<double> BandedRows::column(std::size_t c) const {
  std::vector<double> out(m_rows, 0.0);
  for (std::size_t r = 0; r < m_rows; ++r) out[r] = at(r, c);
  return out;
}

std::size_t BandedRows::halfBandwidth() const {
  std::size_t bw = 0;
  for (std::size_t r = 0; r < m_rows; ++r) {
    const std::size_t len = rowLength(r);
    if (len == 0) continue;
    const std::size_t f = m_first[r], l = f + len - 1;
    bw = std::max({bw, r > f ? r - f : f - r, l > r ? l - r : r - l});
  }
  return bw;
}

BandedRows BandedRows::transposed() const {
  std::vector<std::size_t> lo(m_cols, m_rows), hi(m_cols, 0);
  for (std::size_t r = 0; r < m_rows; ++r)
    for (std::size_t j = 0; j < rowLength(r); ++j) {
      const std::size_t c = m_first[r] + j;
      lo[c] = std::min(lo[c], r);
      hi[c] = std::max(hi[c], r);
    }
  BandedRows t(m_cols, m_rows);
  std::vector<double> row;
  for (std::size_t c = 0; c < m_cols; ++c) {
    if (lo[c] > hi[c]) {
      t.setRow(c, 0, nullptr, 0);
      continue;
    }
    row.assign(hi[c] - lo[c] + 1, 0.0);
    for (std::size_t r = lo[c]; r <= hi[c]; ++r) row[r - lo[c]] = at(r, c);
    t.setRow(c, lo[c], row.data(), row.size());
  }
  return t;
}

BandedRows BandedRows::fromColumns(std::size_t rows, const std::vector<std::size_t>& first,
                                   const std::vector<std::vector<double>>& values) {
  const std::size_t cols = first.size();
  std::vector<std::size_t> lo(rows, cols), hi(rows, 0);
  for (std::size_t c = 0; c < cols; ++c)
    for (std::size_t j = 0; j < values[c].size(); ++j) {
      const std::size_t r = first[c] + j;
      assert(r < rows);
      lo[r] = std::min(lo[r], c);
      hi[r] = std::max(hi[r], c);
    }
  BandedRows m(rows, cols);
  std::vector<double> row;
  for (std::size_t r = 0; r < rows; ++r) {
    if (lo[r] > hi[r]) {
      m.setRow(r, 0, nullptr, 0);
      continue;
    }
    row.assign(hi[r] - lo[r] + 1, 0.0);
    for (std::size_t c = lo[r]; c <= hi[r]; ++c) {
      const std::ptrdiff_t j = std::ptrdiff_t(r) - std::ptrdiff_t(first[c]);
      if (j >= 0 && std::size_t(j) < values[c].size()) row[c - lo[r]] = values[c][std::size_t(j)];
    }
    m.setRow(r, lo[r], row.data(), row.size());
  }
  return m;
}

BandedRows product(const BandedRows& a, const BandedRows& b) {
  assert(a.cols() == b.rows());
  BandedRows out(a.rows(), b.cols());
  std::vector<double> row;
  for (std::size_t r = 0; r < a.rows(); ++r) {
    std::size_t lo = b.cols(), hi = 0;
    for (std::size_t j = 0; j < a.rowLength(r); ++j) {
      const std::size_t m = a.firstCol(r) + j;
      if (b.rowLength(m) == 0 || a.rowValues(r)[j] == 0.0) continue;
      lo = std::min(lo, b.firstCol(m));
      hi = std::max(hi, b.firstCol(m) + b.rowLength(m) - 1);
    }
    if (lo > hi) {
      out.setRow(r, 0, nullptr, 0);
      continue;
    }
    row.assign(hi - lo + 1, 0.0);
    for (std::size_t j = 0; j < a.rowLength(r); ++j) {
      const std::size_t m = a.firstCol(r) + j;
      const double av = a.rowValues(r)[j];
      if (av == 0.0) continue;
      for (std::size_t q = 0; q < b.rowLength(m); ++q) row[b.firstCol(m) + q - lo] += av * b.rowValues(m)[q];
    }
    out.setRow(r, lo, row.data(), row.size());
  }
  return out;
}

void BandedRows::multiply(const double* x, double* y) const {
  for (std::size_t r = 0; r < m_rows; ++r) {
    const double* v = rowValues(r);
    const double* xs = x + m_first[r];
    double s = 0.0;
    for (std::size_t j = 0, n = rowLength(r); j < n; ++j) s += v[j] * xs[j];
    y[r] = s;
  }
}

namespace {

constexpr std::size_t kBlock = detail::kLineBlock;

/// Copies rows [row0, row0 + count) of lines o0 … o0 + kBlock − 1 (inner == 1) into buf[count][kBlock].
void gatherLines(const double* base, std::size_t lineLength, std::size_t o0, std::size_t row0, std::size_t count,
                 double* buf) {
  for (std::size_t b = 0; b < kBlock; ++b) {
    const double* line = base + (o0 + b) * lineLength + row0;
    for (std::size_t r = 0; r < count; ++r) buf[r * kBlock + b] = line[r];
  }
}

void scatterLines(const double* buf, double* base, std::size_t lineLength, std::size_t o0, std::size_t row0,
                  std::size_t count) {
  for (std::size_t b = 0; b < kBlock; ++b) {
    double* line = base + (o0 + b) * lineLength + row0;
    for (std::size_t r = 0; r < count; ++r) line[r] = buf[r * kBlock + b];
  }
}

std::vector<double>& scratch(int which) {
  thread_local std::vector<double> buffers[3];
  return buffers[which];
}

} // namespace

void BandedRows::applyAlongAxis(const double* in, const AxisLines& inLines, std::size_t inRow0,
                                double* out, const AxisLines& outLines, std::size_t outRow0,
                                bool accumulate) const {
  assert(inLines.inner == outLines.inner && inLines.outer == outLines.outer);
  const std::size_t inner = inLines.inner;
  std::size_t oStart = 0;
  if (inner == 1 && inLines.outer >= kBlock) {
    auto& bin = scratch(0);
    auto& bout = scratch(1);
    bin.resize(m_cols * kBlock);
    bout.resize(m_rows * kBlock);
    const AxisLines bi{1, kBlock, m_cols}, bo{1, kBlock, m_rows};
    for (; oStart + kBlock <= inLines.outer; oStart += kBlock) {
      gatherLines(in, inLines.lineLength, oStart, inRow0, m_cols, bin.data());
      if (accumulate) gatherLines(out, outLines.lineLength, oStart, outRow0, m_rows, bout.data());
      applyAlongAxis(bin.data(), bi, 0, bout.data(), bo, 0, accumulate);
      scatterLines(bout.data(), out, outLines.lineLength, oStart, outRow0, m_rows);
    }
  }
  for (std::size_t o = oStart; o < inLines.outer; ++o) {
    const double* inLine = in + (o * inLines.lineLength + inRow0) * inner;
    double* outLine = out + (o * outLines.lineLength + outRow0) * inner;
    if (inner == 1) {
      for (std::size_t r = 0; r < m_rows; ++r) {
        const double s = detail::contiguousRow(*this, r, inLine);
        outLine[r] = accumulate ? outLine[r] + s : s;
      }
      continue;
    }
    for (std::size_t r = 0; r < m_rows; ++r) detail::stridedRow(*this, r, inLine, outLine + r * inner, inner, accumulate);
  }
}

// ---------------------------------------------------------------------------------------------

BandedCholesky::BandedCholesky(const BandedRows& a) : m_n(a.rows()), m_bw(a.halfBandwidth()) {
  const std::size_t w = m_bw + 1;
  m_l.assign(m_n * w, 0.0);
  m_invDiag.assign(m_n, 0.0);
  auto L = [&](std::size_t i, std::size_t j) -> double& { return m_l[i * w + (m_bw + j - i)]; };
  for (std::size_t i = 0; i < m_n; ++i) {
    const std::size_t j0 = i >= m_bw ? i - m_bw : 0;
    for (std::size_t j = j0; j <= i; ++j) {
      double s = a.at(i, j);
      const std::size_t k0 = std::max(j0, j >= m_bw ? j - m_bw : 0);
      for (std::size_t k = k0; k < j; ++k) s -= L(i, k) * L(j, k);
      if (j == i) {
        if (!(s > 0.0))
          throw Error("banded Cholesky: matrix not positive definite at row " + std::to_string(i));
        L(i, i) = std::sqrt(s);
        m_invDiag[i] = 1.0 / L(i, i);
      } else {
        L(i, j) = s * m_invDiag[j];
      }
    }
  }
}

double BandedCholesky::pivotRatio() const {
  double lo = 1e300, hi = 0.0;
  for (std::size_t i = 0; i < m_n; ++i) {
    const double d = 1.0 / m_invDiag[i];
    lo = std::min(lo, d * d);
    hi = std::max(hi, d * d);
  }
  return hi > 0 ? lo / hi : 0.0;
}

void BandedCholesky::solve(double* b) const {
  AxisLines lines{1, 1, m_n};
  solveAlongAxis(b, lines, 0);
}

void BandedCholesky::solveAlongAxis(double* data, const AxisLines& lines, std::size_t row0) const {
  const std::size_t w = m_bw + 1, inner = lines.inner;
  std::size_t oStart = 0;
  if (inner == 1 && lines.outer >= kBlock) {
    auto& buf = scratch(2);
    buf.resize(m_n * kBlock);
    for (; oStart + kBlock <= lines.outer; oStart += kBlock) {
      gatherLines(data, lines.lineLength, oStart, row0, m_n, buf.data());
      solveAlongAxis(buf.data(), AxisLines{1, kBlock, m_n}, 0);
      scatterLines(buf.data(), data, lines.lineLength, oStart, row0, m_n);
    }
  }
  for (std::size_t o = oStart; o < lines.outer; ++o) {
    double* x = data + (o * lines.lineLength + row0) * inner;
    // Forward: L y = b.
    for (std::size_t i = 0; i < m_n; ++i) {
      const std::size_t j0 = i >= m_bw ? i - m_bw : 0;
      const double* li = &m_l[i * w + (m_bw - (i - j0))];
      double* xi = x + i * inner;
      if (inner == 1) {
        double s = xi[0];
        for (std::size_t j = j0; j < i; ++j) s -= li[j - j0] * x[j];
        xi[0] = s * m_invDiag[i];
        continue;
      }
      for (std::size_t j = j0; j < i; ++j) {
        const double a = li[j - j0];
        const double* xj = x + j * inner;
        for (std::size_t q = 0; q < inner; ++q) xi[q] -= a * xj[q];
      }
      const double d = m_invDiag[i];
      for (std::size_t q = 0; q < inner; ++q) xi[q] *= d;
    }
    // Backward: Lᵀ x = y.
    for (std::size_t i = m_n; i-- > 0;) {
      double* xi = x + i * inner;
      const double d = m_invDiag[i];
      if (inner == 1) {
        xi[0] *= d;
      } else {
        for (std::size_t q = 0; q < inner; ++q) xi[q] *= d;
      }
      const std::size_t j0 = i >= m_bw ? i - m_bw : 0;
      const double* li = &m_l[i * w + (m_bw - (i - j0))];
      for (std::size_t j = j0; j < i; ++j) {
        const double a = li[j - j0];
        double* xj = x + j * inner;
        if (inner == 1) {
          xj[0] -= a * xi[0];
        } else {
          for (std::size_t q = 0; q < inner; ++q) xj[q] -= a * xi[q];
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------

BandedLU::BandedLU(const BandedRows& a) : m_n(a.rows()) {
  assert(a.rows() == a.cols());
  for (std::size_t r = 0; r < m_n; ++r) {
    const std::size_t len = a.rowLength(r);
    if (len == 0) throw Error("banded LU: empty row " + std::to_string(r));
    const std::size_t f = a.firstCol(r), l = f + len - 1;
    if (f < r) m_kl = std::max(m_kl, r - f);
    if (l > r) m_ku = std::max(m_ku, l - r);
  }
  m_ld = 2 * m_kl + m_ku + 1;
  m_ab.assign(m_ld * m_n, 0.0);
  m_pivot.assign(m_n, 0);
  for (std::size_t r = 0; r < m_n; ++r)
    for (std::size_t j = 0; j < a.rowLength(r); ++j) ab(r, a.firstCol(r) + j) = a.rowValues(r)[j];
  const std::size_t kv = m_kl + m_ku; // upper bandwidth of U after pivoting
  for (std::size_t j = 0; j < m_n; ++j) {
    const std::size_t last = std::min(m_n - 1, j + m_kl);
    std::size_t p = j;
    double best = std::abs(ab(j, j));
    for (std::size_t i = j + 1; i <= last; ++i)
      if (std::abs(ab(i, j)) > best) best = std::abs(ab(i, j)), p = i;
    if (!(best > 0.0)) throw Error("banded LU: singular matrix at column " + std::to_string(j));
    m_pivot[j] = p;
    const std::size_t colEnd = std::min(m_n - 1, j + kv);
    if (p != j)
      for (std::size_t c = j; c <= colEnd; ++c) std::swap(ab(j, c), ab(p, c));
    const double inv = 1.0 / ab(j, j);
    for (std::size_t i = j + 1; i <= last; ++i) {
      const double m = ab(i, j) * inv;
      ab(i, j) = m;
      if (m == 0.0) continue;
      for (std::size_t c = j + 1; c <= colEnd; ++c) ab(i, c) -= m * ab(j, c);
    }
  }
}

void BandedLU::solve(double* b) const {
  AxisLines lines{1, 1, m_n};
  solveAlongAxis(b, lines);
}

void BandedLU::solveAlongAxis(double* data, const AxisLines& lines) const {
  const std::size_t inner = lines.inner, kv = m_kl + m_ku;
  std::size_t oStart = 0;
  if (inner == 1 && lines.outer >= kBlock) {
    auto& buf = scratch(2);
    buf.resize(m_n * kBlock);
    for (; oStart + kBlock <= lines.outer; oStart += kBlock) {
      gatherLines(data, lines.lineLength, oStart, 0, m_n, buf.data());
      solveAlongAxis(buf.data(), AxisLines{1, kBlock, m_n});
      scatterLines(buf.data(), data, lines.lineLength, oStart, 0, m_n);
    }
  }
  for (std::size_t o = oStart; o < lines.outer; ++o) {
    double* x = data + o * lines.lineLength * inner;
    for (std::size_t j = 0; j < m_n; ++j) {
      double* xj = x + j * inner;
      if (m_pivot[j] != j) {
        double* xp = x + m_pivot[j] * inner;
        for (std::size_t q = 0; q < inner; ++q) std::swap(xj[q], xp[q]);
      }
      const std::size_t last = std::min(m_n - 1, j + m_kl);
      for (std::size_t i = j + 1; i <= last; ++i) {
        const double m = ab(i, j);
        if (m == 0.0) continue;
        double* xi = x + i * inner;
        for (std::size_t q = 0; q < inner; ++q) xi[q] -= m * xj[q];
      }
    }
    for (std::size_t j = m_n; j-- > 0;) {
      double* xj = x + j * inner;
      const double inv = 1.0 / ab(j, j);
      for (std::size_t q = 0; q < inner; ++q) xj[q] *= inv;
      const std::size_t first = j >= kv ? j - kv : 0;
      for (std::size_t i = first; i < j; ++i) {
        const double u = ab(i, j);
        if (u == 0.0) continue;
        double* xi = x + i * inner;
        for (std::size_t q = 0; q < inner; ++q) xi[q] -= u * xj[q];
      }
    }
  }
}

} // namespace splinewave::wavelet
