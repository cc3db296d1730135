// SPDX-License-Identifier: AGPL-3.0-or-later
// GDAL raster reader and writer (see gdal_io.hpp).
#include "splinewave/io/gdal_io.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/io/output_values.hpp"
#include "splinewave/io/sample_codec.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <gdal.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>

namespace splinewave::io {

using grid::ValueType;

namespace {

void registerGdalOnce() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

/// Collects GDAL's CE_Failure/CE_Fatal messages (and silences GDAL's stderr output) while alive.
class GdalErrorCapture {
public:
  GdalErrorCapture() { CPLPushErrorHandlerEx(&GdalErrorCapture::handler, this); }
  ~GdalErrorCapture() { CPLPopErrorHandler(); }
  GdalErrorCapture(const GdalErrorCapture&) = delete;
  GdalErrorCapture& operator=(const GdalErrorCapture&) = delete;

  /// All failure messages joined, or \p fallback if GDAL reported none.
  std::string message(const std::string& fallback) const { return m_messages.empty() ? fallback : m_messages; }
  bool failed() const { return !m_messages.empty(); }
  /// Forgets what was collected so far (errors of optional queries do not count).
  void clear() { m_messages.clear(); }

private:
  static void CPL_STDCALL handler(CPLErr level, CPLErrorNum, const char* msg) {
    auto* self = static_cast<GdalErrorCapture*>(CPLGetErrorHandlerUserData());
    if (!self || level < CE_Failure) return;
    if (!self->m_messages.empty()) self->m_messages += "; ";
    self->m_messages += msg ? msg : "unknown GDAL error";
  }
  std::string m_messages;
};

struct DatasetCloser {
  void operator()(void* ds) const {
    if (ds) GDALClose(GDALDatasetH(ds));
  }
};
using DatasetPtr = std::unique_ptr<void, DatasetCloser>;

std::optional<ValueType> fromGdalType(GDALDataType t, GDALRasterBandH band) {
  switch (t) {
  case GDT_Byte: {
    const char* pixelType = GDALGetMetadataItem(band, "PIXELTYPE", "IMAGE_STRUCTURE");
    if (pixelType && std::string(pixelType) == "SIGNEDBYTE") return ValueType::Int8;
    return ValueType::UInt8;
  }
  case GDT_UInt16: return ValueType::UInt16;
  case GDT_Int16: return ValueType::Int16;
  case GDT_UInt32: return ValueType::UInt32;
  case GDT_Int32: return ValueType::Int32;
  case GDT_Float32: return ValueType::Float32;
  case GDT_Float64: return ValueType::Float64;
  case GDT_Int64:
  case GDT_UInt64: return ValueType::Float64;
  default: return std::nullopt;
  }
}

GDALDataType toGdalType(ValueType t) {
  switch (t) {
  case ValueType::UInt8:
  case ValueType::Int8: return GDT_Byte; // Int8 gets PIXELTYPE=SIGNEDBYTE
  case ValueType::UInt16: return GDT_UInt16;
  case ValueType::Int16: return GDT_Int16;
  case ValueType::UInt32: return GDT_UInt32;
  case ValueType::Int32: return GDT_Int32;
  case ValueType::Float32: return GDT_Float32;
  case ValueType::Float64: return GDT_Float64;
  }
  return GDT_Float64;
}

} // namespace

grid::Grid readGdal(const std::string& path) {
  registerGdalOnce();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(path, "file not found");

  GdalErrorCapture errors;
  DatasetPtr ds(GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, nullptr, nullptr, nullptr));
  if (!ds) throw FileError(path, "not a readable raster: " + errors.message("GDAL cannot open it"));
  GDALDatasetH h = GDALDatasetH(ds.get());
  if (GDALGetRasterCount(h) < 1) throw FileError(path, "raster has no bands");
  GDALRasterBandH band = GDALGetRasterBand(h, 1);
  const int nx = GDALGetRasterXSize(h), ny = GDALGetRasterYSize(h);
  if (nx <= 0 || ny <= 0 ||
      !grid::checkedSampleCount({std::uint64_t(nx), std::uint64_t(ny)}))
    throw FileError(path, "invalid raster size " + std::to_string(nx) + "x" + std::to_string(ny));
  const auto type = fromGdalType(GDALGetRasterDataType(band), band);
  if (!type)
    throw FileError(path, std::string("unsupported band data type ") +
                              GDALGetDataTypeName(GDALGetRasterDataType(band)));

  grid::Grid g;
  g.dims = {std::size_t(nx), std::size_t(ny)};
  g.sourceType = *type;
  grid::GeoReference geo;
  double gt[6];
  if (GDALGetGeoTransform(h, gt) == CE_None) std::copy(gt, gt + 6, geo.geoTransform.begin());
  const char* wkt = GDALGetProjectionRef(h);
  geo.projectionWkt = wkt ? wkt : "";
  const auto& t = geo.geoTransform;
  g.spacing = {std::fabs(t[1]), std::fabs(t[5])};
  g.origin = {t[0] + 0.5 * t[1] + 0.5 * t[2], t[3] + 0.5 * t[4] + 0.5 * t[5]};
  g.geo = geo;

  int hasNoData = 0;
  const double noData = GDALGetRasterNoDataValue(band, &hasNoData);
  if (hasNoData) g.noDataValue = noData;

  g.values.resize(std::size_t(nx) * std::size_t(ny));
  errors.clear();
  const CPLErr err = GDALRasterIO(band, GF_Read, 0, 0, nx, ny, g.values.data(), nx, ny, GDT_Float64, 0, 0);
  if (err != CE_None || errors.failed())
    throw FileError(path, "reading the raster failed (truncated or corrupt?): " + errors.message("GDAL read error"));

