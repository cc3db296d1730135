// SPDX-License-Identifier: AGPL-3.0-or-later
// Format dispatch for readGrid / writeGrid (see grid_io.hpp).
#include "splinewave/io/grid_io.hpp"

#include "path_util.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/dicom_series.hpp"
#include "splinewave/io/gdal_io.hpp"
#include "splinewave/io/grid_writer.hpp"
#include "splinewave/io/output_values.hpp"
#include "splinewave/io/metaimage_io.hpp"
#include "splinewave/io/nifti_io.hpp"
#include "splinewave/io/nrrd_io.hpp"
#include "splinewave/io/raw_io.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace splinewave::io {

namespace {

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

using detail::endsWith;

constexpr const char* kUnknownOutput =
    "unknown output format: use .tif/.tiff, .asc, .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd or .raw";

bool isNiftiName(const std::string& lower) { return endsWith(lower, ".nii") || endsWith(lower, ".nii.gz"); }
bool isRawName(const std::string& lower) { return endsWith(lower, ".raw") || endsWith(lower, ".json"); }
bool isNrrdName(const std::string& lower) { return endsWith(lower, ".nrrd") || endsWith(lower, ".nhdr"); }
bool isMetaImageName(const std::string& lower) { return endsWith(lower, ".mha") || endsWith(lower, ".mhd"); }

/// True if the file starts like an uncompressed NIfTI-1/2 header (sizeof_hdr 348 or 540).
bool looksLikeNifti(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[4];
  if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
  const std::uint32_t le = b[0] | (b[1] << 8) | (b[2] << 16) | (std::uint32_t(b[3]) << 24);
  const std::uint32_t be = b[3] | (b[2] << 8) | (b[1] << 16) | (std::uint32_t(b[0]) << 24);
  return le == 348 || be == 348 || le == 540 || be == 540;
}

/// Formats without a streaming writer: the values are collected, then writeGrid().
class CollectingWriter final : public GridWriter {
public:
  CollectingWriter(grid::Grid shape, const std::string& path) : m_grid(std::move(shape)), m_path(path), m_count{path, m_grid.size()} {
    m_grid.values.clear();
    m_grid.values.reserve(m_grid.size());
  }
  void append(std::span<const double> values) override {
    m_count.add(values.size());
    m_grid.values.insert(m_grid.values.end(), values.begin(), values.end());
  }
  void finish() override {
    m_count.checkComplete();
    writeGrid(m_grid, m_path);
  }

private:
  grid::Grid m_grid;
  std::string m_path;
  SampleCounter m_count;
};

} // namespace

detail::InputFormat detail::inputFormat(const std::string& path) {
  const std::string lower = lowerCase(path);
  if (isRawName(lower)) return InputFormat::Raw;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(path, "file not found");
  if (std::filesystem::is_directory(path, ec) || endsWith(lower, ".dcm") || looksLikeDicom(path))
    return InputFormat::Dicom;
  if (isNiftiName(lower) || looksLikeNifti(path)) return InputFormat::Nifti;
  if (isNrrdName(lower)) return InputFormat::Nrrd;
  if (isMetaImageName(lower)) return InputFormat::MetaImage;
  return InputFormat::Gdal;
}

grid::Grid readGrid(const std::string& path, const ReadOptions& options) {
  switch (detail::inputFormat(path)) {
  case detail::InputFormat::Raw: return readRaw(path);
  case detail::InputFormat::Dicom: return readDicomSeries(path, options.dicomSeries);
  case detail::InputFormat::Nifti: return readNifti(path);
  case detail::InputFormat::Nrrd: return readNrrd(path);
  case detail::InputFormat::MetaImage: return readMetaImage(path);
  case detail::InputFormat::Gdal: break;
  }
  return readGdal(path);
}

void writeGrid(const grid::Grid& g, const std::string& path) {
  const std::string lower = lowerCase(path);
  if (isNiftiName(lower)) return writeNifti(g, path);
  if (isRawName(lower)) return writeRaw(g, path);
  if (endsWith(lower, ".tif") || endsWith(lower, ".tiff")) return writeGdal(g, path, "GTiff");
  if (endsWith(lower, ".asc")) return writeGdal(g, path, "AAIGrid");
  if (isNrrdName(lower)) return writeNrrd(g, path);
  if (isMetaImageName(lower)) return writeMetaImage(g, path);
  throw FileError(path, kUnknownOutput);
}

std::unique_ptr<GridWriter> openGridWriter(grid::Grid shape, const std::string& path) {
  const std::string lower = lowerCase(path);
  if (isNiftiName(lower)) return openNiftiWriter(std::move(shape), path);
  if (isRawName(lower)) return openRawWriter(std::move(shape), path);
  if (endsWith(lower, ".tif") || endsWith(lower, ".tiff")) return openTiffWriter(std::move(shape), path);
  if (endsWith(lower, ".asc") || isNrrdName(lower) || isMetaImageName(lower)) {
    checkShapeForWriting(shape, path);
    return std::make_unique<CollectingWriter>(std::move(shape), path);
  }
  throw FileError(path, kUnknownOutput);
}

} // namespace splinewave::io
