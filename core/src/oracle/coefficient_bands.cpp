// SPDX-License-Identifier: AGPL-3.0-or-later
// Band structure and Kronecker Gram columns of the detail coefficients (paper §2.2, eqs. 5–7):
// G_band(l, i) = Π_a G_a(l_a, i_a), G_a = Ψ_j (wavelet axis a) or Φ_j (scaling axis a).
#include "splinewave/oracle/coefficient_bands.hpp"

#include <algorithm>
#include <cassert>

namespace splinewave::oracle {

CoefficientBands::CoefficientBands(const wavelet::PyramidLayout& layout) : m_layout(layout) {
  const std::size_t rank = layout.rank();
  m_detailBegin = grid::NdArray::count(layout.scalingDims(0));
  std::size_t pos = m_detailBegin;
  for (int j = 0; j < layout.levels; ++j) {
    std::vector<std::shared_ptr<const wavelet::LevelOperators>> ops(rank);
    for (std::size_t a = 0; a < rank; ++a) {
      ops[a] = wavelet::levelOperators(layout.order, layout.intervals(a, j));
      m_ops.push_back(ops[a]);
    }
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) {
      Band band;
      band.level = j;
      band.band = b;
      band.begin = pos;
      band.dims = layout.bandDims(j, b);
      band.size = grid::NdArray::count(band.dims);
      band.gram.resize(rank);
      for (std::size_t a = 0; a < rank; ++a) band.gram[a] = (b >> a) & 1 ? &ops[a]->psi : &ops[a]->phiCoarse;
      pos += band.size;
      m_bandBegins.push_back(band.begin);
      m_bands.push_back(std::move(band));
    }
  }
  m_size = pos;
  assert(m_size == layout.coefficientCount());
}

std::size_t CoefficientBands::locate(std::size_t flat, std::size_t* index) const {
  assert(flat >= m_detailBegin && flat < m_size);
  const auto it = std::upper_bound(m_bandBegins.begin(), m_bandBegins.end(), flat);
  const std::size_t bi = std::size_t(it - m_bandBegins.begin()) - 1;
  const Band& band = m_bands[bi];
  std::size_t offset = flat - band.begin;
  for (std::size_t a = 0; a < band.dims.size(); ++a) {
    index[a] = offset % band.dims[a];
    offset /= band.dims[a];
  }
  return bi;
}

std::vector<double> CoefficientBands::gramDiagonal() const {
  std::vector<double> diag(m_size, 0.0);
  const std::size_t rank = this->rank();
  std::vector<std::vector<double>> axisDiag(rank);
  std::vector<std::size_t> idx(rank);
  for (const Band& band : m_bands) {
    for (std::size_t a = 0; a < rank; ++a) {
      axisDiag[a].resize(band.dims[a]);
      for (std::size_t r = 0; r < band.dims[a]; ++r) axisDiag[a][r] = band.gram[a]->at(r, r);
    }
    // Odometer over axes ≥ 1, contiguous run along axis 0.
    std::fill(idx.begin(), idx.end(), 0);
    double* out = diag.data() + band.begin;
    while (true) {
      double outer = 1.0;
      for (std::size_t a = 1; a < rank; ++a) outer *= axisDiag[a][idx[a]];
      for (std::size_t r = 0; r < band.dims[0]; ++r) *out++ = outer * axisDiag[0][r];
      std::size_t a = 1;
      for (; a < rank; ++a) {
        if (++idx[a] < band.dims[a]) break;
        idx[a] = 0;
      }
      if (a >= rank) break;
    }
  }
  return diag;
}

namespace {

struct AxisRow {
  std::size_t first, length;
  const double* values;
  double diag;
};

inline AxisRow axisRow(const wavelet::BandedRows& g, std::size_t r) {
  AxisRow row{g.firstCol(r), g.rowLength(r), g.rowValues(r), 0.0};
  if (r >= row.first && r < row.first + row.length) row.diag = row.values[r - row.first];
  return row;
}

inline void axpyRun(double* __restrict h, const double* __restrict v, std::size_t n, double s) {
  for (std::size_t t = 0; t < n; ++t) h[t] += s * v[t];
}

/// Prefetches the cache lines of h[0 … n).
inline void prefetchRun(const double* h, std::size_t n) {
  const char* p = reinterpret_cast<const char*>(h);
  const char* end = reinterpret_cast<const char*>(h + n);
  for (; p < end; p += 64) __builtin_prefetch(p, 1, 3);
  __builtin_prefetch(end - 1, 1, 3);
}

} // namespace

