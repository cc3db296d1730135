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

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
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

namespace {

/// readGdal(), or with \p choose only the samples nearest its lattice's points (rows read one
/// by one, so a preview reads a fraction of the raster); \p fullDims gets the raster's size.
grid::Grid readGdalSamples(const std::string& path, const grid::LatticeChoice* choose, std::vector<std::size_t>* fullDims) {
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

  errors.clear();
  auto failed = [&](CPLErr err) {
    if (err != CE_None || errors.failed())
      throw FileError(path, "reading the raster failed (truncated or corrupt?): " + errors.message("GDAL read error"));
  };
  if (fullDims) *fullDims = g.dims;
  const grid::SubLattice lattice = choose ? (*choose)(g.dims) : grid::subLattice(g.dims, std::max(nx, ny));
  if (lattice.full()) {
    g.values.resize(std::size_t(nx) * std::size_t(ny));
    failed(GDALRasterIO(band, GF_Read, 0, 0, nx, ny, g.values.data(), nx, ny, GDT_Float64, 0, 0));
  } else {
    const std::size_t lx = lattice.dims[0], ly = lattice.dims[1];
    g.values.resize(lx * ly);
    std::vector<double> row(static_cast<std::size_t>(nx));
    for (std::size_t l = 0; l < ly; ++l) {
      const int j = int(lattice.nearestSample(1, l, std::size_t(ny)));
      failed(GDALRasterIO(band, GF_Read, 0, j, nx, 1, row.data(), nx, 1, GDT_Float64, 0, 0));
      for (std::size_t i = 0; i < lx; ++i) g.values[l * lx + i] = row[lattice.nearestSample(0, i, std::size_t(nx))];
    }
    g.dims = lattice.dims;
    grid::placeOnSubLattice(g, lattice);
  }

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

} // namespace

grid::Grid readGdal(const std::string& path) { return readGdalSamples(path, nullptr, nullptr); }

grid::Grid readGdalLattice(const std::string& path, const grid::LatticeChoice& choose, std::vector<std::size_t>& fullDims) {
  return readGdalSamples(path, &choose, &fullDims);
}

namespace {

/// nx × ny of a 2-D grid (further axes of dim 1); throws FileError otherwise.
std::pair<int, int> rasterSize(const grid::Grid& g, const std::string& path, const std::string& driverName) {
  for (std::size_t a = 2; a < g.rank(); ++a)
    if (g.dims[a] != 1)
      throw FileError(path, "a " + driverName + " raster holds 2-D grids; this grid has " +
                                std::to_string(g.rank()) + " axes with dim " + std::to_string(g.dims[a]) +
                                " on axis " + std::to_string(a));
  if (g.dims[0] > 0x7fffffff || (g.rank() > 1 && g.dims[1] > 0x7fffffff))
    throw FileError(path, "raster too large for GDAL");
  return {int(g.dims[0]), g.rank() > 1 ? int(g.dims[1]) : 1};
}

/// Georeference, projection, signed-byte flag and no-data value of \p g on dataset \p h.
void describeRaster(GDALDatasetH h, const grid::Grid& g, bool writeNoData, double sentinel) {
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
  GDALSetGeoTransform(h, gt.data());
  if (!wkt.empty()) GDALSetProjection(h, wkt.c_str());
  GDALRasterBandH band = GDALGetRasterBand(h, 1);
  if (g.sourceType == ValueType::Int8) GDALSetMetadataItem(band, "PIXELTYPE", "SIGNEDBYTE", "IMAGE_STRUCTURE");
  if (writeNoData) GDALSetRasterNoDataValue(band, sentinel);
}

/// Moves the side-car files a driver wrote next to the temporary to the target's name.
void moveSideCars(const util::AtomicFile& tmp, const std::string& path) {
  // (AAIGrid writes the projection to the temporary's name with extension .prj.)
  std::error_code ec;
  const std::string aux = tmp.tempPath() + ".aux.xml";
  if (std::filesystem::exists(aux, ec)) std::rename(aux.c_str(), (path + ".aux.xml").c_str());
  const std::string prj = std::filesystem::path(tmp.tempPath()).replace_extension(".prj").string();
  if (std::filesystem::exists(prj, ec))
    std::rename(prj.c_str(), std::filesystem::path(path).replace_extension(".prj").string().c_str());
}

/// GeoTIFF (deflate) written strip by strip with GDALWriteBlock, which bypasses the block cache:
/// the writer holds one strip of encoded samples and the rows of a strip not yet complete.
class TiffWriter final : public GridWriter {
public:
  TiffWriter(const grid::Grid& g, std::vector<std::uint8_t> noData, const std::string& path)
      : m_path(path), m_noData(std::move(noData)), m_type(g.sourceType), m_count{path, g.size()}, m_tmp(path) {
    registerGdalOnce();
    checkShapeForWriting(g, path);
    std::tie(m_nx, m_ny) = rasterSize(g, path, "GTiff");
    GdalErrorCapture errors;
    GDALDriverH driver = GDALGetDriverByName("GTiff");
    if (!driver) throw FileError(path, "GDAL driver GTiff is not available");
    const bool writeNoData = std::any_of(m_noData.begin(), m_noData.end(), [](std::uint8_t f) { return f != 0; }) ||
                             g.noDataValue.has_value();
    m_sentinel = noDataSentinel(g, m_type, true);
    char** options = CSLSetNameValue(nullptr, "COMPRESS", "DEFLATE");
    if (std::uint64_t(m_nx) * std::uint64_t(m_ny) * grid::valueTypeSize(m_type) > (std::uint64_t(3) << 30))
      options = CSLSetNameValue(options, "BIGTIFF", "YES");
    if (m_type == ValueType::Int8) options = CSLSetNameValue(options, "PIXELTYPE", "SIGNEDBYTE");
    // Strips of about 32 KB: measured on the 100× DEM, deflate wrote them in 370 ms against 630 ms
    // for 256 KB strips and 510 ms for the MEM copy of before (GDAL picks 8 KB).
    const std::size_t rowBytes = std::size_t(m_nx) * grid::valueTypeSize(m_type);
    const std::size_t rows = std::clamp<std::size_t>((std::size_t(1) << 15) / rowBytes, 1, std::size_t(m_ny));
    options = CSLSetNameValue(options, "BLOCKYSIZE", std::to_string(rows).c_str());
    m_ds.reset(GDALCreate(driver, m_tmp.tempPath().c_str(), m_nx, m_ny, 1, toGdalType(m_type), options));
    CSLDestroy(options);
    if (!m_ds) throw FileError(path, "GDAL cannot create the raster: " + errors.message("unknown error"));
    describeRaster(GDALDatasetH(m_ds.get()), g, writeNoData, m_sentinel);
    GDALGetBlockSize(GDALGetRasterBand(GDALDatasetH(m_ds.get()), 1), &m_blockX, &m_blockY);
    if (m_blockX != m_nx || m_blockY < 1) throw FileError(path, "GDAL's GTiff driver did not create strips");
    if (errors.failed()) throw FileError(path, "GDAL cannot create the raster: " + errors.message("unknown error"));
  }

