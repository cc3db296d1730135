// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Banded linear algebra for the linear-time transform (paper Fig. 3): row-contiguous sparse
/// matrices, banded Cholesky (Gram matrices Φ, Ψ) and banded LU with partial pivoting (the
/// interpolation system). Every operation can be applied along one axis of an N-D array laid out
/// as (outer, line, inner) with inner contiguous, so strided axes vectorise over the inner index.
#include <cstddef>
#include <vector>

namespace splinewave::wavelet {

/// Lines of an N-D array along one axis: element (o, r, i) of a line of \p lineLength rows is at
/// base[(o * lineLength + r) * inner + i].
struct AxisLines {
  std::size_t outer = 1;      ///< product of extents after the axis
  std::size_t inner = 1;      ///< product of extents before the axis
  std::size_t lineLength = 0; ///< extent of the axis in this array
};

/// A rows × cols matrix whose nonzeros in each row are a contiguous column range.
class BandedRows {
public:
  BandedRows() = default;
  BandedRows(std::size_t rows, std::size_t cols) : m_rows(rows), m_cols(cols), m_first(rows, 0), m_offset(rows + 1, 0) {}

  std::size_t rows() const { return m_rows; }
  std::size_t cols() const { return m_cols; }
  /// Sets row \p r (rows must be set in order 0, 1, …) to \p values starting at column \p first.
  void setRow(std::size_t r, std::size_t first, const double* values, std::size_t count);
  std::size_t firstCol(std::size_t r) const { return m_first[r]; }
  std::size_t rowLength(std::size_t r) const { return m_offset[r + 1] - m_offset[r]; }
  const double* rowValues(std::size_t r) const { return m_values.data() + m_offset[r]; }
  /// Entry (r, c), zero outside the stored range.
  double at(std::size_t r, std::size_t c) const;
  /// Number of stored entries of row \p r that are nonzero.
  std::size_t nonzerosInRow(std::size_t r) const;
  /// Column \p c as a dense vector of length rows().
  std::vector<double> column(std::size_t c) const;
  /// Largest |r − c| over stored entries.
  std::size_t halfBandwidth() const;
  /// The transpose, also row-contiguous (requires contiguous column ranges, which holds for all
  /// operators built here).
  BandedRows transposed() const;
  /// Builds a matrix from columns: column c has values[c] at rows first[c], first[c] + 1, …
  static BandedRows fromColumns(std::size_t rows, const std::vector<std::size_t>& first,
                                const std::vector<std::vector<double>>& values);
  /// y = A x for plain vectors.
  void multiply(const double* x, double* y) const;

  /// Applies A along an axis: out line rows [outRow0, outRow0 + rows()) (=, or += if
  /// \p accumulate) A · in line rows [inRow0, inRow0 + cols()).
  void applyAlongAxis(const double* in, const AxisLines& inLines, std::size_t inRow0, double* out,
                      const AxisLines& outLines, std::size_t outRow0, bool accumulate) const;

private:
  std::size_t m_rows = 0, m_cols = 0;
  std::vector<std::size_t> m_first, m_offset;
  std::vector<double> m_values;
};

/// Applies [A | B] along an axis in one pass: out line rows [0, a.rows()) = A · in line rows
/// [aRow0, aRow0 + a.cols()) + B · in line rows [bRow0, bRow0 + b.cols()) (a.rows() ==
/// b.rows()). The result is bit-identical to a.applyAlongAxis(in, …, aRow0, out, …, 0, false)
/// followed by b.applyAlongAxis(in, …, bRow0, out, …, 0, true) — the same operations in the same
/// order for every element — but reads and writes each line once (the reconstruction step
/// c_{j+1} = P c_j + Q d_j). \p in and \p out must not overlap.
void applySumAlongAxis(const BandedRows& a, std::size_t aRow0, const BandedRows& b, std::size_t bRow0,
                       const double* in, const AxisLines& inLines, double* out, const AxisLines& outLines);

/// Applies [A; B] along an axis in one pass: out line rows [0, a.rows()) = A · in line rows
/// [0, cols) and out line rows [bOutRow0, bOutRow0 + b.rows()) = B · in line rows [0, cols)
/// (a.cols() == b.cols()). Bit-identical to a.applyAlongAxis(in, …, 0, out, …, 0, false)
/// followed by b.applyAlongAxis(in, …, 0, out, …, bOutRow0, false), reading each input line
/// once (decomposition's PtPhi · c and QtPhi · c). \p in and \p out must not overlap.
void applyStackedAlongAxis(const BandedRows& a, const BandedRows& b, const double* in, const AxisLines& inLines,
                           double* out, const AxisLines& outLines, std::size_t bOutRow0);

/// The product a · b of row-contiguous matrices (a.cols() == b.rows()).
BandedRows product(const BandedRows& a, const BandedRows& b);

/// Cholesky factorisation L Lᵀ of a symmetric positive definite banded matrix.
class BandedCholesky {
public:
  BandedCholesky() = default;
  /// Factorises symmetric \p a (all rows stored); throws splinewave::Error if not positive definite.
  explicit BandedCholesky(const BandedRows& a);
  std::size_t size() const { return m_n; }
  std::size_t bandwidth() const { return m_bw; }
  /// Solves A x = b in place for a plain vector.
  void solve(double* b) const;
  /// Solves in place along an axis, on line rows [row0, row0 + size()).
  void solveAlongAxis(double* data, const AxisLines& lines, std::size_t row0) const;
  /// Smallest diagonal entry of L squared over the largest (a cheap conditioning indicator).
  double pivotRatio() const;

private:
  std::size_t m_n = 0, m_bw = 0;
  std::vector<double> m_l;    ///< row i: L(i, i − bw … i) at m_l[i * (bw + 1) …], diagonal last
  std::vector<double> m_invDiag;
};

/// LU factorisation with partial pivoting of a general banded square matrix (LAPACK gbtrf-style).
class BandedLU {
public:
  BandedLU() = default;
  /// Factorises square \p a; throws splinewave::Error if singular.
  explicit BandedLU(const BandedRows& a);
  std::size_t size() const { return m_n; }
  /// Solves A x = b in place for a plain vector.
  void solve(double* b) const;
  /// Solves in place along an axis, on line rows [0, size()) of lines of length size().
  void solveAlongAxis(double* data, const AxisLines& lines) const;

private:
  std::size_t m_n = 0, m_kl = 0, m_ku = 0, m_ld = 0;
  std::vector<double> m_ab;          ///< band storage, column-major with leading dimension m_ld
  std::vector<std::size_t> m_pivot;  ///< row interchanged with row j at step j
  double& ab(std::size_t i, std::size_t j) { return m_ab[j * m_ld + (m_kl + m_ku + i - j)]; }
  double ab(std::size_t i, std::size_t j) const { return m_ab[j * m_ld + (m_kl + m_ku + i - j)]; }
};

} // namespace splinewave::wavelet