void CoefficientBands::prefetchGramColumn(std::size_t flat, const double* h) const {
  const std::size_t rank = this->rank();
  std::size_t index[16];
  assert(rank <= 16);
  const Band& band = m_bands[locate(flat, index)];
  const double* base = h + band.begin;
  if (rank == 1) {
    const AxisRow r0 = axisRow(*band.gram[0], index[0]);
    prefetchRun(base + r0.first, r0.length);
  } else if (rank == 2) {
    const AxisRow r0 = axisRow(*band.gram[0], index[0]);
    const AxisRow r1 = axisRow(*band.gram[1], index[1]);
    for (std::size_t t1 = 0; t1 < r1.length; ++t1) prefetchRun(base + (r1.first + t1) * band.dims[0] + r0.first, r0.length);
  } else if (rank == 3) {
    const AxisRow r0 = axisRow(*band.gram[0], index[0]);
    const AxisRow r1 = axisRow(*band.gram[1], index[1]);
    const AxisRow r2 = axisRow(*band.gram[2], index[2]);
    const std::size_t n0 = band.dims[0], n01 = n0 * band.dims[1];
    for (std::size_t t2 = 0; t2 < r2.length; ++t2)
      for (std::size_t t1 = 0; t1 < r1.length; ++t1)
        prefetchRun(base + (r2.first + t2) * n01 + (r1.first + t1) * n0 + r0.first, r0.length);
  }
}

double CoefficientBands::addGramColumn(std::size_t flat, double scale, double* h) const {
  const std::size_t rank = this->rank();
  std::size_t index[16];
  assert(rank <= 16);
  const Band& band = m_bands[locate(flat, index)];
  double* base = h + band.begin;
  if (rank == 1) {
    const AxisRow r0 = axisRow(*band.gram[0], index[0]);
    axpyRun(base + r0.first, r0.values, r0.length, scale);
    return r0.diag;
  }
  if (rank == 2) {
    const AxisRow r0 = axisRow(*band.gram[0], index[0]);
    const AxisRow r1 = axisRow(*band.gram[1], index[1]);
    const std::size_t n0 = band.dims[0];
    for (std::size_t t1 = 0; t1 < r1.length; ++t1)
      axpyRun(base + (r1.first + t1) * n0 + r0.first, r0.values, r0.length, scale * r1.values[t1]);
    return r0.diag * r1.diag;
  }
  if (rank == 3) {
    const AxisRow r0 = axisRow(*band.gram[0], index[0]);
    const AxisRow r1 = axisRow(*band.gram[1], index[1]);
    const AxisRow r2 = axisRow(*band.gram[2], index[2]);
    const std::size_t n0 = band.dims[0], n01 = n0 * band.dims[1];
    for (std::size_t t2 = 0; t2 < r2.length; ++t2) {
      const double s2 = scale * r2.values[t2];
      double* plane = base + (r2.first + t2) * n01 + r0.first;
      for (std::size_t t1 = 0; t1 < r1.length; ++t1)
        axpyRun(plane + (r1.first + t1) * n0, r0.values, r0.length, s2 * r1.values[t1]);
    }
    return r0.diag * r1.diag * r2.diag;
  }
  // General rank: odometer over axes ≥ 1.
  AxisRow rows[16];
  double diag = 1.0;
  for (std::size_t a = 0; a < rank; ++a) {
    rows[a] = axisRow(*band.gram[a], index[a]);
    diag *= rows[a].diag;
  }
  std::size_t t[16] = {};
  while (true) {
    double s = scale;
    std::size_t off = 0;
    for (std::size_t a = rank; a-- > 1;) {
      s *= rows[a].values[t[a]];
      off = off * band.dims[a] + rows[a].first + t[a];
    }
    off = off * band.dims[0] + rows[0].first;
    axpyRun(base + off, rows[0].values, rows[0].length, s);
    std::size_t a = 1;
    for (; a < rank; ++a) {
      if (++t[a] < rows[a].length) break;
      t[a] = 0;
    }
    if (a >= rank) break;
  }
  return diag;
}

} // namespace splinewave::oracle