  void append(std::span<const double> values) override {
    const std::size_t first = m_count.done;
    m_count.add(values.size());
    const std::size_t strip = std::size_t(m_nx) * std::size_t(m_blockY);
    for (std::size_t i = 0; i < values.size();) {
      const std::size_t n = std::min(strip - m_pending.size(), values.size() - i);
      const std::size_t at = m_pending.size();
      m_pending.insert(m_pending.end(), values.begin() + std::ptrdiff_t(i), values.begin() + std::ptrdiff_t(i + n));
      if (!m_noData.empty())
        for (std::size_t t = 0; t < n; ++t)
          if (m_noData[first + i + t]) m_pending[at + t] = m_sentinel;
      i += n;
      if (m_pending.size() == strip) writeStrip();
    }
  }

  void finish() override {
    m_count.checkComplete();
    if (!m_pending.empty()) writeStrip();
    GdalErrorCapture errors;
    m_ds.reset(); // flush and close before the rename
    if (errors.failed()) throw FileError(m_path, "GDAL cannot write the raster: " + errors.message("unknown error"));
    moveSideCars(m_tmp, m_path);
    m_tmp.commit();
  }

private:
  void writeStrip() {
    const std::size_t strip = std::size_t(m_nx) * std::size_t(m_blockY);
    m_pending.resize(strip, 0.0); // the last strip's rows past the raster are not stored
    m_bytes.resize(strip * grid::valueTypeSize(m_type));
    encodeSamples(m_pending.data(), strip, m_type, false, m_bytes.data());
    GdalErrorCapture errors;
    if (GDALWriteBlock(GDALGetRasterBand(GDALDatasetH(m_ds.get()), 1), 0, m_strip, m_bytes.data()) != CE_None ||
        errors.failed())
      throw FileError(m_path, "GDAL cannot write strip " + std::to_string(m_strip) + ": " + errors.message("unknown error"));
    ++m_strip;
    m_pending.clear();
  }

  std::string m_path;
  std::vector<std::uint8_t> m_noData;
  ValueType m_type;
  SampleCounter m_count;
  util::AtomicFile m_tmp;
  DatasetPtr m_ds;
  int m_nx = 0, m_ny = 0, m_blockX = 0, m_blockY = 0, m_strip = 0;
  double m_sentinel = 0;
  std::vector<double> m_pending;
  std::vector<unsigned char> m_bytes;
};

} // namespace

std::unique_ptr<GridWriter> openTiffWriter(grid::Grid shape, const std::string& path) {
  return makeStreamingWriter<TiffWriter>(std::move(shape), path, path);
}

void writeGdal(const grid::Grid& g, const std::string& path, const std::string& driverName) {
  registerGdalOnce();
  checkGridForWriting(g, path);
  if (driverName == "GTiff") {
    TiffWriter w(g, g.noData, path);
    w.append(g.values);
    w.finish();
    return;
  }
  const auto [nx, ny] = rasterSize(g, path, driverName);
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
  describeRaster(hm, g, writeNoData, sentinel);
  if (GDALRasterIO(GDALGetRasterBand(hm, 1), GF_Write, 0, 0, nx, ny, values.data(), nx, ny, GDT_Float64, 0, 0) != CE_None)
    throw FileError(path, "GDAL cannot fill the raster: " + errors.message("unknown error"));

  util::AtomicFile tmp(path);
  DatasetPtr out(GDALCreateCopy(driver, tmp.tempPath().c_str(), hm, FALSE, nullptr, nullptr, nullptr));
  if (!out || errors.failed())
    throw FileError(path, "GDAL cannot write the raster: " + errors.message("unknown error"));
  out.reset(); // flush and close before the rename
  // Drivers that cannot store everything in the file write side-car files; move them too.
  moveSideCars(tmp, path);
  if (errors.failed()) throw FileError(path, "GDAL cannot write the raster: " + errors.message("unknown error"));
  tmp.commit();
}

} // namespace splinewave::io
