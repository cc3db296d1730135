// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The B-spline volume restricted to the edges of the sample lattice (paper §5.2, fast path):
/// along an edge from lattice point p to p + d (d ∈ {0, 1}³, one cell) the tensor-product
/// spline of order k is a polynomial of degree (k − 1) · |d| in the edge parameter t, whose
/// power-basis coefficients are a small contraction of the k³ neighbouring coefficients with
/// per-axis Taylor matrices (exact: from the basis derivatives at the cell's corner). The
/// crossing is then found on that polynomial — no pointwise field evaluation.
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace splinewave::implicit {

class LatticeEdgeSpline {
public:
  /// Highest order supported (degree ≤ 3 (k − 1) along a body diagonal).
  static constexpr int kMaxOrder = 8;
  static constexpr int kMaxDegree = 3 * (kMaxOrder - 1);

  /// \p field: a rank-3 B-spline (any level); \p latticeDims: lattice points per axis, x fastest,
  /// each ≥ 2, with (N_a − 1) · field.unitPerSample(a) ≤ 1 (inside the field's domain).
  /// Throws InvalidArgument if these do not hold or the order exceeds kMaxOrder. Keeps a
  /// pointer to \p field, which must outlive this object.
  LatticeEdgeSpline(const wavelet::BSplineField& field, std::array<std::size_t, 3> latticeDims);

  /// Power-basis coefficients coeffs[0…degree] of g(t) = f(p + t d), t ∈ [0, 1]; returns the
  /// degree. \p p: lattice point, \p dir: d as bits (bit a = moves along axis a, 1…7), the edge
  /// must stay inside the lattice.
  int edgePolynomial(const std::array<std::size_t, 3>& p, unsigned dir, double* coeffs) const;

  /// Edge parameter t ∈ [0, 1] of a point where f(p + t d) = τ; \p interior0: p is interior
  /// (f > τ) and p + d is not, or vice versa. Safeguarded Newton in a bisection bracket on the
  /// edge polynomial, to kCrossingTolerance: polynomialCrossing(), except for the axis edges of
  /// a cubic, whose search takes a fixed number of steps before it tests for the end (the same
  /// point to the tolerance; see crossings()).
  double crossing(const std::array<std::size_t, 3>& p, unsigned dir, bool interior0, double tau) const;

  /// An edge for crossings(): start point, direction bits, whether the start is interior.
  struct Edge {
    std::array<std::size_t, 3> p;
    unsigned dir;
    bool interior0;
  };
  /// crossing() of each edge, into t[0 … edges.size()): the same values, bit for bit, faster —
  /// consecutive axis edges of a cubic (order 4) have their root searches run 8 side by side, two
  /// to an SSE2 register, so that their latencies overlap.
  void crossings(std::span<const Edge> edges, double tau, double* t) const;

private:
  struct Axis {
    std::vector<std::size_t> pointFirst;  ///< first nonzero basis index at lattice coordinate x
    std::vector<double> pointWeights;     ///< k per x: basis values at x
    std::vector<std::size_t> cellFirst;   ///< first basis index on cell [x, x + 1]
    std::vector<double> cellTaylor;       ///< k × k per cell: [j][d] = d-th Taylor coefficient of basis j
  };
  int m_order = 0;
  const wavelet::BSplineField* m_field = nullptr;
  std::array<Axis, 3> m_axes;
  std::array<std::size_t, 3> m_lattice{};
  std::size_t m_strideY = 0, m_strideZ = 0;
  bool m_pointsOnKnots = true; ///< every lattice point's last basis value is 0 on every axis
};

/// Root of the polynomial coeffs[0…degree] − τ in [0, 1], given that its sign at t = 0 is
/// positive when \p interior0 (else non-positive) and opposite at t = 1: safeguarded Newton in a
/// bisection bracket, to kCrossingTolerance.
double polynomialCrossing(const double* coeffs, int degree, bool interior0, double tau);

} // namespace splinewave::implicit
