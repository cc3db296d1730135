// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The one settings schema of Splinewave: every setting of compression, reconstruction (meshing)
/// and implicit extraction with its name, type, choices, range, default, the paper's choice and
/// help text, and one JSON form (an object per group, keys = setting names). The command line
/// makes its flags from it (`--name-with-dashes`), `.swproj` files store its JSON form, and the
/// studio's widgets are checked against it. An unknown name is an error everywhere.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/implicit/level_set_refinement.hpp"
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace splinewave::app {

/// The groups of the schema.
inline constexpr std::string_view kCompression = "compression";
inline constexpr std::string_view kReconstruction = "reconstruction";
inline constexpr std::string_view kImplicit = "implicit";

enum class SettingType { Bool, Integer, Real, Choice, RealList };

/// One setting.
struct SettingSpec {
  std::string group;            ///< kCompression, kReconstruction or kImplicit
  std::string name;             ///< snake_case key of the JSON form
  std::string label;            ///< a few words for sentences and widgets ("quantisation bits")
  SettingType type = SettingType::Real;
  nlohmann::json defaultValue;  ///< null: unset (the setting is optional)
  double min = -std::numeric_limits<double>::infinity(); ///< Integer / Real / RealList entries
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices; ///< Choice
  std::string paper;            ///< the paper's choice, where it made one (README defaults table)
  std::string help;
  /// The command-line flag without "--" when it is not the name with dashes (isovalues: "tau").
  std::string flag;
  /// The command-line flag (`--` + flag or the name with '_' → '-').
  std::string cliFlag() const;
};

/// Every setting, grouped, in display order.
const std::vector<SettingSpec>& schema();
/// The settings of \p group.
std::vector<const SettingSpec*> groupSettings(std::string_view group);
/// The setting \p name of \p group; throws InvalidSetting ("unknown setting …") otherwise.
const SettingSpec& settingSpec(std::string_view group, std::string_view name);

/// The defaults of \p group as its JSON form (every setting present; null where optional).
nlohmann::json defaults(std::string_view group);

/// \p values (an object of some settings of \p group) checked against the schema and completed
/// with defaults. Throws InvalidSetting naming the setting: an unknown name, a wrong type, a value
/// outside its range or choices.
nlohmann::json validated(std::string_view group, const nlohmann::json& values);

/// Parses the text \p text (as typed on a command line: "12", "true", "bspline", "40,60") for
/// setting \p spec. Throws InvalidSetting naming it.
nlohmann::json parseSettingText(const SettingSpec& spec, const std::string& text);

// ---- typed views of the validated groups --------------------------------------------------

/// The compressor's settings from a validated compression group (regions and constraints are
/// not settings: the caller adds them). bits = 0 means 12, or searched for psnr / bpp targets.
compress::CompressSettings compressionSettings(const nlohmann::json& compression);

enum class Tetrahedralization { Octree, TetGen };
enum class Triangulation { Auto, Adaptive, Full };
/// One-shot terrain meshing: greedy insertion (mesh/greedy_insertion.hpp) or the paper's quadtree.
enum class TerrainMethod { Greedy, Quadtree };

/// Meshing (paper §4): threshold, progression and the mesh kind's choices.
struct MeshSettings {
  std::optional<double> epsilon;     ///< data units
  std::optional<double> epsilonRel;  ///< fraction of the value range (or of the diagonal for surfaces)
  std::size_t maxTriangles = 0;      ///< a triangle (volumes: tetrahedron) budget instead of a threshold
  bool progressive = false;
  bool simplify = true;              ///< one-shot terrain: guaranteed vertex removal afterwards
  bool keepNoData = false;
  mesh::SplitTest splitTest = mesh::SplitTest::AllSamples;
  TerrainMethod mesher = TerrainMethod::Greedy; ///< one-shot terrain without constraints
  Tetrahedralization tets = Tetrahedralization::Octree;
  Triangulation triangulation = Triangulation::Auto;
  double defaultEpsilonRel = 0.005;       ///< curves, terrain, parametric surfaces
  double defaultVolumeEpsilonRel = 0.1;   ///< volumes (paper Fig. 19: ε0 = 0.1)
  /// True when a threshold or budget was given or progression asked for (the implicit commands
  /// then mesh adaptively instead of using the full lattice, unless triangulation says otherwise).
  bool adaptive() const;
};
MeshSettings meshSettings(const nlohmann::json& reconstruction);

/// Implicit extraction (paper §5).
struct ImplicitSettings {
  std::vector<double> isovalues;
  implicit::Method method = implicit::Method::BSpline;
  /// The schema's "auto": method is BSpline, except that volume isosurfaces on the full grid use
  /// BSplineCubes (the fastest measured with the B-spline's crossings, docs/benchmarks-geometry.md).
  bool automatic = false;
  /// The method of a volume isosurface on the full grid.
  implicit::Method fullGridMethod() const { return automatic ? implicit::Method::BSplineCubes : method; }
  bool interior = true; ///< regions: f > τ (else f ≤ τ)
  double surfaceTolerance = implicit::kDefaultSurfaceTolerance; ///< samples; 0: no level-set refinement
};
ImplicitSettings implicitSettings(const nlohmann::json& implicit);

} // namespace splinewave::app
