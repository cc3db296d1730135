// SPDX-License-Identifier: AGPL-3.0-or-later
// DICOM series → volume (DICOM PS3.3 C.7.6.2 Image Plane, C.11.1 Modality LUT, C.7.6.16
// multi-frame functional groups), files parsed and decoded by GDCM.
#include "splinewave/io/dicom_series.hpp"

#include "splinewave/io/dicom_slice_stack.hpp"
#include "splinewave/io/medical_affine.hpp"
#include "splinewave/io/sample_codec.hpp"

#include <gdcmDataSet.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmScanner.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTag.h>
#include <gdcmTrace.h>
#include <gdcmUIDs.h>
#include <gdcmTransferSyntax.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace splinewave::io {

namespace fs = std::filesystem;

namespace {

const gdcm::Tag kSeriesUid(0x0020, 0x000e), kSeriesDescription(0x0008, 0x103e), kModality(0x0008, 0x0060);
const gdcm::Tag kPosition(0x0020, 0x0032), kOrientation(0x0020, 0x0037), kPixelSpacing(0x0028, 0x0030);
const gdcm::Tag kSlope(0x0028, 0x1053), kIntercept(0x0028, 0x1052), kNumberOfFrames(0x0028, 0x0008);
const gdcm::Tag kSpacingBetweenSlices(0x0018, 0x0088), kSliceThickness(0x0018, 0x0050);
const gdcm::Tag kShared(0x5200, 0x9229), kPerFrame(0x5200, 0x9230);
const gdcm::Tag kPlanePosition(0x0020, 0x9113), kPlaneOrientation(0x0020, 0x9116);
const gdcm::Tag kPixelMeasures(0x0028, 0x9110), kValueTransformation(0x0028, 0x9145);

std::string trimmed(const char* s, std::size_t n) {
  std::string v(s, n);
  while (!v.empty() && (v.back() == ' ' || v.back() == '\0')) v.pop_back();
  while (!v.empty() && v.front() == ' ') v.erase(v.begin());
  return v;
}

std::string text(const gdcm::DataSet& ds, const gdcm::Tag& t) {
  if (!ds.FindDataElement(t)) return "";
  const gdcm::ByteValue* bv = ds.GetDataElement(t).GetByteValue();
  return bv ? trimmed(bv->GetPointer(), bv->GetLength()) : "";
}

/// A decimal-string (DS / IS) value as numbers; empty if absent. Throws for a malformed one.
std::vector<double> numbers(const std::string& file, const gdcm::DataSet& ds, const gdcm::Tag& t) {
  std::vector<double> out;
  const std::string v = text(ds, t);
  if (v.empty()) return out;
  std::stringstream in(v);
  for (std::string part; std::getline(in, part, '\\');) {
    char* end = nullptr;
    const std::string p = trimmed(part.data(), part.size());
    const double x = std::strtod(p.c_str(), &end);
    if (p.empty() || end != p.c_str() + p.size() || !std::isfinite(x)) {
      std::ostringstream tag;
      tag << t;
      throw FileError(file, "tag " + tag.str() + ": '" + v + "' is not a list of numbers");
    }
    out.push_back(x);
  }
  return out;
}

/// Item \p i of sequence \p seq in \p ds, or null.
const gdcm::DataSet* item(const gdcm::DataSet& ds, const gdcm::Tag& seq, std::size_t i) {
  if (ds.FindDataElement(seq) == false) return nullptr;
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(seq).GetValueAsSQ();
  if (!sq || sq->GetNumberOfItems() <= i) return nullptr;
  return &sq->GetItem(i + 1).GetNestedDataSet(); // GDCM items are 1-based
}

/// \p tag from the data set, else from functional group \p group of the shared, else of the
/// first per-frame functional groups.
std::vector<double> groupNumbers(const std::string& file, const gdcm::DataSet& ds, const gdcm::Tag& group,
                                 const gdcm::Tag& tag, std::size_t frame = 0) {
  std::vector<double> v = numbers(file, ds, tag);
  if (!v.empty()) return v;
  for (const gdcm::DataSet* holder : {item(ds, kPerFrame, frame), item(ds, kShared, 0)})
    if (holder)
      if (const gdcm::DataSet* g = item(*holder, group, 0)) {
        v = numbers(file, *g, tag);
        if (!v.empty()) return v;
      }
  return v;
}

std::optional<grid::ValueType> valueType(const gdcm::PixelFormat& pf) {
  switch (pf.GetScalarType()) {
  case gdcm::PixelFormat::UINT8: return grid::ValueType::UInt8;
  case gdcm::PixelFormat::INT8: return grid::ValueType::Int8;
  case gdcm::PixelFormat::UINT12:
  case gdcm::PixelFormat::UINT16: return grid::ValueType::UInt16;
  case gdcm::PixelFormat::INT12:
  case gdcm::PixelFormat::INT16: return grid::ValueType::Int16;
  case gdcm::PixelFormat::UINT32: return grid::ValueType::UInt32;
  case gdcm::PixelFormat::INT32: return grid::ValueType::Int32;
  case gdcm::PixelFormat::FLOAT32: return grid::ValueType::Float32;
  case gdcm::PixelFormat::FLOAT64: return grid::ValueType::Float64;
  default: return std::nullopt;
  }
}

struct SeriesInfo {
  std::vector<std::string> files;
  std::string modality, description;
};

std::string listing(const std::map<std::string, SeriesInfo>& series) {
  std::string s;
  for (const auto& [uid, info] : series)
    s += "\n  " + uid + " (" + (info.modality.empty() ? "?" : info.modality) +
         (info.description.empty() ? "" : ", \"" + info.description + "\"") + ", " + std::to_string(info.files.size()) +
         " file" + (info.files.size() == 1 ? "" : "s") + ")";
  return s;
}

/// One decoded file: its stored samples and geometry.
struct DecodedFile {
  std::string path;
  std::vector<char> pixels;
  grid::ValueType type = grid::ValueType::UInt16;
  std::size_t columns = 0, rows = 0, frames = 1;
  std::array<double, 6> orientation{};
  std::array<double, 2> pixelSpacing{}; ///< (row spacing, column spacing) as stored
  std::vector<std::array<double, 3>> positions; ///< one per frame
  std::vector<std::pair<double, double>> rescale; ///< (slope, intercept) per frame
  double sliceSpacing = 0; ///< SpacingBetweenSlices or SliceThickness, 0 if absent
};

/// "UID (name)" of a transfer syntax, the name from GDCM's UID table.
std::string syntaxName(const std::string& uid) {
  gdcm::UIDs table;
  const char* name = table.SetFromUID(uid.c_str()) ? table.GetName() : nullptr;
  return uid + " (" + (name && *name ? name : "not known to GDCM") + ")";
}

DecodedFile decode(const std::string& file) {
  gdcm::ImageReader reader;
  reader.SetFileName(file.c_str());
  const bool read = reader.Read();
  const gdcm::FileMetaInformation& meta = reader.GetFile().GetHeader();
  const std::string tsUid = text(meta, gdcm::Tag(0x0002, 0x0010));
  const gdcm::TransferSyntax ts = gdcm::TransferSyntax::GetTSType(tsUid.c_str());
  if (!tsUid.empty() && !ts.IsValid())
    throw FileError(file, "unsupported transfer syntax " + syntaxName(tsUid));
  if (!read) throw FileError(file, "GDCM cannot read this file as a DICOM image (transfer syntax " + syntaxName(tsUid) + ")");
  const gdcm::Image& image = reader.GetImage();
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  DecodedFile d;
  d.path = file;
  const gdcm::PixelFormat& pf = image.GetPixelFormat();
  if (pf.GetSamplesPerPixel() != 1)
    throw FileError(file, std::to_string(pf.GetSamplesPerPixel()) + " samples per pixel (colour) are not supported");
  const auto type = valueType(pf);
  if (!type) throw FileError(file, std::string("unsupported pixel type ") + pf.GetScalarTypeAsString());
  d.type = *type;
  const unsigned int* dims = image.GetDimensions();
  d.columns = dims[0], d.rows = dims[1];
  d.frames = image.GetNumberOfDimensions() > 2 ? dims[2] : 1;
  d.pixels.resize(image.GetBufferLength());
  if (d.pixels.size() != d.columns * d.rows * d.frames * grid::valueTypeSize(d.type) ||
      !image.GetBuffer(d.pixels.data()))
    throw FileError(file, "unsupported transfer syntax " + syntaxName(tsUid) + ": GDCM cannot decode its pixel data");

  const std::vector<double> iop = groupNumbers(file, ds, kPlaneOrientation, kOrientation);
  if (iop.size() != 6) throw FileError(file, "no ImageOrientationPatient (0020,0037) with 6 numbers");
  std::copy(iop.begin(), iop.end(), d.orientation.begin());
  const std::vector<double> ps = groupNumbers(file, ds, kPixelMeasures, kPixelSpacing);
  if (ps.size() != 2 || !(ps[0] > 0) || !(ps[1] > 0))
    throw FileError(file, "no PixelSpacing (0028,0030) with 2 positive numbers");
  d.pixelSpacing = {ps[0], ps[1]};
  std::vector<double> between = groupNumbers(file, ds, kPixelMeasures, kSpacingBetweenSlices);
  if (between.empty()) between = groupNumbers(file, ds, kPixelMeasures, kSliceThickness);
  d.sliceSpacing = between.empty() ? 0.0 : std::fabs(between[0]);

  const gdcm::DataSet* firstFrame = item(ds, kPerFrame, 0);
  for (std::size_t f = 0; f < d.frames; ++f) {
    std::vector<double> p;
    if (const gdcm::DataSet* frame = item(ds, kPerFrame, f))
      if (const gdcm::DataSet* plane = item(*frame, kPlanePosition, 0)) p = numbers(file, *plane, kPosition);
    if (p.empty() && (f == 0 || !firstFrame)) {
      p = numbers(file, ds, kPosition);
      if (p.size() == 3 && f > 0) { // legacy multi-frame: frames SpacingBetweenSlices apart along the normal
        if (!(d.sliceSpacing > 0))
          throw FileError(file, "multi-frame file without per-frame positions and without SpacingBetweenSlices (0018,0088)");
        const auto& o = d.orientation;
        const double n[3] = {o[1] * o[5] - o[2] * o[4], o[2] * o[3] - o[0] * o[5], o[0] * o[4] - o[1] * o[3]};
        for (int i = 0; i < 3; ++i) p[std::size_t(i)] += double(f) * d.sliceSpacing * n[i];
      }
    }
    if (p.size() != 3)
      throw FileError(file, "no ImagePositionPatient (0020,0032) for frame " + std::to_string(f + 1));
    d.positions.push_back({p[0], p[1], p[2]});
    std::vector<double> slope = groupNumbers(file, ds, kValueTransformation, kSlope, f);
    std::vector<double> intercept = groupNumbers(file, ds, kValueTransformation, kIntercept, f);
    d.rescale.emplace_back(slope.empty() || slope[0] == 0 ? 1.0 : slope[0], intercept.empty() ? 0.0 : intercept[0]);
  }
  return d;
}

bool near(double a, double b, double tol) { return std::fabs(a - b) <= tol; }

} // namespace

