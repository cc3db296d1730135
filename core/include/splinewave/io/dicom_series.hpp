// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// DICOM series in, through GDCM (parsing and pixel decoding, every transfer syntax GDCM
/// decodes: uncompressed, deflate, RLE, JPEG, JPEG-LS, JPEG 2000). A folder, or one file of
/// the series (its folder is scanned for the rest). Files that are not DICOM are skipped.
/// Slices are ordered by ImagePositionPatient along the slice normal (dicom_slice_stack.hpp);
/// multi-frame files (enhanced, with per-frame PlanePositionSequence, or legacy with
/// SpacingBetweenSlices) give one slice per frame. Grid::dims = (Columns, Rows, slices),
/// spacing = (PixelSpacing column, PixelSpacing row, slice distance); RescaleSlope/Intercept
/// (or the functional groups' Pixel Value Transformation) are applied, and when one slope and
/// intercept hold for the whole series they are kept as the NIfTI scaling (so a NIfTI output
/// stores the original integers). The orientation (ImageOrientationPatient, LPS) is converted
/// to the RAS index → world affine of Grid::medical (medical_affine.hpp): a NIfTI written from
/// the grid has it as its qform and sform.
#include "splinewave/error.hpp"
#include "splinewave/grid/grid.hpp"

#include <string>
#include <vector>

namespace splinewave::io {

/// A folder holds several series and none was chosen: what() lists them (UID, modality,
/// description, file count); uids() are the choices.
class SeveralDicomSeries : public FileError {
public:
  SeveralDicomSeries(const std::string& folder, const std::string& problem, std::vector<std::string> uids)
      : FileError(folder, problem), m_uids(std::move(uids)) {}
  const std::vector<std::string>& uids() const { return m_uids; }

private:
  std::vector<std::string> m_uids;
};

/// True if \p path is a file with the DICOM preamble ("DICM" at byte 128).
bool looksLikeDicom(const std::string& path);

/// Reads the series in folder \p path (or the series of file \p path) as a volume. \p seriesUid
/// (SeriesInstanceUID) picks one when the folder holds several. Throws SeveralDicomSeries when
/// several series and no \p seriesUid; FileError naming the folder or file for: no DICOM files,
/// an unknown \p seriesUid (listing the series), a transfer syntax GDCM cannot decode (its UID
/// and name), colour or unsupported pixel types, a missing ImagePositionPatient /
/// ImageOrientationPatient / PixelSpacing, slices of different size, orientation or pixel
/// spacing, and the stacking errors of stackSlices (gap, unequal spacing, duplicates, tilt).
grid::Grid readDicomSeries(const std::string& path, const std::string& seriesUid = "");

} // namespace splinewave::io
