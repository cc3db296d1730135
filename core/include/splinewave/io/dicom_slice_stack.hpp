// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Ordering the slices of a DICOM series into a volume: by ImagePositionPatient projected on the
/// slice normal (row direction × column direction), never by file name or InstanceNumber, with
/// the checks that make the stack a uniform grid: no two slices at one position, no gap (a
/// missing slice), equal spacing, every slice on the normal line through the first (no gantry
/// tilt / shear).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace splinewave::io {

/// One 2-D frame of a series: the file (and frame within a multi-frame file) it comes from and
/// its ImagePositionPatient (LPS, millimetres).
struct DicomSlice {
  std::string file;
  std::size_t frame = 0;
  std::array<double, 3> position{0, 0, 0};
};

/// The slices in stacking order and the distance between neighbours along the normal.
struct SliceStack {
  std::vector<std::size_t> order; ///< indices into the input, increasing along the normal
  double spacing = 1.0;           ///< millimetres between consecutive slices (> 0)
  std::array<double, 3> normal{0, 0, 1}; ///< unit row direction × column direction
};

/// Sorts \p slices along the normal of (\p rowDirection, \p columnDirection) (unit vectors, the
/// two halves of ImageOrientationPatient). A single slice gets \p singleSliceSpacing. Throws
/// FileError(\p where, …) naming the files and positions concerned for: two slices at the same
/// position, a gap (a spacing that is a multiple ≥ 2 of the usual (median) one: slices missing), unequal
/// spacing otherwise (beyond 1 % of the median), or a slice off the normal line by more than
/// 1 % of the spacing (a tilted or sheared stack).
SliceStack stackSlices(const std::string& where, const std::vector<DicomSlice>& slices,
                       const std::array<double, 3>& rowDirection, const std::array<double, 3>& columnDirection,
                       double singleSliceSpacing);

} // namespace splinewave::io