bool looksLikeDicom(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  in.seekg(128);
  return in.read(magic, 4) && std::memcmp(magic, "DICM", 4) == 0;
}

grid::Grid readDicomSeries(const std::string& path, const std::string& seriesUid) {
  // GDCM reports on std::cerr; every problem that matters here becomes a FileError instead.
  gdcm::Trace::SetDebug(false);
  gdcm::Trace::SetWarning(false);
  gdcm::Trace::SetError(false);
  std::error_code ec;
  const bool folder = fs::is_directory(path, ec);
  if (!folder && !fs::exists(path, ec)) throw FileError(path, "file not found");
  const fs::path dir = folder ? fs::path(path) : (fs::path(path).has_parent_path() ? fs::path(path).parent_path() : ".");
  std::vector<std::string> candidates;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file(ec)) candidates.push_back(entry.path().string());
  if (ec) throw FileError(dir.string(), "cannot list the folder: " + ec.message());
  std::sort(candidates.begin(), candidates.end());

  gdcm::Scanner scanner;
  scanner.AddTag(kSeriesUid);
  scanner.AddTag(kSeriesDescription);
  scanner.AddTag(kModality);
  scanner.Scan(candidates);
  std::map<std::string, SeriesInfo> series;
  std::string ownSeries;
  for (const std::string& f : candidates) {
    if (!scanner.IsKey(f.c_str())) continue;
    const char* uid = scanner.GetValue(f.c_str(), kSeriesUid);
    if (uid == nullptr) continue; // a DICOMDIR or other non-image object
    const std::string u = trimmed(uid, std::strlen(uid));
    SeriesInfo& info = series[u];
    info.files.push_back(f);
    if (const char* m = scanner.GetValue(f.c_str(), kModality)) info.modality = trimmed(m, std::strlen(m));
    if (const char* d = scanner.GetValue(f.c_str(), kSeriesDescription)) info.description = trimmed(d, std::strlen(d));
    if (!folder && fs::equivalent(f, path, ec)) ownSeries = u;
  }
  const std::string where = folder ? path : dir.string();
  if (!folder && ownSeries.empty()) throw FileError(path, "not a DICOM image file (no SeriesInstanceUID)");
  if (series.empty())
    throw FileError(where, "no DICOM files in this folder (" + std::to_string(candidates.size()) + " files looked at)");
  std::string chosen = !seriesUid.empty() ? seriesUid : ownSeries;
  if (chosen.empty()) {
    if (series.size() > 1) {
      std::vector<std::string> uids;
      for (const auto& s : series) uids.push_back(s.first);
      throw SeveralDicomSeries(where, std::to_string(series.size()) + " DICOM series in this folder; choose one by its SeriesInstanceUID:" + listing(series), uids);
    }
    chosen = series.begin()->first;
  }
  const auto it = series.find(chosen);
  if (it == series.end())
    throw FileError(where, "no DICOM series with SeriesInstanceUID " + chosen + " here; the folder holds:" + listing(series));

  std::vector<DecodedFile> files;
  for (const std::string& f : it->second.files) files.push_back(decode(f));
  const DecodedFile& first = files.front();
  std::vector<DicomSlice> slices;
  std::vector<std::pair<std::size_t, std::size_t>> source; // (file, frame) per slice
  for (std::size_t i = 0; i < files.size(); ++i) {
    const DecodedFile& d = files[i];
    if (d.columns != first.columns || d.rows != first.rows)
      throw FileError(d.path, std::to_string(d.columns) + " x " + std::to_string(d.rows) + " pixels, but " + first.path +
                                  " has " + std::to_string(first.columns) + " x " + std::to_string(first.rows));
    for (int k = 0; k < 6; ++k)
      if (!near(d.orientation[std::size_t(k)], first.orientation[std::size_t(k)], 1e-4))
        throw FileError(d.path, "ImageOrientationPatient differs from " + first.path + "'s: one series must share one orientation");
    for (int k = 0; k < 2; ++k)
      if (!near(d.pixelSpacing[std::size_t(k)], first.pixelSpacing[std::size_t(k)], 1e-4 * first.pixelSpacing[std::size_t(k)]))
        throw FileError(d.path, "PixelSpacing differs from " + first.path + "'s: unequal pixel spacing within the series");
    for (std::size_t f = 0; f < d.frames; ++f) {
      slices.push_back({d.path, d.frames > 1 ? f : 0, d.positions[f]});
      source.emplace_back(i, f);
    }
  }
  const std::array<double, 3> row{first.orientation[0], first.orientation[1], first.orientation[2]};
  const std::array<double, 3> col{first.orientation[3], first.orientation[4], first.orientation[5]};
  const SliceStack stack = stackSlices(where, slices, row, col, first.sliceSpacing);

  grid::Grid g;
  g.dims = {first.columns, first.rows, slices.size()};
  const std::size_t plane = first.columns * first.rows;
  g.values.resize(plane * slices.size());
  bool oneScaling = true, oneType = true;
  for (std::size_t k = 0; k < stack.order.size(); ++k) {
    const auto [fi, frame] = source[stack.order[k]];
    const DecodedFile& d = files[fi];
    const std::size_t size = grid::valueTypeSize(d.type);
    double* out = g.values.data() + k * plane;
    decodeSamples(reinterpret_cast<const unsigned char*>(d.pixels.data()) + frame * plane * size, plane, d.type,
                  !hostIsLittleEndian(), out);
    const auto [slope, intercept] = d.rescale[frame];
    if (slope != 1.0 || intercept != 0.0)
      for (std::size_t i = 0; i < plane; ++i) out[i] = out[i] * slope + intercept;
    oneScaling = oneScaling && d.rescale[frame] == first.rescale[0];
    oneType = oneType && d.type == first.type;
  }
  // LPS index → world: columns along the row direction, rows along the column direction.
  IndexToWorld lps;
  const DicomSlice& origin = slices[stack.order.front()];
  const double steps[3] = {first.pixelSpacing[1], first.pixelSpacing[0], stack.spacing};
  const std::array<double, 3> axes[3] = {row, col, stack.normal};
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 3; ++r) lps.linear[r][a] = axes[a][r] * steps[a];
  lps.offset = origin.position;
  setIndexToWorld(g, lps.flippedXY());
  grid::MedicalGeometry& m = *g.medical;
  m.description = ("DICOM " + it->second.modality + " " + it->second.description).substr(0, 79);
  const auto [slope, intercept] = first.rescale[0];
  if (oneType && oneScaling) {
    g.sourceType = first.type;
    if (slope != 1.0 || intercept != 0.0) m.sclSlope = slope, m.sclInter = intercept;
  } else {
    g.sourceType = grid::ValueType::Float32;
  }
  return g;
}

} // namespace splinewave::io
