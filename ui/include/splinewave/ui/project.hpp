// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's project: every setting of every panel, the constraint polylines, the local-oracle
/// regions, isovalues, camera and view toggles, and the dataset it applies to, saved as a
/// versioned JSON `.swproj` file. In memory the dataset path is absolute; on disk it is relative
/// to the project file's folder (so a project folder can move with its data).
#include "splinewave/compress/compressor.hpp"

#include <nlohmann/json.hpp>

#include <QString>

#include <array>
#include <string_view>
#include <stdexcept>
#include <vector>

namespace splinewave::ui {

/// The `.swproj` format version this build writes; files with a larger one are refused.
/// Version 2: the compression, reconstruction and implicit sections hold the settings schema's
/// names (splinewave/app/settings.hpp); version-1 files (quant_bits, epsilon0, l2,
/// marching_cubes) still open.
inline constexpr int kProjectVersion = 2;
/// The default target value of compression target \p target ("keep": 0.05, "psnr": 45 dB,
/// "l2": 0, i.e. no bound; "all": unused): what a project without target_value, or the
/// Compression panel after a change of target, uses.
double defaultTargetValue(const QString& target);
/// The JSON "format" tag of a project file.
inline constexpr const char* kProjectFormatTag = "splinewave-studio-project";

/// Compression panel (the schema's compression group; names as there).
struct CompressionOptions {
  int order = 4;               ///< B-spline order k (2 … 12)
  int levels = -1;             ///< −1: the core's default
  QString oracle = "greedy";   ///< "greedy" (L2), "magnitude" or "none"
  /// "all", "keep" (fraction), "count", "l2_error" (bound), "psnr" (dB), "bpp". The default is a quality target: a
  /// fixed kept fraction gives very different qualities on different data (keep 5 % is
  /// 24.3 dB on a masked DEM).
  QString target = "psnr";
  double targetValue = 45.0;   ///< fraction for "keep", data units for "l2", dB for "psnr"
  int quantBits = 0;           ///< 2 … 31; 0: 12, or searched for psnr / bpp targets
  bool localOracle = true;     ///< use the regions (ellipses) as local oracles
  QString coder = "context";   ///< "context", "paper" (§3.2) or "bitplane"
  bool operator==(const CompressionOptions&) const = default;
};

/// Reconstruction panel.
struct ReconstructionOptions {
  double epsilon0 = 0.01;               ///< ε0 of eq. (9), a fraction of the value range
  bool progressive = true;              ///< refine per arriving channel (else one-shot)
  QString triangulation = "adaptive";   ///< "adaptive" (quadtree) or "full" (every sample)
  QString mesher = "greedy";            ///< one-shot terrain: "greedy" (worst sample first) or "quadtree" (§4.2)
  bool simplify = true;                 ///< one-shot terrain: guaranteed vertex removal
  QString splitTest = "all";            ///< "all" or "paper"
  QString tets = "octree";              ///< "octree" or "tetgen" (interior volumes)
  bool keepNoData = false;              ///< keep triangles on no-data samples
  int maxTriangles = 0;                 ///< a budget instead of ε0; 0: none
  double epsilon = 0.0;                 ///< ε in data units instead of ε0; 0: use ε0
  bool operator==(const ReconstructionOptions&) const = default;
};

/// Implicit panel.
struct ImplicitOptions {
  std::vector<double> isovalues;  ///< data units
  QString method = "auto";        ///< the schema's "method": "auto", "bspline", "linear", "mc", "bspline-mc" (version 1: "marching_cubes")
  bool showInterior = false;      ///< colour the region f ≥ τ
  bool showExterior = false;      ///< colour the region f < τ
  /// Volumes: show the interior volume f > τ of the first isovalue (adaptive tetrahedra cut
  /// by implicit::splitVolume) as shrunken tetrahedra instead of the isosurface.
  bool interiorVolume = false;
  int clipAxis = 2;               ///< axis of the interior volume's clip plane (0 = x)
  double clipPosition = 1.0;      ///< clip plane at this fraction of the axis; 1: no clipping
  /// Volumes: the B-spline, linear and marching-cubes isosurfaces side by side (Fig. 19)
  /// instead of the one of `method` (the interior volume, when on, takes precedence).
  bool compareMethods = false;
  QString side = "interior";      ///< regions: "interior" (f > τ) or "exterior"
  double surfaceTolerance = 0.01; ///< interior volumes: the cut within this many samples of the level set
  bool operator==(const ImplicitOptions&) const = default;
};

/// Stream panel.
struct StreamOptions {
  double bandwidthKBps = 8.0;     ///< simulated bandwidth, kB/s (1 kB = 1000 bytes)
  int channels = -1;              ///< channels shown when not playing; −1: all
  bool operator==(const StreamOptions&) const = default;
};

/// A constraint polyline drawn on the terrain (sample-index coordinates, width in samples).
struct ConstraintPath {
  std::vector<std::array<double, 2>> points;
  double width = 2.0;
  bool closed = false;
  bool operator==(const ConstraintPath&) const = default;
};

/// An elliptical local-oracle region (sample-index coordinates, see oracle::Region).
struct EllipseRegion {
  std::array<double, 2> center{0, 0};
  std::array<double, 2> semiAxes{10, 10};
  double rotation = 0.0;       ///< radians, counter-clockwise from axis 0
  double falloff = 4.0;        ///< Gaussian σ beyond the boundary, samples
  double strength = 1e6;       ///< weight inside (≥ 1)
  bool operator==(const EllipseRegion&) const = default;
};

/// Camera pose (see Camera); valid = false lets the viewport fit the scene itself.
struct CameraState {
  bool valid = false;
  std::array<double, 3> focalPoint{0, 0, 0};
  std::array<double, 4> orientation{1, 0, 0, 0}; ///< quaternion w, x, y, z
  double distance = 1.0;
  bool operator==(const CameraState&) const = default;
};

/// View toggles.
struct ViewOptions {
  bool wireframe = false;
  bool showIsolines = true;
  bool showConstraints = true;
  bool showRegions = true;
  bool colorBar = true;
  bool showReconstruction = true; ///< the decompressed data (else the original samples)
  double exaggeration = 0.0;      ///< vertical exaggeration; 0: the viewport's default
  int sliceAxis = 2;              ///< volumes: the slice shown is orthogonal to this axis (0 = x)
  int sliceIndex = -1;            ///< volumes: its index along sliceAxis; −1: the middle
  bool sliceWithSurface = true;   ///< volumes: the slice drawn in 3-D with the isosurface / interior volume
  /// Colours of height fields and terrain meshes: "terrain", "bathymetry" (sea level at 0),
  /// "grey" or "viridis" (colorMapNames(); projects without it: "terrain").
  QString colorMap = "terrain";
  bool operator==(const ViewOptions&) const = default;
};

/// Everything a `.swproj` holds.
struct Project {
  QString datasetPath;            ///< absolute in memory; empty for none
  CompressionOptions compression;
  ReconstructionOptions reconstruction;
  ImplicitOptions implicit;
  StreamOptions stream;
  std::vector<ConstraintPath> constraints;
  std::vector<EllipseRegion> regions;
  CameraState camera;
  ViewOptions view;
  bool operator==(const Project&) const = default;
};

/// Why a project could not be read.
class ProjectError : public std::runtime_error {
public:
  enum class Kind { Unreadable, Corrupt, NewerVersion, MissingDataset, Unwritable };
  ProjectError(Kind kind, const QString& message)
      : std::runtime_error(message.toStdString()), m_kind(kind) {}
  Kind kind() const { return m_kind; }

private:
  Kind m_kind;
};

/// The project as JSON text; the dataset path is written relative to \p projectDir.
QByteArray projectToJson(const Project& project, const QString& projectDir);

/// Parses JSON written by projectToJson() (relative dataset paths resolved against
/// \p projectDir). Throws ProjectError: Corrupt (not JSON, wrong format tag, a field of the wrong
/// type or out of range — the message names the field), NewerVersion (version > kProjectVersion).
/// \p fileName names the source in messages.
Project projectFromJson(const QByteArray& json, const QString& projectDir, const QString& fileName);

/// Writes \p project to \p path atomically (QSaveFile: the old file stays intact until the new
/// one is complete). Throws ProjectError(Unwritable) naming the path.
void saveProject(const Project& project, const QString& path);

/// Reads \p path. Throws ProjectError: Unreadable, Corrupt, NewerVersion, or MissingDataset when
/// the dataset it names does not exist. Never modifies the file.
Project loadProject(const QString& path);

/// The schema's JSON form of the project's settings group \p group (compression, reconstruction
/// or implicit), validated.
nlohmann::json schemaSettings(const Project& project, std::string_view group);

/// \p project's polylines and ellipses with their sample-index coordinates multiplied by
/// \p factor per axis (a display lattice's step: lattice → grid samples; 1 / step back), widths,
/// semi-axes and falloffs by the mean factor of the first two axes. A viewed grid's geometry is
/// drawn on its lattice and saved, compressed and exported in the grid's samples.
Project scaledGeometry(Project project, const std::vector<double>& factor);

/// The core's compression settings for \p project (regions only if localOracle; constraint
/// values are filled in from the data by the compressor).
compress::CompressSettings compressSettings(const Project& project);

} // namespace splinewave::ui
