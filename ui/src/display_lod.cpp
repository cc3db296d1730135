// SPDX-License-Identifier: AGPL-3.0-or-later
// Display meshes of terrain meshes within a triangle budget (screen-space level of detail).
#include "splinewave/ui/display_lod.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

namespace splinewave::ui {

std::size_t displayTriangleBudget(double devicePixels) {
  if (!(devicePixels > 0)) return kMaxDisplayTriangles;
  return std::clamp(std::size_t(devicePixels / 4.0), kMinDisplayTriangles, kMaxDisplayTriangles);
}

namespace {

/// The samples a display mesh's error ignores: no-data and non-finite ones.
std::vector<std::uint8_t> invalidSamples(const grid::Grid& samples) {
  std::vector<std::uint8_t> skip(samples.values.size(), 0);
  for (std::size_t i = 0; i < skip.size(); ++i)
    skip[i] = (!samples.noData.empty() && samples.noData[i]) || !std::isfinite(samples.values[i]) ? 1 : 0;
  return skip;
}

mesh::VerticalError errorAgainst(const mesh::TriMesh& m, const grid::Grid& samples) {
  return mesh::verticalError(m, samples.values, samples.dims[0], samples.dims[1], invalidSamples(samples));
}

} // namespace

DisplayMesh terrainDisplayMesh(const std::shared_ptr<const mesh::TriMesh>& trueMesh, const grid::Grid& samples,
                               const std::vector<constraint::Polyline>& constraints, double exaggeration,
                               const DisplayDetail& detail) {
  if (!trueMesh) return {};
  DisplayMesh out = terrainDisplayMesh(std::size_t(trueMesh->n_faces()), samples, constraints, exaggeration, detail);
  if (!out.simplified) out.mesh = trueMesh;
  return out;
}

DisplayMesh terrainDisplayMesh(std::size_t trueTriangles, const grid::Grid& samples,
                               const std::vector<constraint::Polyline>& constraints, double exaggeration,
                               const DisplayDetail& detail) {
  DisplayMesh out;
  const std::size_t budget = std::max<std::size_t>(2, detail.triangleBudget);
  if (trueTriangles <= budget || samples.dims.size() != 2 || samples.dims[0] < 2 || samples.dims[1] < 2) return out;
  // Data units per device pixel of vertical error on screen (at the focal point).
  const double pixelsPerDataUnit = detail.pixelsPerUnit * exaggeration;
  mesh::InsertionSettings settings;
  settings.constraints = constraints;
  settings.target = mesh::ErrorTarget::TriangleBudget;
  settings.maxTriangles = budget;
  mesh::TerrainMesh display = mesh::meshTerrain(samples, settings);
  mesh::VerticalError error = errorAgainst(display.mesh, samples);
  if (pixelsPerDataUnit > 0 && error.maxError * pixelsPerDataUnit < 0.5) {
    // The budget is more than the screen can show: half a pixel is enough.
    settings.target = mesh::ErrorTarget::Absolute;
    settings.epsilon = 0.5 / pixelsPerDataUnit;
    mesh::TerrainMesh coarser = mesh::meshTerrain(samples, settings);
    if (coarser.mesh.n_faces() < display.mesh.n_faces()) {
      display = std::move(coarser);
      error = errorAgainst(display.mesh, samples);
    }
  }
  out.mesh = std::make_shared<const mesh::TriMesh>(std::move(display.mesh));
  out.simplified = true;
  out.maxError = error.maxError;
  out.errorPixels = pixelsPerDataUnit > 0 ? error.maxError * pixelsPerDataUnit : 0;
  return out;
}

double latticeDisplayError(const std::vector<mesh::LatticeTriangle>& triangles, const mesh::LatticeValues& heights,
                           const grid::Grid& samples) {
  if (samples.dims.size() != 2 || heights.n0 != samples.dims[0] || heights.n1 != samples.dims[1])
    throw InvalidArgument("latticeDisplayError: the heights' " + std::to_string(heights.n0) + " × " +
                          std::to_string(heights.n1) + " lattice is not the samples' grid");
  const bool allValid = !samples.hasNoData() && std::all_of(samples.values.begin(), samples.values.end(),
                                                             [](double v) { return std::isfinite(v); });
  const std::vector<std::uint8_t> skip = allValid ? std::vector<std::uint8_t>{} : invalidSamples(samples);
  return mesh::maxVerticalError(triangles, std::span(heights.values).first(heights.n0 * heights.n1), samples.values,
                                heights.n0, heights.n1, skip);
}

} // namespace splinewave::ui
