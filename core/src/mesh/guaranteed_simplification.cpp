// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 4 ("a final greedy vertex-removal pass that keeps the guarantee"), after paper §4.2:
// error-bounded greedy decimation by halfedge collapse of the inserted terrain mesh.
#include "splinewave/mesh/guaranteed_simplification.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/constraint_insertion.hpp"
#include "triangle_raster.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

namespace splinewave::mesh {

std::size_t removeVerticesWithinError(TerrainMesh& terrain, std::span<const double> samples, std::size_t n0,
                                      std::size_t n1, double epsilon,
                                      const std::vector<constraint::Polyline>& constraints) {
  if (!(epsilon >= 0)) throw InvalidArgument("removeVerticesWithinError: epsilon must be ≥ 0");
  if (samples.size() != n0 * n1) throw InvalidArgument("removeVerticesWithinError: samples must have n0 · n1 values");
  TriMesh& m = terrain.mesh;
  m.request_vertex_status();
  m.request_edge_status();
  m.request_face_status();
  OpenMesh::VPropHandleT<std::int32_t> sampleProp;
  OpenMesh::VPropHandleT<std::uint8_t> noDataProp;
  m.add_property(sampleProp);
  m.add_property(noDataProp);
  const std::size_t nv = m.n_vertices();
  std::vector<std::uint8_t> locked(nv, 0);
  for (const auto v : m.vertices()) {
    const std::size_t i = std::size_t(v.idx());
    m.property(sampleProp, v) = i < terrain.vertexSample.size() ? terrain.vertexSample[i] : -1;
    m.property(noDataProp, v) = i < terrain.vertexNoData.size() ? terrain.vertexNoData[i] : 0;
    bool lock = m.is_boundary(v) || m.property(sampleProp, v) < 0;
    const auto p = m.point(v);
    for (const auto& pl : constraints) lock = lock || boxNearPolyline(p[0], p[1], p[0], p[1], pl);
    locked[i] = lock ? 1 : 0;
  }
  const double inf = std::numeric_limits<double>::infinity();
  // best collapse of v: (max error, halfedge), or (inf, invalid)
  struct TriScratch {
    double x[3], y[3], z[3];
  };
  auto evaluate = [&, scratch = std::vector<TriScratch>()](OpenMesh::VertexHandle v) mutable {
    double bestErr = inf;
    OpenMesh::HalfedgeHandle best;
    std::vector<TriScratch>& tris = scratch;
    for (const auto h : m.voh_range(v)) {
      const OpenMesh::VertexHandle w = m.to_vertex_handle(h);
      const auto pw = m.point(w);
      // the faces after the collapse (all counter-clockwise, or the candidate is out)
      tris.clear();
      bool ok = true;
      for (const auto f : m.vf_range(v)) {
        TriScratch t;
        int k = 0;
        bool hasW = false;
        for (const auto u : m.fv_range(f)) {
          hasW = hasW || u == w;
          const auto p = u == v ? pw : m.point(u);
          t.x[k] = p[0];
          t.y[k] = p[1];
          t.z[k] = p[2];
          ++k;
        }
        if (hasW) continue; // this face disappears with the collapse
        const double area = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
        if (!(area > 1e-12)) {
          ok = false;
          break;
        }
        tris.push_back(t);
      }
      double worst = 0.0;
      for (std::size_t a = 0; a < tris.size() && ok; ++a) {
        const TriScratch& t = tris[a];
        detail::forEachSampleIn(t.x, t.y, n0, n1, [&](std::size_t i, std::size_t j, double w0, double w1, double w2) {
          worst = std::max(worst, std::abs(w0 * t.z[0] + w1 * t.z[1] + w2 * t.z[2] - samples[i + n0 * j]));
          ok = worst <= epsilon && worst < bestErr;
          return ok;
        });
      }
      if (ok && worst < bestErr && m.is_collapse_ok(h)) {
        bestErr = worst;
        best = h;
      }
    }
    return std::pair{bestErr, best};
  };
  // Lazy greedy: every unlocked vertex always has one queue item; a collapse only bumps the
  // version of the changed vertices, which are re-evaluated when their (old) item comes up.
  using Item = std::tuple<double, int, int, std::uint32_t>; // error, vertex, halfedge, version
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<std::uint32_t> version(nv, 0);
  std::vector<std::uint8_t> queued(nv, 0);
  auto push = [&](OpenMesh::VertexHandle v) {
    const std::size_t i = std::size_t(v.idx());
    if (locked[i]) return;
    const auto [e, h] = evaluate(v);
    queue.push({h.is_valid() ? e : inf, v.idx(), h.is_valid() ? h.idx() : -1, version[i]});
    queued[i] = 1;
  };
  for (const auto v : m.vertices()) push(v);
  std::size_t removed = 0;
  std::vector<OpenMesh::VertexHandle> ring;
  while (!queue.empty()) {
    const auto [e, vi, hi, ver] = queue.top();
    queue.pop();
    const OpenMesh::VertexHandle v(vi);
    const std::size_t i = std::size_t(vi);
    queued[i] = 0;
    if (m.status(v).deleted()) continue;
    if (ver != version[i]) { // its neighbourhood changed since: evaluate again
      push(v);
      continue;
    }
    if (hi < 0) continue; // nothing possible; a neighbour's change queues it again
    const OpenMesh::HalfedgeHandle h(hi);
    if (!m.is_collapse_ok(h)) {
      push(v);
      continue;
    }
    ring.clear();
    for (const auto u : m.vv_range(v)) ring.push_back(u);
    m.collapse(h);
    ++removed;
    for (const auto u : ring) {
      ++version[std::size_t(u.idx())];
      if (!queued[std::size_t(u.idx())]) push(u);
    }
  }
  m.garbage_collection();
  terrain.vertexSample.assign(m.n_vertices(), -1);
  terrain.vertexNoData.assign(m.n_vertices(), 0);
  for (const auto v : m.vertices()) {
    terrain.vertexSample[std::size_t(v.idx())] = m.property(sampleProp, v);
    terrain.vertexNoData[std::size_t(v.idx())] = m.property(noDataProp, v);
  }
  m.remove_property(sampleProp);
  m.remove_property(noDataProp);
  m.release_face_status();
  m.release_edge_status();
  m.release_vertex_status();
  return removed;
}

} // namespace splinewave::mesh
