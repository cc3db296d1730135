// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Conversion between stored samples of a grid::ValueType (any byte order) and float64 values,
/// shared by the raw and NIfTI readers/writers.
#include "splinewave/grid/grid.hpp"

#include <cstddef>
#include <cstdint>

namespace splinewave::io {

/// True when this machine stores numbers little-endian.
bool hostIsLittleEndian();

/// Decodes \p count samples of \p type from \p bytes (count * valueTypeSize(type) bytes,
/// unaligned is fine) into \p out (count doubles). \p swapBytes reverses each sample's bytes
/// first (file byte order differs from the host's).
void decodeSamples(const unsigned char* bytes, std::size_t count, grid::ValueType type,
                   bool swapBytes, double* out);

/// Encodes \p count doubles from \p in as \p type into \p bytes (count * valueTypeSize(type)
/// bytes), converting with storableValue() first; \p swapBytes writes the non-host byte order.
void encodeSamples(const double* in, std::size_t count, grid::ValueType type, bool swapBytes,
                   unsigned char* bytes);

/// storableValue() is grid::storableValue (grid/grid.hpp), found here by argument lookup.
using grid::storableValue;

/// The smallest value of an integer \p type, or the lowest finite value of a float type
/// (used as a no-data sentinel when a grid has no-data cells but no noDataValue).
double lowestValue(grid::ValueType type);

/// True for Float32 and Float64.
bool isFloatType(grid::ValueType type);

} // namespace splinewave::io
