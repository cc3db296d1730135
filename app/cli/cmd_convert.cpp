// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave convert IN -o OUT [--type T] [--series UID]`: reads any grid (GeoTIFF and other
// GDAL rasters, NIfTI, NRRD, MetaImage, a DICOM series folder, raw + sidecar) and writes it in the
// format of OUT's extension.
#include "cli_commands.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/dicom_series.hpp"
#include "splinewave/io/grid_io.hpp"

#include <iostream>
#include <memory>
#include <string>

namespace splinewave::cli {

namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
  std::string type;
  std::string series;
  bool quiet = false;
};

void runConvert(const ConvertOptions& o) {
  grid::Grid g;
  try {
    g = io::readGrid(o.input, {o.series});
  } catch (const io::SeveralDicomSeries& e) {
    throw InvalidArgument(std::string(e.what()) + "\n(pick one with --series UID)");
  }
  if (!o.type.empty()) {
    const auto type = grid::parseValueType(o.type);
    if (!type)
      throw InvalidArgument("--type: unsupported value type \"" + o.type +
                            "\" (uint8, int8, uint16, int16, uint32, int32, float32, float64)");
    g.sourceType = *type;
  }
  io::writeGrid(g, o.output);
  if (!o.quiet) {
    std::cout << o.input << " -> " << o.output << ": ";
    for (std::size_t a = 0; a < g.rank(); ++a) std::cout << (a ? "x" : "") << g.dims[a];
    std::cout << " " << grid::valueTypeName(g.sourceType);
    if (g.hasNoData()) std::cout << ", " << g.noDataCount() << " no-data";
    std::cout << "\n";
  }
}

Registrar registerConvert([](CLI::App& app) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand("convert", "Convert a grid between GeoTIFF/GDAL, NIfTI, NRRD, MetaImage and raw+JSON (DICOM series in)");
  cmd->add_option("input", options->input, "Input grid (.tif, .asc, .hgt, .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, .raw/.json, ...) or DICOM series folder / file")
      ->required();
  cmd->add_option("-o,--output", options->output, "Output grid (.tif, .asc, .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd or .raw)")->required();
  cmd->add_option("--type", options->type, "Store as this value type instead of the input's");
  cmd->add_option("--series", options->series, "DICOM: the SeriesInstanceUID to read from a folder of several series");
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->callback([options] { runConvert(*options); });
});

} // namespace

} // namespace splinewave::cli
