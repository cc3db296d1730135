// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §4.2, eq. (9) and Figs. 14/18: channel-wise progressive point insertion with the
// exponentially aligned threshold ε(s) = ε0 · e^(M − s); the tree grows and never shrinks.
#include "splinewave/mesh/progressive_refiner.hpp"

#include "lattice_error.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/constraint_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace splinewave::mesh {
namespace {

constexpr std::size_t kPreallocationBytes = std::size_t(64) << 20;

// Value range of one component, or the bounding-box diagonal of three, over the lattice of stride.
double latticeRange(const LatticeValues& v, std::int32_t stride) {
  double sum = 0.0;
  for (std::size_t k = 0; k < v.components; ++k) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    detail::forAvailable(0, std::int32_t(v.n1) - 1, stride, [&](std::int32_t y) {
      detail::forAvailable(0, std::int32_t(v.n0) - 1, stride, [&](std::int32_t x) {
        lo = std::min(lo, v.at(k, std::size_t(x), std::size_t(y)));
        hi = std::max(hi, v.at(k, std::size_t(x), std::size_t(y)));
      });
    });
    sum += (hi - lo) * (hi - lo);
  }
  return std::sqrt(sum);
}

} // namespace

ProgressiveRefiner::ProgressiveRefiner(std::size_t n0, std::size_t n1, int levels, ProgressiveSettings settings,
                                       std::size_t components)
    : m_levels(levels), m_settings(std::move(settings)), m_tree(n0, n1, levels) {
  if (components != 1 && components != 3)
    throw InvalidArgument("ProgressiveRefiner: components must be 1 or 3, got " + std::to_string(components));
  if (m_settings.target != ErrorTarget::TriangleBudget && !(m_settings.epsilon0 >= 0))
    throw InvalidArgument("ProgressiveRefiner: epsilon0 must be ≥ 0");
  if (m_settings.target == ErrorTarget::TriangleBudget && m_settings.maxTriangles < 2)
    throw InvalidArgument("ProgressiveRefiner: maxTriangles must be at least 2");
  if (!(m_settings.valueRange >= 0)) throw InvalidArgument("ProgressiveRefiner: valueRange must be ≥ 0");
  if (!m_settings.noDataMask.empty() && m_settings.noDataMask.size() != n0 * n1)
    throw InvalidArgument("ProgressiveRefiner: noDataMask must be empty or N0 · N1");
  if (components == 3 && !m_settings.constraints.empty())
    throw InvalidArgument("ProgressiveRefiner: constraints apply to height fields only");
  m_values.n0 = n0;
  m_values.n1 = n1;
  m_values.components = components;
  m_values.values.assign(n0 * n1 * components, 0.0);
  // The final step may refine to every sample: room for that tree and its triangles is taken
  // (and touched) now rather than while a channel is being refined, up to a memory cap.
  const std::size_t leaves = (n0 - 1) * (n1 - 1);
  const std::size_t cells = leaves + leaves / 3 + 4 * m_tree.cells().size() + 64;
  if (cells * sizeof(QuadCell) + 2 * leaves * sizeof(LatticeTriangle) <= kPreallocationBytes) {
    m_tree.reserveCells(cells);
    m_triangles.resize(2 * leaves);
    m_triangles.clear();
  }
}

ProgressiveRefiner::ProgressiveRefiner(const wavelet::TransformPlan& plan, ProgressiveSettings settings)
    : ProgressiveRefiner(plan.sampleDims.size() == 2 ? plan.sampleDims[0] : 0,
                         plan.sampleDims.size() == 2 ? plan.sampleDims[1] : 0, plan.layout.levels, std::move(settings)) {}

double ProgressiveRefiner::threshold(int step) const {
  double eps0 = m_settings.epsilon0;
  if (m_settings.target == ErrorTarget::RelativeToRange) {
    const std::int32_t stride = std::int32_t(1) << (m_levels - std::clamp(step, 0, m_levels));
    eps0 *= m_settings.valueRange > 0 ? m_settings.valueRange : latticeRange(m_values, stride);
  }
  return eps0 * std::exp(double(m_levels - step));
}

const TerrainMesh& ProgressiveRefiner::refine(const wavelet::BSplineField& field, int step) {
  return refine(std::span<const wavelet::BSplineField>(&field, 1), step);
}

const TerrainMesh& ProgressiveRefiner::refine(std::span<const wavelet::BSplineField> fields, int step) {
  refineLattice(fields, step);
  return mesh();
}

const std::vector<LatticeTriangle>& ProgressiveRefiner::refineLattice(const wavelet::BSplineField& field, int step) {
  return refineLattice(std::span<const wavelet::BSplineField>(&field, 1), step);
}

const std::vector<LatticeTriangle>& ProgressiveRefiner::refineLattice(std::span<const wavelet::BSplineField> fields, int step) {
  if (fields.size() != m_values.components)
    throw InvalidArgument("ProgressiveRefiner::refine: expected " + std::to_string(m_values.components) +
                          " fields, got " + std::to_string(fields.size()));
  if (step < 0 || step > m_levels)
    throw InvalidArgument("ProgressiveRefiner::refine: step must be 0 … " + std::to_string(m_levels) + ", got " +
                          std::to_string(step));
  if (step < m_step)
    throw InvalidArgument("ProgressiveRefiner::refine: step " + std::to_string(step) + " is below the previous step " +
                          std::to_string(m_step) + " (the tree never shrinks)");
  const std::int32_t stride = std::int32_t(1) << (m_levels - step);
  for (std::size_t k = 0; k < fields.size(); ++k)
    evaluateOnLattice(fields[k], m_values.n0, m_values.n1, stride, m_values, k, m_values.components);
  refineAlongPolylines(m_tree, m_settings.constraints, step);
  const bool guarantee = m_settings.guaranteeAtFinalStep && step == m_levels;
  if (m_settings.target == ErrorTarget::TriangleBudget) {
    refineToBudget(m_tree, m_values, m_settings.maxTriangles, m_settings.splitTest, step, stride);
  } else {
    const double eps = threshold(step);
    refineToThreshold(m_tree, m_values, std::vector<double>(m_values.components, eps), m_settings.splitTest, guarantee,
                      step, stride, nullptr, &m_triangles);
  }
  m_step = step;
  if (!guarantee || m_settings.target == ErrorTarget::TriangleBudget) {
    m_triangles.clear(); // keeps the buffer
    triangulateLeaves(m_tree, &m_values, stride, m_triangles);
  }
  m_meshValid = false;
  return m_triangles;
}

const TerrainMesh& ProgressiveRefiner::mesh() {
  if (m_meshValid || m_step < 0) return m_mesh;
  const std::int32_t stride = std::int32_t(1) << (m_levels - m_step);
  m_mesh = buildTerrainMesh(m_tree, m_values, stride, m_settings.constraints, m_settings.noDataMask,
                            m_values.components == 3 ? LatticeEmbedding::Components3 : LatticeEmbedding::HeightField,
                            &m_triangles);
  m_mesh.epsilon = m_settings.target == ErrorTarget::TriangleBudget ? 0.0 : threshold(m_step);
  m_meshValid = true;
  return m_mesh;
}

} // namespace splinewave::mesh
