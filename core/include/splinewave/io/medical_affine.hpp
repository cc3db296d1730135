// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The voxel-index → patient (RAS, millimetres) affine of a volume, as NIfTI's qform/sform hold
/// it, shared by the readers and writers of NRRD, MetaImage and DICOM so that orientation passes
/// through every conversion. DICOM and MetaImage (ITK's convention) use LPS coordinates: their
/// x and y are the negated RAS x and y (lpsToRas / rasToLps).
#include "splinewave/grid/grid.hpp"

#include <array>

namespace splinewave::io {

/// world = linear · (i, j, k) + offset; column a of `linear` is the world step along axis a.
struct IndexToWorld {
  std::array<std::array<double, 3>, 3> linear{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> offset{0, 0, 0};

  /// Column \p a (the step vector of axis a).
  std::array<double, 3> column(int a) const { return {linear[0][a], linear[1][a], linear[2][a]}; }
  /// The same affine with world x and y negated (LPS ↔ RAS; its own inverse).
  IndexToWorld flippedXY() const;
};

/// The RAS affine of \p g's first three axes: the sform when g.medical has sformCode > 0, else
/// the qform (quaternion, qfac, pixdim = g.spacing, qoffset) when qformCode > 0, else
/// diag(g.spacing) + g.origin. Missing axes (rank < 3) get a unit step and offset 0.
IndexToWorld indexToWorld(const grid::Grid& g);

/// Sets \p g's geometry from the RAS affine \p a (rank ≥ 3): g.spacing[0..2] = column lengths,
/// g.origin[0..2] = a.offset, g.medical = sform (code \p code) = a, qform (code \p code) = a's
/// rotation made orthonormal (a sheared affine keeps its shear in the sform only), qfac = sign
/// of det, units millimetres. Keeps g.medical's scaling and description if already set.
void setIndexToWorld(grid::Grid& g, const IndexToWorld& a, int code = 1);

} // namespace splinewave::io
