// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The one N-D grid type: uniformly sampled float64 values of any dimension (1, 2, 3, ...),
/// x varying fastest, with spacing/origin, georeference or medical-image geometry, the source
/// value type and a no-data mask.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace splinewave::grid {

/// The sample type the data had on disk (kept so outputs can be written back in it).
enum class ValueType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };

/// Bytes per sample of \p type.
std::size_t valueTypeSize(ValueType type);
/// Lower-case name: "uint8", "int16", "float32", ... (the raw sidecar's spelling).
const char* valueTypeName(ValueType type);
/// Parses valueTypeName()'s spelling; std::nullopt for anything else.
std::optional<ValueType> parseValueType(const std::string& name);
/// \p v as it will read back after storing it as \p type: integers are rounded to nearest and
/// clamped to the type's range (NaN becomes 0), float32 is rounded to float precision.
double storableValue(double v, ValueType type);

/// GDAL-style georeference of a 2-D raster: world x = gt[0] + i*gt[1] + j*gt[2],
/// world y = gt[3] + i*gt[4] + j*gt[5] at pixel corner (i, j); projection as WKT.
struct GeoReference {
  std::array<double, 6> geoTransform{0, 1, 0, 0, 0, 1};
  std::string projectionWkt;
  /// GDAL raster metadata "AREA_OR_POINT" etc. are not kept; only geometry.
};

/// NIfTI header geometry, kept so a written volume lands where the input was.
struct MedicalGeometry {
  int niftiVersion = 1;           ///< 1 or 2
  int qformCode = 0, sformCode = 0;
  double quaternB = 0, quaternC = 0, quaternD = 0;
  double qoffsetX = 0, qoffsetY = 0, qoffsetZ = 0;
  double qfac = 1;
  std::array<std::array<double, 4>, 3> srow{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
  int xyztUnits = 0;
  /// Intensity scaling of the stored integers (physical = stored·sclSlope + sclInter; slope 0
  /// means none). Readers apply it; writers store (value − sclInter)/sclSlope with this header.
  double sclSlope = 0, sclInter = 0;
  std::string description;

  /// The qform's rotation R from the quaternion (b, c, d), a = sqrt(1 − b² − c² − d²):
  /// world = R · (pixdim_i · i, pixdim_j · j, qfac · pixdim_k · k) + qoffset.
  std::array<std::array<double, 3>, 3> qformRotation() const;
};

/// Uniformly sampled N-D data. values.size() == product(dims); index of (i0, i1, ...) is
/// i0 + dims[0]*(i1 + dims[1]*(i2 + ...)). Cells with noData[i] != 0 carry no measurement;
/// their values are meaningless (filled smoothly before any transform, see fill_no_data.hpp).
struct Grid {
  std::vector<std::size_t> dims;        ///< samples per axis, x first
  std::vector<double> values;           ///< product(dims) samples
  std::vector<std::uint8_t> noData;     ///< empty (no no-data) or product(dims) flags
  std::vector<double> spacing;          ///< per axis, world units (default 1)
  std::vector<double> origin;           ///< per axis, world position of sample 0 (default 0)
  ValueType sourceType = ValueType::Float64;
  std::optional<double> noDataValue;    ///< the source's no-data sentinel, if it had one
  std::optional<GeoReference> geo;      ///< set for GDAL rasters
  std::optional<MedicalGeometry> medical; ///< set for NIfTI volumes
  /// Optional names of what the last axis holds, e.g. {"x", "y", "z"} for a parametric surface
  /// whose dims are {nu, nv, 3}: the last axis stacks the coordinate grids. Empty otherwise.
  std::vector<std::string> components;

  /// Number of samples, product of dims (1 for an empty dims vector is not allowed: 0).
  std::size_t size() const;
  /// Number of axes.
  std::size_t rank() const { return dims.size(); }
  /// True if any sample is flagged no-data.
  bool hasNoData() const;
  /// Count of no-data samples.
  std::size_t noDataCount() const;
  /// Minimum and maximum over valid samples ({0, 0} if none is valid).
  std::pair<double, double> valueRange() const;
  /// Linear index of a multi-index (size rank()).
  std::size_t linearIndex(const std::vector<std::size_t>& index) const;

  /// A grid of \p dims filled with \p value, spacing 1, origin 0.
  static Grid filled(std::vector<std::size_t> dims, double value = 0.0);
  /// \p v as a writer of this grid stores it and a reader reads it back: storableValue() in
  /// sourceType, through the NIfTI intensity scaling when medical has one.
  double outputValue(double v) const;
};

/// Largest product of dims a grid may have (2^34 samples, 128 GiB of float64): readers and
/// decoders reject larger headers before allocating anything.
constexpr std::uint64_t kMaxSamples = std::uint64_t(1) << 34;

/// Product of \p dims, or std::nullopt on overflow or if it exceeds kMaxSamples or any dim is 0.
std::optional<std::uint64_t> checkedSampleCount(const std::vector<std::uint64_t>& dims);

} // namespace splinewave::grid
