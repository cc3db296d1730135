// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/ui/stream_view.hpp"

#include "splinewave/error.hpp"
#include "splinewave/stream/swv_format.hpp"
#include "splinewave/ui/channel_reconstruction.hpp"
#include "splinewave/ui/draw_target.hpp"
#include "splinewave/ui/implicit_reconstruction.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace splinewave::ui {

app::ViewLattice displayLattice(std::span<const std::size_t> dims, int viewportPixels) {
  const std::size_t axes = std::size_t(std::count_if(dims.begin(), dims.end(), [](std::size_t n) { return n > 1; }));
  const std::size_t screen = std::size_t(std::max(viewportPixels, 2));
  if (axes == 3) return app::viewLattice(dims, std::max(kMinViewVolumeSide, screen), kMaxViewVoxels);
  if (axes == 2) return app::viewLattice(dims, std::max(kMinViewLatticeSide, screen));
  return app::viewLattice(dims, std::max<std::size_t>(*std::max_element(dims.begin(), dims.end()), 2)); // curves: all
}

ViewDecoder::ViewDecoder(std::shared_ptr<const std::vector<std::uint8_t>> stream, std::string name)
    : m_stream(std::move(stream)), m_name(std::move(name)) {}

const stream::StreamDecoder& ViewDecoder::decodeTo(std::size_t channels, std::unique_lock<std::mutex>& lock) {
  lock = std::unique_lock(m_mutex);
  const std::vector<std::uint8_t>& bytes = *m_stream;
  // Exactly what is needed: the header (its size is in its first 10 bytes), then up to the end
  // of the channel asked for.
  while (m_fed < bytes.size() && m_decoder.status().ok &&
         !(m_decoder.headerReady() && m_decoder.channelsDecoded() >= channels)) {
    std::size_t end = 0;
    if (!m_decoder.headerReady()) {
      const std::uint32_t header = stream::peekHeaderSize(std::span(bytes).first(m_fed));
      end = header > m_fed ? header : std::max<std::size_t>(m_fed + 1, 10);
    } else if (channels <= m_decoder.header().channels.size()) {
      const stream::Section& s = m_decoder.header().channels[channels - 1];
      end = std::size_t(s.offset + s.length);
    } else {
      end = bytes.size();
    }
    end = std::clamp(end, m_fed + 1, bytes.size());
    m_decoder.feed(std::span(bytes).subspan(m_fed, end - m_fed));
    m_fed = end;
  }
  if (!m_decoder.status().ok)
    throw FileError(m_name, m_decoder.status().message + " (byte offset " + std::to_string(m_decoder.status().byteOffset) + ")");
  if (!m_decoder.headerReady() || m_decoder.channelsDecoded() < std::min<std::size_t>(channels, 1)) {
    const codec::Status st = m_decoder.finish();
    throw FileError(m_name, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");
  }
  return m_decoder;
}

std::shared_ptr<const wavelet::BSplineField> ViewDecoder::gridField(const stream::StreamDecoder& decoder, std::size_t channels,
                                                                   const std::unique_lock<std::mutex>& lock) {
  if (!lock.owns_lock() || lock.mutex() != &m_mutex) throw InvalidArgument("gridField: the decoder's lock is not held");
  if (!m_field || m_fieldChannels != channels) {
    m_field.reset(); // the old coefficients go before the new ones are made
    m_field = std::make_shared<const wavelet::BSplineField>(decoder.field(channels));
    m_fieldChannels = channels;
  }
  return m_field;
}

std::size_t ViewDecoder::bytesFed() const {
  const std::lock_guard lock(m_mutex);
  return m_fed;
}

std::optional<StreamView> openStreamView(std::shared_ptr<const std::vector<std::uint8_t>> stream, const std::string& name,
                                         int viewportPixels, std::shared_ptr<const grid::Grid>& first) {
  auto decoder = std::make_shared<ViewDecoder>(std::move(stream), name);
  std::unique_lock<std::mutex> lock;
  const stream::StreamDecoder& d = decoder->decodeTo(0, lock); // the header
  StreamView view;
  view.gridDims.assign(d.header().originalDims.begin(), d.header().originalDims.end());
  view.lattice = displayLattice(view.gridDims, viewportPixels);
  if (view.lattice.full()) return std::nullopt;
  view.channels = int(d.header().channels.size());
  view.range = {d.header().valueMin, d.header().valueMax};
  lock.unlock();
  const stream::StreamDecoder& one = decoder->decodeTo(1, lock);
  first = std::make_shared<const grid::Grid>(app::evaluateView(one, app::viewField(one, 1, view.lattice), view.lattice));
  lock.unlock();
  view.firstBytes = decoder->bytesFed();
  view.decoder = std::move(decoder);
  return view;
}

ChannelResult viewChannel(const StreamView& view, int channels, const ImplicitOptions& implicit, const DrawTarget& target) {
  std::unique_lock<std::mutex> lock;
  const stream::StreamDecoder& d = view.decoder->decodeTo(std::size_t(channels), lock);
  ChannelResult r;
  r.channels = std::clamp(channels, 1, int(d.channelsDecoded()));
  const stream::Section& s = d.header().channels[std::size_t(r.channels - 1)];
  r.bytes = s.offset + s.length;
  const std::shared_ptr<const wavelet::BSplineField> samples = view.decoder->gridField(d, std::size_t(r.channels), lock);
  auto g = std::make_shared<const grid::Grid>(app::evaluateGridField(d, *samples, view.lattice));
  // Isolines and isosurfaces take the field in lattice coordinates: a scaled copy, only for them.
  const wavelet::BSplineField field =
      implicit.isovalues.empty() ? wavelet::BSplineField() : app::viewField(d.header(), *samples, view.lattice);
  const int order = d.header().order;
  lock.unlock(); // the rest needs the lattice only
  r.psnr = std::numeric_limits<double>::quiet_NaN(); // no original samples to compare with: the stream is the data
  std::vector<std::size_t> active;
  for (std::size_t n : g->dims)
    if (n > 1) active.push_back(n);
  const ImplicitResult im = reconstructImplicit(implicit, *g, field, nullptr, wavelet::defaultLevels(active, order));
  r.isolines = im.isolines;
  r.interiorVolume = im.interiorVolume;
  r.methodTriangles = im.methodTriangles;
  r.implicitShown = true;
  r.mesh = im.isosurface;
  r.prepared = target.prepare(r.mesh, *g, {}, implicit, field);
  r.grid = std::move(g);
  return r;
}

std::optional<app::ViewLattice> detailLattice(const StreamView& view, const std::array<double, 4>& window, int viewportPixels) {
  const std::vector<std::size_t>& dims = view.gridDims;
  std::vector<std::size_t> axes; // the terrain's two axes of more than one sample
  for (std::size_t a = 0; a < dims.size(); ++a)
    if (dims[a] > 1) axes.push_back(a);
  if (axes.size() != 2) return std::nullopt;
  std::vector<double> lo(dims.size(), 0.0), hi(dims.size(), 0.0);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t a = axes[k];
    const double step = view.lattice.step[a], first = view.lattice.firstPosition(a);
    const double margin = (window[k + 2] - window[k]) / 4;
    lo[a] = first + (window[k] - margin) * step; // the shown lattice's positions in grid samples
    hi[a] = first + (window[k + 2] + margin) * step;
    if (!std::isfinite(lo[a]) || !std::isfinite(hi[a])) return std::nullopt;
  }
  const std::size_t side = std::max(kMinViewLatticeSide, std::size_t(std::max(viewportPixels, 2)));
  app::ViewLattice lattice = grid::windowLattice(dims, lo, hi, side);
  for (std::size_t a : axes)
    if (lattice.step[a] * kDetailGain > view.lattice.step[a]) return std::nullopt;
  return lattice;
}

std::shared_ptr<const grid::Grid> evaluateDetail(const StreamView& view, int channels, const app::ViewLattice& lattice) {
  std::unique_lock<std::mutex> lock;
  const stream::StreamDecoder& d = view.decoder->decodeTo(std::size_t(std::max(channels, 1)), lock);
  const std::size_t c = std::min<std::size_t>(std::size_t(std::max(channels, 1)), d.channelsDecoded());
  return std::make_shared<const grid::Grid>(app::evaluateGridField(d, *view.decoder->gridField(d, c, lock), lattice));
}

} // namespace splinewave::ui
