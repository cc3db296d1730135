// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Opening a stream whose grid is larger than the screen (issue 12): its cost follows the
/// screen, not the data. The first channel is decoded from the stream's first bytes and its
/// continuous B-spline evaluated on a display lattice no finer than the viewport
/// (app/view_lattice.hpp) — that is the first picture, on the GUI thread in the time a small grid
/// takes — and every later channel is decoded by the same decoder, fed only as far as that channel
/// ends, and evaluated on the same lattice in the background (Computation), refining what is shown.
/// Isolines and isosurfaces are extracted from the B-spline on the lattice. Full-resolution grids
/// and meshes are never built to draw; `--full-resolution` (MainWindow::setFullResolution) opens
/// every stream at its samples as before.
#include "splinewave/app/view_lattice.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/project.hpp"

#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace splinewave::ui {

struct ChannelResult;
struct DrawTarget;

/// A terrain view evaluates at most max(kMinViewLatticeSide, the viewport's longer side in device
/// pixels) points along its longer axis; a grid within that opens at its samples as before.
inline constexpr std::size_t kMinViewLatticeSide = 1024;
/// A volume view evaluates at most this many voxels (about the sample MRI's 7.1 M), and at most
/// max(kMinViewVolumeSide, the viewport's longer side) per axis.
inline constexpr std::size_t kMaxViewVoxels = std::size_t(8) << 20;
inline constexpr std::size_t kMinViewVolumeSide = 256;

/// The display lattice of a grid of \p dims (a stream header's originalDims) in a viewport whose
/// longer side has \p viewportPixels device pixels: full (the samples) when the grid fits.
app::ViewLattice displayLattice(std::span<const std::size_t> dims, int viewportPixels);

/// The decoder of a viewed stream, shared by the jobs that evaluate its channels (one at a time).
class ViewDecoder {
public:
  /// \p name: the file or URL, for messages.
  ViewDecoder(std::shared_ptr<const std::vector<std::uint8_t>> stream, std::string name);
  /// Feeds the stream until \p channels channels are decoded (or it ends) and returns the decoder,
  /// locked by \p lock. Throws FileError naming the file and the byte offset of a corrupt stream.
  const stream::StreamDecoder& decodeTo(std::size_t channels, std::unique_lock<std::mutex>& lock);
  /// Bytes fed to the decoder so far (a test reads it: channel 1 needs only the stream's start).
  std::size_t bytesFed() const;
  /// The continuous function of the first \p channels channels of \p decoder (decodeTo's, whose
  /// \p lock must be held), in the grid's sample coordinates: the last one made is kept, so the
  /// channel's lattice and a zoomed-in patch synthesise its coefficients once.
  std::shared_ptr<const wavelet::BSplineField> gridField(const stream::StreamDecoder& decoder, std::size_t channels,
                                                         const std::unique_lock<std::mutex>& lock);
  const std::shared_ptr<const std::vector<std::uint8_t>>& stream() const { return m_stream; }

private:
  mutable std::mutex m_mutex;
  std::shared_ptr<const std::vector<std::uint8_t>> m_stream;
  std::string m_name;
  stream::StreamDecoder m_decoder;
  std::size_t m_fed = 0;
  std::size_t m_fieldChannels = 0;
  std::shared_ptr<const wavelet::BSplineField> m_field; ///< of m_fieldChannels channels
};

/// An opened view: the lattice, its decoder and the stream's channel count.
struct StreamView {
  app::ViewLattice lattice;
  std::vector<std::size_t> gridDims; ///< the stream's grid, which is never evaluated whole
  int channels = 0;
  std::pair<double, double> range; ///< the data's value range (the header's)
  std::size_t firstBytes = 0;      ///< stream bytes decoded for the first picture (to channel 1's end)
  std::shared_ptr<ViewDecoder> decoder;
};

/// Opens \p stream (the file or URL \p name) for viewing in a viewport of \p viewportPixels: null
/// when its grid fits the screen (then it is decoded whole as before), else the view with its first
/// channel on the lattice in \p first. Throws FileError for a corrupt stream.
std::optional<StreamView> openStreamView(std::shared_ptr<const std::vector<std::uint8_t>> stream, const std::string& name,
                                         int viewportPixels, std::shared_ptr<const grid::Grid>& first);

/// Channel count \p channels of \p view on its lattice: the grid, for a volume the isosurface /
/// interior volume of \p implicit, for terrain its isolines, and the viewport geometry for
/// \p target. Runs on a worker thread.
ChannelResult viewChannel(const StreamView& view, int channels, const ImplicitOptions& implicit, const DrawTarget& target);

/// A terrain view zoomed in evaluates finer inside the view (issue 12) when that is at least this
/// many times finer than its own lattice; nearer the samples there is nothing more to see.
inline constexpr double kDetailGain = 1.5;

/// The lattice a terrain view zoomed in on \p window (Viewport::visibleSampleWindow: a box
/// {x0, y0, x1, y1} in \p view.lattice's sample-index coordinates) evaluates: the window widened
/// by a quarter of its size on every side (a little panning stays inside), no finer than
/// max(kMinViewLatticeSide, \p viewportPixels) points along its longer axis and never finer than
/// the grid's samples (grid::windowLattice). Nullopt for volumes and curves, or when it would not
/// be kDetailGain times finer than the view's lattice.
std::optional<app::ViewLattice> detailLattice(const StreamView& view, const std::array<double, 4>& window, int viewportPixels);

/// The B-spline of the first \p channels channels of \p view on \p lattice (a detailLattice): the
/// patch a zoomed-in view draws. Runs on a worker thread (the decoder is locked while it is used).
std::shared_ptr<const grid::Grid> evaluateDetail(const StreamView& view, int channels, const app::ViewLattice& lattice);

} // namespace splinewave::ui
