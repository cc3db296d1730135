// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A continuous tensor-product B-spline function f on the sample domain (paper eqs. 10–12):
/// evaluation of f and ∇f anywhere in O(k^D) per point, and batched evaluation on lattices.
/// Coordinates are sample-index coordinates: x_a ∈ [0, N_a − 1] for the original grid; sample
/// i sits at x = i. Internally u_a = x_a / n_{M,a} ∈ [0, 1] (the padded domain).
#include "splinewave/grid/nd_array.hpp"
#include "splinewave/wavelet/bspline_basis.hpp"

#include <span>
#include <vector>

namespace splinewave::wavelet {

class BSplineField {
public:
  BSplineField() = default;
  /// \param order k; \param intervals n_s per axis of the level the coefficients belong to;
  /// \param coefficients dims n_s + k − 1 per axis; \param sampleIntervals n_M per axis (the
  /// finest level, which maps sample index x to u = x / n_M).
  BSplineField(int order, std::vector<std::size_t> intervals, grid::NdArray coefficients,
               std::vector<std::size_t> sampleIntervals);

  std::size_t rank() const { return m_bases.size(); }
  int order() const { return m_order; }
  const grid::NdArray& coefficients() const { return m_coefficients; }
  /// n_s per axis.
  std::size_t intervals(std::size_t axis) const { return m_bases[axis].intervals(); }
  /// du/dx along \p axis: 1 / n_M, the unit-domain length of one sample step.
  double unitPerSample(std::size_t axis) const { return m_toUnit[axis]; }
  /// Makes one unit of sample-index coordinate along axis a worth \p samplesPerStep[a] samples
  /// of the original grid: the same function, addressed by the index of a coarser lattice that
  /// spans the same domain (a display lattice, app/view_lattice.hpp). Size rank(), entries > 0.
  void scaleSampleAxes(std::span<const double> samplesPerStep);
  /// Makes f offset + scale · f, coefficient by coefficient (c ↦ offset + scale · c: B-splines
  /// form a partition of unity, so affine maps of the function are those of its coefficients).
  void mapValues(double offset, double scale);

  /// f(x), x of size rank() in sample-index coordinates (clamped to the domain).
  double value(std::span<const double> x) const;
  /// f(x) and ∂f/∂x_a (per sample-index unit) into \p gradient (size rank()).
  double valueAndGradient(std::span<const double> x, std::span<double> gradient) const;

  /// Values on the lattice coords[0] × coords[1] × … (axis 0 fastest), by separable
  /// contraction: cost O(Σ_a L_a · k · Π_{b>a} (n_b + k − 1)) rather than k^D per point.
  grid::NdArray evaluateLattice(const std::vector<std::vector<double>>& coords) const;
  /// The lattice points whose last-axis coordinate is coords.back()[first … last) — a slab of
  /// evaluateLattice(coords), bit-identical to it — into \p out (resized; axis 0 fastest), with
  /// \p spare as scratch (pass the same two vectors for every slab: no fresh pages per slab).
  /// Reads only the coefficients the slab's B-splines touch, so evaluating slab by slab costs
  /// the coefficients plus a few slabs of memory instead of two lattices.
  void evaluateLatticeSlab(const std::vector<std::vector<double>>& coords, std::size_t first, std::size_t last,
                           std::vector<double>& out, std::vector<double>& spare) const;

private:
  int m_order = 0;
  std::vector<BSplineBasis> m_bases;
  std::vector<double> m_toUnit; ///< 1 / n_M per axis
  grid::NdArray m_coefficients;
};

} // namespace splinewave::wavelet
