// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Export ▸ Mesh of a stream viewed at screen resolution (stream_view.hpp): the mesh of every
/// sample, made on request in the background (Computation::exportFullResolution), never to draw.
/// The recipe is the command line's `splinewave mesh STREAM -o PATH` / `iso` with the project's
/// settings: terrain as the adaptive triangle mesh with the isolines of the project's isovalues
/// on it, a volume as the B-spline isosurface of its first isovalue on the full lattice.
#include "splinewave/app/geometry_output.hpp"
#include "splinewave/ui/project.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace splinewave::ui {

/// Decodes \p stream whole, meshes it for \p project and writes \p path atomically (OBJ, VTU,
/// VTP, PLY, STL by extension) unless \p cancelled was set meanwhile (then nothing is written
/// and the counts are empty). Throws splinewave::Error naming the file or what is missing.
app::GeometryCounts writeFullResolutionMesh(const std::vector<std::uint8_t>& stream, const std::string& name,
                                         const Project& project, const std::string& path,
                                         const std::atomic<bool>& cancelled);

/// Export ▸ Decompressed Grid of a viewed stream: \p stream decoded whole and written to \p path
/// (io::writeGrid, as `splinewave decompress` does) unless \p cancelled was set before the write.
/// Returns false when cancelled. Throws splinewave::Error naming the file.
bool writeFullResolutionGrid(const std::vector<std::uint8_t>& stream, const std::string& name, const std::string& path,
                              const std::atomic<bool>& cancelled);

} // namespace splinewave::ui
