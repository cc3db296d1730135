// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/ui/large_grid.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_preview.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <numeric>

namespace splinewave::ui {

std::shared_ptr<const grid::Grid> readForDisplay(const std::string& path, const io::ReadOptions& read,
                                                 int viewportPixels, bool fullResolution,
                                                 std::optional<LargeGridSource>& large) {
  large.reset();
  if (fullResolution) return std::make_shared<const grid::Grid>(io::readGrid(path, read));
  io::GridPreview p = io::readGridPreview(
      path, [&](const std::vector<std::size_t>& dims) { return displayLattice(dims, viewportPixels); }, read);
  if (p.reduced()) large = LargeGridSource{path, read, p.fullDims, p.lattice, viewportPixels};
  return std::make_shared<const grid::Grid>(std::move(p.grid));
}

LargeGridCompression compressLargeGrid(const LargeGridSource& source, const compress::CompressSettings& settings,
                                       const PhaseReport& phase) {
  auto say = [&](const QString& what) {
    if (phase) phase(what);
  };
  const QString name = QString::fromStdString(source.path);
  const std::size_t samples =
      std::accumulate(source.fullDims.begin(), source.fullDims.end(), std::size_t(1), std::multiplies<>());
  QElapsedTimer clock;
  clock.start();
  LargeGridCompression out;
  {
    say(QCoreApplication::translate("LargeGrid", "Reading %1 (%2 M samples)…").arg(name).arg(double(samples) / 1e6, 0, 'f', 1));
    const grid::Grid whole = io::readGrid(source.path, source.read);
    if (whole.dims != source.fullDims)
      throw FileError(source.path, "the file changed while it was open (its grid is no longer the one previewed)");
    say(QCoreApplication::translate("LargeGrid", "Compressing %1 (%2 M samples)…").arg(name).arg(double(samples) / 1e6, 0, 'f', 1));
    out.stream = std::make_shared<const std::vector<std::uint8_t>>(compress::compressGrid(whole, settings, &out.report));
  } // the samples are freed: from here on the stream is the data
  out.ms = double(clock.nsecsElapsed()) / 1e6;
  say(QCoreApplication::translate("LargeGrid", "Decoding the first channel of %1…").arg(name));
  std::optional<StreamView> view = openStreamView(out.stream, source.path, source.viewportPixels, out.first);
  if (!view) throw Error(source.path + ": the compressed grid fits the screen; open it with --full-resolution");
  out.view = std::move(*view);
  return out;
}

} // namespace splinewave::ui
