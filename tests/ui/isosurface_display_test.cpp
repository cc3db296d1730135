// SPDX-License-Identifier: AGPL-3.0-or-later
// Display surfaces of large isosurfaces (isosurface_display.hpp): within the budget the true
// surface is drawn; above it, the B-spline field contoured on a strided lattice, within the
// budget and on the level set; when nothing coarser fits, the true surface again.
#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/indexed_surface.hpp"
#include "splinewave/ui/isosurface_display.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <QtTest>

#include <cmath>

using namespace splinewave;

class IsosurfaceDisplayTest : public QObject {
  Q_OBJECT

  std::vector<std::size_t> m_dims{48, 44, 40};
  wavelet::BSplineField m_field;
  std::shared_ptr<const mesh::TriMesh> m_true;
  const double m_tau = 0.5;

private slots:
  void initTestCase() {
    // Two overlapping Gaussian blobs in [0, 1]: a smooth surface with some curvature.
    grid::NdArray s(m_dims);
    for (std::size_t k = 0, i = 0; k < m_dims[2]; ++k)
      for (std::size_t y = 0; y < m_dims[1]; ++y)
        for (std::size_t x = 0; x < m_dims[0]; ++x, ++i) {
          const double a = std::pow(double(x) - 18.0, 2) + std::pow(double(y) - 20.0, 2) + std::pow(double(k) - 19.0, 2);
          const double b = std::pow(double(x) - 30.0, 2) + std::pow(double(y) - 24.0, 2) + std::pow(double(k) - 21.0, 2);
          s.data[i] = std::exp(-a / 120.0) + 0.8 * std::exp(-b / 60.0);
        }
    const wavelet::TransformPlan plan = wavelet::planTransform(m_dims, 4);
    m_field = wavelet::fieldAtLevel(wavelet::forwardTransform(s, plan), plan, plan.layout.levels);
    const implicit::IndexedSurface surface =
        implicit::gridIsosurface(implicit::latticeValues(m_field, m_dims), &m_field, m_tau, implicit::Method::BSpline);
    m_true = std::make_shared<const mesh::TriMesh>(implicit::toTriMesh(surface, m_tau));
    QVERIFY(m_true->n_faces() > 2000);
  }

  void withinTheBudgetTheTrueSurfaceIsDrawn() {
    ui::DisplayDetail detail;
    detail.isosurfaceBudget = m_true->n_faces();
    std::size_t stride = 0;
    const ui::DisplayMesh d = ui::isosurfaceDisplayMesh(m_true, m_field, m_dims, m_tau, detail, &stride);
    QCOMPARE(d.mesh.get(), m_true.get());
    QVERIFY(!d.simplified);
    QCOMPARE(stride, std::size_t(1));
  }

  void aboveTheBudgetACoarserSurfaceOnTheLevelSet() {
    ui::DisplayDetail detail;
    detail.isosurfaceBudget = m_true->n_faces() / 6;
    std::size_t stride = 0;
    const ui::DisplayMesh d = ui::isosurfaceDisplayMesh(m_true, m_field, m_dims, m_tau, detail, &stride);
    QVERIFY(d.simplified);
    QVERIFY(d.mesh && d.mesh.get() != m_true.get());
    QVERIFY2(d.mesh->n_faces() > 0 && d.mesh->n_faces() <= detail.isosurfaceBudget,
             qPrintable(QString("%1 faces for a budget of %2").arg(d.mesh->n_faces()).arg(detail.isosurfaceBudget)));
    QVERIFY(stride >= 2);
    // Every vertex lies in the grid and within half a coarse cell (s / 2 sample units) of the
    // B-spline's level set (linear contouring on a lattice of spacing s), and the display
    // surface covers the true surface's extent to within a coarse cell.
    double worst = 0;
    OpenMesh::Vec3d lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300), tlo = lo, thi = hi;
    for (auto v : d.mesh->vertices()) {
      const auto p = d.mesh->point(v);
      for (int a = 0; a < 3; ++a) {
        QVERIFY(p[a] >= -1e-9 && p[a] <= double(m_dims[std::size_t(a)] - 1) + 1e-9);
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
      // Distance to the level set, to first order: |f − τ| / |∇f| (central differences).
      auto f = [&](double x, double y, double z) {
        const double u[3] = {x, y, z};
        return m_field.value(std::span<const double>(u, 3));
      };
      const double h = 0.25;
      const double gx = (f(p[0] + h, p[1], p[2]) - f(p[0] - h, p[1], p[2])) / (2 * h);
      const double gy = (f(p[0], p[1] + h, p[2]) - f(p[0], p[1] - h, p[2])) / (2 * h);
      const double gz = (f(p[0], p[1], p[2] + h) - f(p[0], p[1], p[2] - h)) / (2 * h);
      const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
      worst = std::max(worst, std::abs(f(p[0], p[1], p[2]) - m_tau) / std::max(g, 1e-12));
    }
    for (auto v : m_true->vertices())
      for (int a = 0; a < 3; ++a) {
        tlo[a] = std::min(tlo[a], m_true->point(v)[a]);
        thi[a] = std::max(thi[a], m_true->point(v)[a]);
      }
    QVERIFY2(worst < 0.5 * double(stride),
             qPrintable(QString("a vertex is %1 sample units off the level set (stride %2)").arg(worst).arg(stride)));
    for (int a = 0; a < 3; ++a) {
      QVERIFY(std::abs(lo[a] - tlo[a]) <= double(stride));
      QVERIFY(std::abs(hi[a] - thi[a]) <= double(stride));
    }
    qInfo("true surface %zu triangles, display surface %zu at stride %zu, farthest vertex %.3f sample units from the level set",
          std::size_t(m_true->n_faces()), std::size_t(d.mesh->n_faces()), stride, worst);
  }

  void withoutABudgetTheTrueSurfaceIsDrawn() {
    // The default (hardware rendering, screenshots): no isosurface budget.
    const ui::DisplayMesh d = ui::isosurfaceDisplayMesh(m_true, m_field, m_dims, m_tau, ui::DisplayDetail{});
    QCOMPARE(d.mesh.get(), m_true.get());
    QVERIFY(!d.simplified);
  }

  void nothingCoarserFitsGivesTheTrueSurface() {
    ui::DisplayDetail detail;
    detail.isosurfaceBudget = 1;
    const ui::DisplayMesh d = ui::isosurfaceDisplayMesh(m_true, m_field, m_dims, m_tau, detail);
    QCOMPARE(d.mesh.get(), m_true.get());
    QVERIFY(!d.simplified);
  }
};

QTEST_MAIN(IsosurfaceDisplayTest)
#include "isosurface_display_test.moc"