  // GDAL (< 3.7) stores int8 as Byte with PIXELTYPE=SIGNEDBYTE and reads the raw bit pattern.
  if (*type == ValueType::Int8)
    for (double& v : g.values)
      if (v > 127) v -= 256;
  std::vector<std::uint8_t> mask(g.values.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    const double v = g.values[i];
    if (std::isnan(v) || (hasNoData && v == noData)) mask[i] = 1, any = true;
  }
  if (any) g.noData = std::move(mask);
  return g;
}

void writeGdal(const grid::Grid& g, const std::string& path, const std::string& driverName) {
  registerGdalOnce();
  checkGridForWriting(g, path);
  for (std::size_t a = 2; a < g.rank(); ++a)
    if (g.dims[a] != 1)
      throw FileError(path, "a " + driverName + " raster holds 2-D grids; this grid has " +
                                std::to_string(g.rank()) + " axes with dim " + std::to_string(g.dims[a]) +
                                " on axis " + std::to_string(a));
  const int nx = int(g.dims[0]);
  const int ny = g.rank() > 1 ? int(g.dims[1]) : 1;
  if (g.dims[0] > 0x7fffffff || (g.rank() > 1 && g.dims[1] > 0x7fffffff))
    throw FileError(path, "raster too large for GDAL");

  GdalErrorCapture errors;
  GDALDriverH driver = GDALGetDriverByName(driverName.c_str());
  GDALDriverH memDriver = GDALGetDriverByName("MEM");
  if (!driver || !memDriver) throw FileError(path, "GDAL driver " + driverName + " is not available");

  const ValueType type = g.sourceType;
  const bool writeNoData = g.hasNoData() || g.noDataValue.has_value();
  const double sentinel = noDataSentinel(g, type, true);
  std::vector<double> values = valuesWithSentinel(g, sentinel);
  for (double& v : values) {
    v = std::isnan(v) && isFloatType(type) ? v : storableValue(v, type);
    if (type == ValueType::Int8 && v < 0) v += 256; // the Byte band holds the bit pattern
  }

  char** memOptions = nullptr;
  if (type == ValueType::Int8) memOptions = CSLSetNameValue(memOptions, "PIXELTYPE", "SIGNEDBYTE");
  DatasetPtr mem(GDALCreate(memDriver, "", nx, ny, 1, toGdalType(type), memOptions));
  CSLDestroy(memOptions);
  if (!mem) throw FileError(path, "GDAL cannot create the raster: " + errors.message("unknown error"));
  GDALDatasetH hm = GDALDatasetH(mem.get());

  std::array<double, 6> gt;
  std::string wkt;
  if (g.geo) {
    gt = g.geo->geoTransform;
    wkt = g.geo->projectionWkt;
  } else {
    const double sx = g.spacing.size() > 0 ? g.spacing[0] : 1.0, sy = g.spacing.size() > 1 ? g.spacing[1] : 1.0;
    const double ox = g.origin.size() > 0 ? g.origin[0] : 0.0, oy = g.origin.size() > 1 ? g.origin[1] : 0.0;
    gt = {ox - 0.5 * sx, sx, 0, oy + 0.5 * sy, 0, -sy}; // north-up: row j at oy - j*sy
  }
  GDALSetGeoTransform(hm, gt.data());
  if (!wkt.empty()) GDALSetProjection(hm, wkt.c_str());
  GDALRasterBandH band = GDALGetRasterBand(hm, 1);
  if (type == ValueType::Int8) GDALSetMetadataItem(band, "PIXELTYPE", "SIGNEDBYTE", "IMAGE_STRUCTURE");
  if (writeNoData) GDALSetRasterNoDataValue(band, sentinel);
  if (GDALRasterIO(band, GF_Write, 0, 0, nx, ny, values.data(), nx, ny, GDT_Float64, 0, 0) != CE_None)
    throw FileError(path, "GDAL cannot fill the raster: " + errors.message("unknown error"));

  util::AtomicFile tmp(path);
  char** options = nullptr;
  if (driverName == "GTiff") {
    options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
    if (std::uint64_t(nx) * std::uint64_t(ny) * grid::valueTypeSize(type) > (std::uint64_t(3) << 30))
      options = CSLSetNameValue(options, "BIGTIFF", "YES");
  }
  DatasetPtr out(GDALCreateCopy(driver, tmp.tempPath().c_str(), hm, FALSE, options, nullptr, nullptr));
  CSLDestroy(options);
  if (!out || errors.failed())
    throw FileError(path, "GDAL cannot write the raster: " + errors.message("unknown error"));
  out.reset(); // flush and close before the rename
  // Drivers that cannot store everything in the file write side-car files; move them too.
  // (AAIGrid writes the projection to the temporary's name with extension .prj.)
  std::error_code ec;
  const std::string aux = tmp.tempPath() + ".aux.xml";
  if (std::filesystem::exists(aux, ec)) std::rename(aux.c_str(), (path + ".aux.xml").c_str());
  const std::string prj = std::filesystem::path(tmp.tempPath()).replace_extension(".prj").string();
  if (std::filesystem::exists(prj, ec))
    std::rename(prj.c_str(), std::filesystem::path(path).replace_extension(".prj").string().c_str());
  if (errors.failed()) throw FileError(path, "GDAL cannot write the raster: " + errors.message("unknown error"));
  tmp.commit();
}

} // namespace splinewave::io
