// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Coefficients that no sample sees. The transform pads each axis from N_a samples to
/// n_M + 1 (sample_transform.hpp); a basis function whose support lies entirely at or beyond the
/// last sample (support box lo ≥ N_a − 1 on some axis, where B-splines vanish) is zero at every
/// original sample site, so its coefficient changes no decoded sample. The compressor zeroes
/// these before the oracle: they then cost (almost) nothing to code, and the oracles do not
/// spend the kept count on approximating the padding.
#include "splinewave/wavelet/sample_transform.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace splinewave::compress {

/// Flags (1 = unsampled) of every Fig. 7 flat index of \p plan's layout.
std::vector<std::uint8_t> unsampledCoefficients(const wavelet::TransformPlan& plan);

/// Sets the unsampled entries of \p flat (Fig. 7 order) to zero; returns how many there are.
std::size_t zeroUnsampledCoefficients(std::vector<double>& flat, const wavelet::TransformPlan& plan);
/// The same on a Mallat pyramid of \p plan's layout (in place, no flag vector).
std::size_t zeroUnsampledCoefficients(wavelet::MallatPyramid& mallat, const wavelet::TransformPlan& plan);

} // namespace splinewave::compress
