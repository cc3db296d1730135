// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's document (issue 10): one object that holds the dataset, the project's settings,
/// the constraint polylines, the local-oracle ellipses, the isovalues, the camera and the results
/// derived from them, owns the QUndoStack and signals every change. Views (the Viewport, the
/// panels) observe it; the MainWindow only wires; the tools (tool.hpp) turn mouse events into
/// undo commands on it. Nothing of this state is copied into a view.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/curve_insertion.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/ui/large_grid.hpp"
#include "splinewave/ui/stream_view.hpp"

#include <QObject>
#include <QString>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

class QUndoStack;

namespace splinewave::app {
struct ParametricStreams;
}

namespace splinewave::ui {

struct PreparedSurface;
class LatticeTerrain; // lattice_terrain.hpp
using app::ParametricStreams; // splinewave/app/parametric_streams.hpp

/// What the studio derived from the dataset and the settings: the compressed stream and its
/// report, and the reconstruction shown (from the first `channels` channels) with its meshes and
/// contours. Immutable once made (shared between threads as shared_ptr<const>).
struct DerivedResults {
  /// The compressed stream the player plays (null before the first compression; for an opened
  /// .swv, its bytes). For a parametric surface, the x coordinate stream.
  std::shared_ptr<const std::vector<std::uint8_t>> stream;
  compress::CompressReport report;            ///< of the last compression
  std::shared_ptr<const ParametricStreams> parametricStreams; ///< parametric surfaces: x, y, z streams
  int compressions = 0;                       ///< completed compressions (each applied once)

  int channels = 0;                           ///< channels of the reconstruction shown
  double psnr = 0;                            ///< its PSNR against the dataset, dB
  std::shared_ptr<const grid::Grid> reconstruction;
  /// Its adaptive terrain mesh (2-D; null for "every sample"), isosurface (3-D), the interior
  /// volume's shrunken tetrahedra, or the parametric surface's mesh.
  std::shared_ptr<const mesh::TriMesh> mesh;
  /// A progressive terrain step shown from its lattice triangles (issue 14 item 2): then mesh
  /// is null and triangleMesh() builds it on demand (an export, a panel).
  std::shared_ptr<const LatticeTerrain> terrain;
  std::shared_ptr<const PreparedSurface> surface; ///< mesh's (or terrain's) viewport geometry, made off the GUI thread
  /// mesh, or terrain's mesh (built on the first call, on the calling thread), or null.
  std::shared_ptr<const mesh::TriMesh> triangleMesh() const;
  std::shared_ptr<const mesh::CurveInsertion> curve; ///< curves: the adaptive segments
  std::vector<mesh::Polyline3> isolines;
  std::shared_ptr<const mesh::TetMesh> interiorVolume; ///< 3-D, Implicit panel "interior volume"
  std::optional<std::array<std::size_t, 3>> methodTriangles; ///< 3-D, "compare methods"
};

/// The studio's document.
class Document : public QObject {
  Q_OBJECT

public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  // ---- dataset ---------------------------------------------------------------------------
  /// The dataset (original samples, or the full decode of an opened stream); null if none.
  const std::shared_ptr<const grid::Grid>& dataset() const { return m_dataset; }
  /// Path (or display name) of the dataset; empty if none.
  const QString& datasetName() const { return m_datasetName; }
  /// True if the dataset was opened from a .swv stream (results().stream holds its bytes).
  bool datasetIsStream() const { return m_datasetIsStream; }
  /// A stream larger than the screen opened for viewing (stream_view.hpp): then dataset() is its
  /// first channel on the display lattice and every result is on that lattice. Unset otherwise.
  const std::optional<StreamView>& streamView() const { return m_streamView; }
  /// The constraint polylines an opened .swv stream carries (compressed losslessly with it, paper
  /// §3.3), in the shown grid's sample coordinates (a viewed stream's lattice), read from its bytes
  /// by readStreamConstraints(); drawn read-only over it. Empty for grids and their compressions (those
  /// polylines are the project's). A damaged section leaves it empty, with streamConstraintsError().
  const std::vector<ConstraintPath>& streamConstraints() const { return m_streamConstraints; }
  /// Why the opened stream's polylines could not be read (names the file, field and byte offset), or empty.
  const QString& streamConstraintsError() const { return m_streamConstraintsError; }
  /// Reads streamConstraints() from the opened stream's bytes (results().stream; setDataset
  /// clears them: a stream still arriving has not got its constraints section yet) and emits
  /// viewChanged. Returns streamConstraintsError().
  QString readStreamConstraints();
  /// A grid file larger than the screen (large_grid.hpp): dataset() is its preview on the display
  /// lattice until its compression is done, then its stream's view (streamView()). Unset otherwise.
  const std::optional<LargeGridSource>& largeGrid() const { return m_largeGrid; }
  /// The display lattice the dataset is on (a viewed stream's or a large grid's), null otherwise.
  const app::ViewLattice* displayLattice() const;
  /// project() with its polylines and ellipses, drawn on displayLattice(), in the grid's own
  /// sample coordinates (what is saved, compressed and exported; project() itself otherwise).
  Project projectInGridSamples() const;
  /// True if the dataset is a parametric surface (dims {nu, nv, 3}).
  bool isParametric() const { return m_parametric; }
  /// Makes \p grid the dataset, shown as \p name; \p stream, if not null, is the .swv it was
  /// decoded from (then it is also the results' stream and reconstruction). Clears the derived
  /// results; sets the project's dataset path (absolute if \p name is an existing file).
  /// Emits datasetChanged() then resultsChanged().
  /// \p view: the stream opened for viewing (\p grid is then its first channel on the lattice).
  /// \p large: \p grid is a large grid file's preview (without \p stream) or its stream's view.
  void setDataset(std::shared_ptr<const grid::Grid> grid, const QString& name,
                  std::shared_ptr<const std::vector<std::uint8_t>> stream = nullptr,
                  std::optional<StreamView> view = std::nullopt, std::optional<LargeGridSource> large = std::nullopt);

