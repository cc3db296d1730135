// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's document: dataset, settings, geometry, derived results, undo stack, signals.
#include "splinewave/ui/document.hpp"

#include "splinewave/stream/stream_constraints.hpp"

#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/lattice_terrain.hpp"
#include "splinewave/ui/mesh_geometry.hpp"
#include "splinewave/ui/parametric_stream.hpp"

#include <QFileInfo>
#include <QUndoCommand>
#include <QUndoStack>

namespace splinewave::ui {

namespace {

/// Undoable replacement of the document's constraint polylines and ellipses.
class GeometryCommand : public QUndoCommand {
public:
  GeometryCommand(Document* document, const QString& text, std::vector<ConstraintPath> afterC,
                  std::vector<EllipseRegion> afterR)
      : QUndoCommand(text), m_document(document), m_beforeC(document->constraints()),
        m_beforeR(document->regions()), m_afterC(std::move(afterC)), m_afterR(std::move(afterR)) {}
  void undo() override { m_document->applyGeometry(m_beforeC, m_beforeR); }
  void redo() override { m_document->applyGeometry(m_afterC, m_afterR); }

private:
  Document* m_document;
  std::vector<ConstraintPath> m_beforeC;
  std::vector<EllipseRegion> m_beforeR;
  std::vector<ConstraintPath> m_afterC;
  std::vector<EllipseRegion> m_afterR;
};

} // namespace

Document::Document(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {}

Document::~Document() = default;

void Document::setDataset(std::shared_ptr<const grid::Grid> grid, const QString& name,
                          std::shared_ptr<const std::vector<std::uint8_t>> stream, std::optional<StreamView> view,
                          std::optional<LargeGridSource> large) {
  m_dataset = std::move(grid);
  m_streamView = std::move(view);
  m_largeGrid = std::move(large);
  m_datasetName = name;
  const QFileInfo info(name);
  m_project.datasetPath = !name.isEmpty() && info.exists() ? info.absoluteFilePath() : QString();
  m_datasetIsStream = stream != nullptr && !m_largeGrid; // a large grid's stream is made here
  m_streamConstraints.clear(); // readStreamConstraints() reads an opened stream's
  m_streamConstraintsError.clear();
  m_parametric = m_dataset && isParametricSurface(*m_dataset);
  DerivedResults fresh;
  fresh.compressions = m_results.compressions;
  fresh.stream = std::move(stream);
  if (fresh.stream) fresh.reconstruction = m_dataset; // an opened stream: its full decode (or first channel viewed)
  if (m_streamView) fresh.channels = 1;
  m_results = std::move(fresh);
  emit datasetChanged();
  emit resultsChanged();
}

QString Document::readStreamConstraints() {
  m_streamConstraints.clear();
  m_streamConstraintsError.clear();
  const auto& stream = m_results.stream;
  if (!m_datasetIsStream || !stream) return {};
  std::vector<constraint::Polyline> polylines;
  if (const codec::Status st = stream::readStreamConstraints(*stream, polylines); !st.ok)
    m_streamConstraintsError =
        tr("%1: %2 (byte offset %3)").arg(m_datasetName, QString::fromStdString(st.message)).arg(st.byteOffset);
  const app::ViewLattice* lattice = m_streamView ? &m_streamView->lattice : nullptr;
  const auto toShown = [lattice](double x, std::size_t axis) { // grid samples → the shown lattice's
    return lattice ? lattice->latticePosition(axis, x) : x;
  };
  for (const constraint::Polyline& p : polylines) {
    if (p.rank != 2) continue; // terrain polylines: the viewport draws them on height fields
    ConstraintPath c;
    for (std::size_t v = 0; v < p.vertexCount(); ++v) c.points.push_back({toShown(p.coords[2 * v], 0), toShown(p.coords[2 * v + 1], 1)});
    c.width = lattice ? p.width * 2 / (lattice->step[0] + lattice->step[1]) : p.width;
    c.closed = p.closed;
    m_streamConstraints.push_back(std::move(c));
  }
  emit viewChanged(); // the viewport draws them
  return m_streamConstraintsError;
}

const app::ViewLattice* Document::displayLattice() const {
  if (m_largeGrid) return &m_largeGrid->lattice;
  if (m_streamView) return &m_streamView->lattice;
  return nullptr;
}

Project Document::projectInGridSamples() const {
  const app::ViewLattice* lattice = displayLattice();
  return lattice ? scaledGeometry(m_project, lattice->step) : m_project;
}

void Document::setProject(const Project& project) {
  const Project before = m_project;
  m_project = project;
  m_project.datasetPath = before.datasetPath;
  if (before.compression != m_project.compression || before.reconstruction != m_project.reconstruction ||
      before.implicit != m_project.implicit || before.stream != m_project.stream)
    emit settingsChanged();
  const bool constraints = before.constraints != m_project.constraints, regions = before.regions != m_project.regions;
  if (constraints || regions) emit geometryChanged(constraints, regions);
  if (before.view != m_project.view) emit viewChanged();
}

void Document::setSettings(const CompressionOptions& compression, const ReconstructionOptions& reconstruction,
                           const ImplicitOptions& implicit, const StreamOptions& stream) {
  if (compression == m_project.compression && reconstruction == m_project.reconstruction &&
      implicit == m_project.implicit && stream == m_project.stream)
    return;
  m_project.compression = compression;
  m_project.reconstruction = reconstruction;
  m_project.implicit = implicit;
  m_project.stream = stream;
  emit settingsChanged();
}

void Document::setView(const ViewOptions& view) {
  if (view == m_project.view) return;
  m_project.view = view;
  emit viewChanged();
}

void Document::setCamera(const CameraState& camera) { m_project.camera = camera; }

void Document::setDatasetPath(const QString& path) { m_project.datasetPath = path; }

void Document::editGeometry(const QString& text, std::vector<ConstraintPath> constraints,
                            std::vector<EllipseRegion> regions) {
  if (constraints == m_project.constraints && regions == m_project.regions) return;
  m_undo->push(new GeometryCommand(this, text, std::move(constraints), std::move(regions)));
}

void Document::applyGeometry(const std::vector<ConstraintPath>& constraints, const std::vector<EllipseRegion>& regions) {
  const bool constraintsChanged = constraints != m_project.constraints, regionsChanged = regions != m_project.regions;
  if (!constraintsChanged && !regionsChanged) return;
  m_project.constraints = constraints;
  m_project.regions = regions;
  emit geometryChanged(constraintsChanged, regionsChanged);
}

void Document::setResults(DerivedResults results) {
  m_results = std::move(results);
  emit resultsChanged();
}

bool Document::showingReconstruction() const { return m_project.view.showReconstruction && m_results.reconstruction; }

std::shared_ptr<const grid::Grid> Document::shownGrid() const {
  return showingReconstruction() ? m_results.reconstruction : m_dataset;
}

std::shared_ptr<const mesh::TriMesh> Document::shownMesh() const {
  // A parametric surface is always drawn as a mesh: its own before the first compression.
  return showingReconstruction() || m_parametric ? m_results.mesh : nullptr;
}

std::shared_ptr<const LatticeTerrain> Document::shownTerrain() const {
  return showingReconstruction() ? m_results.terrain : nullptr;
}

std::shared_ptr<const mesh::TriMesh> DerivedResults::triangleMesh() const {
  if (mesh) return mesh;
  return terrain ? terrain->mesh() : nullptr;
}

std::shared_ptr<const PreparedSurface> Document::shownSurface() const {
  return showingReconstruction() ? m_results.surface : nullptr;
}

const std::vector<mesh::Polyline3>& Document::shownIsolines() const {
  static const std::vector<mesh::Polyline3> none;
  return showingReconstruction() ? m_results.isolines : none;
}

void Document::setModified(bool modified) {
  if (modified == m_modified) return;
  m_modified = modified;
  emit modifiedChanged(modified);
}

} // namespace splinewave::ui