  /// Replaces the dataset by a more complete decode of the same stream (a network stream whose
  /// last byte arrived) without clearing the results; emits nothing (the views show results).
  void setReferenceDataset(std::shared_ptr<const grid::Grid> grid) { m_dataset = std::move(grid); }

  // ---- settings --------------------------------------------------------------------------
  /// The project: every setting, the polylines, ellipses, isovalues, camera and view.
  const Project& project() const { return m_project; }
  const std::vector<ConstraintPath>& constraints() const { return m_project.constraints; }
  const std::vector<EllipseRegion>& regions() const { return m_project.regions; }
  const ViewOptions& view() const { return m_project.view; }
  /// Replaces the whole project but the dataset path (a loaded project, setProject()). Emits
  /// settingsChanged(), geometryChanged() and viewChanged() for what differs.
  void setProject(const Project& project);
  /// Replaces the settings the panels edit (compression, reconstruction, implicit, stream and
  /// the panels' view fields). Emits settingsChanged() / viewChanged() if they differ.
  void setSettings(const CompressionOptions& compression, const ReconstructionOptions& reconstruction,
                   const ImplicitOptions& implicit, const StreamOptions& stream);
  /// Replaces the view options (menus, slice panel). Emits viewChanged() if they differ.
  void setView(const ViewOptions& view);
  /// The camera pose saved with the project (the viewport's, recorded on save).
  void setCamera(const CameraState& camera);
  /// Sets the dataset path the project names (absolute; empty for none).
  void setDatasetPath(const QString& path);

  // ---- geometry (undoable) ---------------------------------------------------------------
  /// Pushes an undo command named \p text that replaces the polylines and ellipses (its redo
  /// applies them at once). Nothing is pushed if both equal the current ones.
  void editGeometry(const QString& text, std::vector<ConstraintPath> constraints, std::vector<EllipseRegion> regions);
  /// Replaces polylines and ellipses without an undo command (the commands call this). Emits
  /// geometryChanged() if they differ.
  void applyGeometry(const std::vector<ConstraintPath>& constraints, const std::vector<EllipseRegion>& regions);
  /// The undo stack of the geometry edits.
  QUndoStack* undoStack() const { return m_undo; }

  // ---- derived results -------------------------------------------------------------------
  const DerivedResults& results() const { return m_results; }
  /// Replaces the derived results. Emits resultsChanged().
  void setResults(DerivedResults results);

  // ---- what a view shows -----------------------------------------------------------------
  /// The grid shown: the reconstruction if there is one and the view asks for it, else the
  /// dataset (null if none).
  std::shared_ptr<const grid::Grid> shownGrid() const;
  /// The mesh drawn over shownGrid() (null: the grid's own surface or slice).
  std::shared_ptr<const mesh::TriMesh> shownMesh() const;
  /// The progressive terrain step shown from its lattice triangles (results().terrain), or null.
  std::shared_ptr<const LatticeTerrain> shownTerrain() const;
  /// Its prepared viewport geometry (null: the view builds it).
  std::shared_ptr<const PreparedSurface> shownSurface() const;
  /// The isolines drawn (those of the reconstruction shown; none over the original).
  const std::vector<mesh::Polyline3>& shownIsolines() const;
  /// True while the reconstruction (not the original samples) is shown.
  bool showingReconstruction() const;

  // ---- modified --------------------------------------------------------------------------
  /// True if something changed since the last save or load.
  bool isModified() const { return m_modified; }
  /// Sets the flag; emits modifiedChanged() when it changes.
  void setModified(bool modified);

signals:
  /// The dataset was replaced.
  void datasetChanged();
  /// A compression, reconstruction, implicit or stream setting changed.
  void settingsChanged();
  /// The polylines (\p constraints) or ellipses (\p regions) changed (edit, undo, redo, project).
  void geometryChanged(bool constraints, bool regions);
  /// A view option changed (overlays, colour map, slice, …).
  void viewChanged();
  /// The derived results were replaced.
  void resultsChanged();
  /// isModified() changed.
  void modifiedChanged(bool modified);

private:
  std::shared_ptr<const grid::Grid> m_dataset;
  QString m_datasetName;
  bool m_datasetIsStream = false;
  std::vector<ConstraintPath> m_streamConstraints;
  QString m_streamConstraintsError;
  std::optional<StreamView> m_streamView;
  std::optional<LargeGridSource> m_largeGrid;
  bool m_parametric = false;
  Project m_project;
  DerivedResults m_results;
  QUndoStack* m_undo = nullptr;
  bool m_modified = false;
};

} // namespace splinewave::ui
