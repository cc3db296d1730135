// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave compress IN -o OUT.swv [...]`: the server side of Fig. 6 (paper §3.1–3.3) on a
// grid file — target (keep fraction, count, L2 error, PSNR, rate), oracle, quantisation bits,
// local regions of interest (§2.3), GeoJSON constraint polylines (§3.3) — writing the .swv
// stream atomically and reporting sizes, errors and stage timings (human or --json).
#include "cli_commands.hpp"
#include "json_report.hpp"
#include "text_fields.hpp"
#include "settings_options.hpp"

#include "splinewave/app/dataset_kind.hpp"
#include "splinewave/app/parametric_streams.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/constraint/geojson.hpp"
#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/component_bundle.hpp"
#include "splinewave/stream/stream_inspection.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace splinewave::cli {

namespace {

struct CompressOptions {
  std::string input, output;
  std::optional<double> keep, count, l2Error, psnr, bpp;
  SettingOptions compression;
  std::vector<std::string> rois;
  std::string constraints;
  bool json = false;
  bool asVolume = false;
  std::string dumpQuantized;
};

/// Comma-separated finite numbers; throws InvalidArgument naming --roi, the text and the field.
std::vector<double> parseNumbers(const std::string& field, const std::string& what, const std::string& roi) {
  std::vector<double> v;
  for (const std::string& part : split(field, ',')) {
    const std::string t = trim(part);
    char* end = nullptr;
    errno = 0;
    const double x = t.empty() ? 0.0 : std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(x))
      throw InvalidArgument("--roi \"" + roi + "\": " + what + ": \"" + t + "\" is not a finite number");
    v.push_back(x);
  }
  return v;
}

/// "cx,cy[,cz];rx,ry[,rz][;angle[;falloff[;strength]]]" in sample-index units; angle in degrees
/// (2-D: one angle; 3-D: "z,y,x" Euler angles or a single 0).
oracle::Region parseRoi(const std::string& text, std::size_t rank) {
  const std::vector<std::string> fields = split(text, ';');
  const std::string format = " (expected \"cx,cy[,cz];rx,ry[,rz];angle;falloff[;strength]\")";
  if (fields.size() < 2 || fields.size() > 5)
    throw InvalidArgument("--roi \"" + text + "\": has " + std::to_string(fields.size()) + " ';'-separated fields" + format);
  oracle::Region r;
  r.center = parseNumbers(fields[0], "centre", text);
  r.semiAxes = parseNumbers(fields[1], "radii", text);
  if (r.center.size() != 2 && r.center.size() != 3)
    throw InvalidArgument("--roi \"" + text + "\": centre needs 2 or 3 coordinates" + format);
  if (r.center.size() != rank)
    throw InvalidArgument("--roi \"" + text + "\": centre has " + std::to_string(r.center.size()) +
                          " coordinates, the grid has " + std::to_string(rank) + " axes");
  if (r.semiAxes.size() != r.center.size())
    throw InvalidArgument("--roi \"" + text + "\": " + std::to_string(r.semiAxes.size()) + " radii for a " +
                          std::to_string(r.center.size()) + "-D centre");
  for (double a : r.semiAxes)
    if (!(a > 0)) throw InvalidArgument("--roi \"" + text + "\": radii must be > 0");
  if (fields.size() > 2 && !trim(fields[2]).empty()) {
    std::vector<double> angles = parseNumbers(fields[2], "angle", text);
    if (rank == 2 && angles.size() != 1)
      throw InvalidArgument("--roi \"" + text + "\": a 2-D region takes one angle (degrees)");
    if (rank == 3 && angles.size() == 1) {
      if (angles[0] != 0.0)
        throw InvalidArgument("--roi \"" + text + "\": a 3-D region takes three Euler angles \"z,y,x\" (degrees) or 0");
      angles.clear();
    } else if (rank == 3 && angles.size() != 3) {
      throw InvalidArgument("--roi \"" + text + "\": a 3-D region takes three Euler angles \"z,y,x\" (degrees) or 0");
    }
    for (double& a : angles) a *= std::numbers::pi / 180.0;
    r.rotation = angles;
  }
  if (fields.size() > 3 && !trim(fields[3]).empty()) {
    const auto f = parseNumbers(fields[3], "falloff", text);
    if (f.size() != 1 || f[0] < 0) throw InvalidArgument("--roi \"" + text + "\": falloff must be one number ≥ 0");
    r.falloff = f[0];
  }
  if (fields.size() > 4 && !trim(fields[4]).empty()) {
    const auto s = parseNumbers(fields[4], "strength", text);
    if (s.size() != 1 || s[0] < 1) throw InvalidArgument("--roi \"" + text + "\": strength must be one number ≥ 1");
    r.strength = s[0];
  }
  return r;
}

/// The quantised Fig. 7 vector of a stream (all channels concatenated), read back by the
/// stream inspection — exactly the integers the entropy coder compressed.
/// For a component bundle, the components' vectors one after another.
std::vector<std::int32_t> quantizedVector(std::span<const std::uint8_t> bytes) {
  std::vector<std::int32_t> all;
  if (stream::isComponentBundle(bytes)) {
    std::vector<stream::BundleComponent> parts;
    if (auto st = stream::readComponentBundle(bytes, parts); !st.ok) throw Error("own bundle unreadable: " + st.message);
    for (const auto& p : parts) {
      const auto q = quantizedVector(bytes.subspan(std::size_t(p.offset), std::size_t(p.length)));
      all.insert(all.end(), q.begin(), q.end());
    }
    return all;
  }
  stream::StreamInspection in;
  std::vector<std::vector<std::int32_t>> channels;
  if (auto st = stream::inspectStream(bytes, in, &channels); !st.ok || !in.valid())
    throw Error("own stream unreadable: " + (st.ok ? in.problems.front() : st.message));
  for (const auto& c : channels) all.insert(all.end(), c.begin(), c.end());
  return all;
}

/// A parametric surface as three coordinate streams in one component bundle (the studio's
/// compression, app/parametric_streams.hpp); \p report gets the combined sizes and errors.
std::vector<std::uint8_t> compressParametric(const grid::Grid& g, const compress::CompressSettings& s,
                                             compress::CompressReport& report, nlohmann::json& streamBytes) {
  if (!s.constraints.empty())
    throw InvalidArgument("--constraints: polylines are drawn on terrain; a parametric surface takes none "
                          "(or compress it --as-volume)");
  const app::CompressedSurface c = app::compressSurfaceReported(g, s);
  const app::ParametricStreams& streams = c.streams;
  std::vector<std::uint8_t> bytes = app::bundleSurface(streams);
  report = c.report;
  report.compressedBytes = bytes.size();
  report.ratio = double(report.originalBytes) / double(bytes.size());
  report.bitsPerValue = 8.0 * double(bytes.size()) / double(std::max<std::size_t>(1, g.values.size()));
  report.timingsMs.clear();
  for (const auto& r : streams.reports)
    for (const auto& [stage, ms] : r.timingsMs) report.timingsMs[stage] += ms;
  streamBytes = nlohmann::json::object();
  for (std::size_t c = 0; c < 3; ++c) streamBytes[std::string(1, "xyz"[c])] = streams.coordinates[c]->size();
  return bytes;
}

void runCompress(const CompressOptions& o) {
  Stopwatch clock;
  std::map<std::string, double> timings;
  grid::Grid g = io::readGrid(o.input);
  timings["read"] = clock.lap();
  const bool parametric = !o.asVolume && app::classify(g) == app::DatasetKind::ParametricSurface;
  std::size_t rank = 0;
  for (auto d : g.dims) rank += d > 1 ? 1 : 0;
  if (parametric) rank = 2; // regions are in (u, v)

  // The targets are flags of their own on the command line; the schema has target + value.
  nlohmann::json targetGiven = nlohmann::json::object();
  const std::pair<const char*, const std::optional<double>*> targets[] = {
      {"keep", &o.keep}, {"count", &o.count}, {"l2_error", &o.l2Error}, {"psnr", &o.psnr}, {"bpp", &o.bpp}};
  for (const auto& [name, value] : targets)
    if (value->has_value()) targetGiven = {{"target", name}, {"target_value", **value}};
  const nlohmann::json settings = o.compression.values(targetGiven);
  compress::CompressSettings s = app::compressionSettings(settings);
  for (const auto& text : o.rois) s.regions.push_back(parseRoi(text, rank));
  if (!o.constraints.empty()) {
    s.constraints = constraint::readGeoJsonConstraints(o.constraints, g);
    timings["constraints"] = clock.lap();
  }

  compress::CompressReport report;
  nlohmann::json streamBytes;
  const std::vector<std::uint8_t> bytes =
      parametric ? compressParametric(g, s, report, streamBytes) : compress::compressGrid(std::move(g), s, &report);
  clock.lap();
  for (const auto& [stage, ms] : report.timingsMs) timings[stage == "total" ? "compress" : stage] = ms;
  writeFileAtomic(o.output, bytes);
  timings["write"] = clock.lap();
  if (!o.dumpQuantized.empty()) {
    const std::vector<std::int32_t> q = quantizedVector(bytes);
    std::vector<std::uint8_t> le(q.size() * 4);
    for (std::size_t i = 0; i < q.size(); ++i) {
      const auto u = std::uint32_t(q[i]);
      for (int b = 0; b < 4; ++b) le[4 * i + std::size_t(b)] = std::uint8_t(u >> (8 * b));
    }
    writeFileAtomic(o.dumpQuantized, le);
    timings["dump"] = clock.lap();
  }

  if (o.json) {
    nlohmann::json j;
    j["input"] = o.input;
    j["output"] = o.output;
    j["dims"] = report.dims;
    j["original_bytes"] = report.originalBytes;
    j["compressed_bytes"] = report.compressedBytes;
    j["ratio"] = jsonNumber(report.ratio);
    j["bits_per_value"] = jsonNumber(report.bitsPerValue);
    j["psnr_db"] = jsonNumber(report.psnrDb);
    j["rmse"] = jsonNumber(report.rmse);
    j["max_abs_error"] = jsonNumber(report.maxAbsError);
    j["kept_coefficients"] = report.keptCoefficients;
    j["total_coefficients"] = report.totalCoefficients;
    j["levels"] = report.levels;
    j["quant_bits"] = report.quantBits;
    j["order"] = s.order;
    j["coder"] = stream::coderName(report.coder); // the coder used ("auto" resolved)
    j["oracle"] = report.usedOracle ? settings["oracle"].get<std::string>() : "none";
    j["regions"] = s.regions.size();
    j["constraint_polylines"] = s.constraints.size();
    if (parametric) j["coordinate_streams"] = streamBytes; // a component bundle of x, y, z
    nlohmann::json channels = nlohmann::json::array();
    for (const auto& c : report.channels)
      channels.push_back({{"bytes", c.bytes}, {"coefficients", c.coefficients}, {"nonzero", c.nonzero}});
    j["channels"] = channels;
    nlohmann::json t = nlohmann::json::object();
    for (const auto& [stage, ms] : timings) t[stage] = ms;
    j["timings_ms"] = t;
    printJson(j);
    return;
  }
  std::ostringstream out;
  out << std::fixed;
  out << o.input << " -> " << o.output << ": " << dimsString(report.dims) << ", " << report.originalBytes << " -> "
      << report.compressedBytes << " bytes (1:" << std::setprecision(2) << report.ratio << ", " << std::setprecision(3)
      << report.bitsPerValue << " bits/value)\n";
  out << "  PSNR " << std::setprecision(2) << report.psnrDb << " dB, RMSE " << std::setprecision(4) << report.rmse
      << ", max |error| " << report.maxAbsError << "\n";
  out << "  kept " << report.keptCoefficients << " of " << report.totalCoefficients << " coefficients, " << report.levels
      << " levels, " << report.quantBits << " quantisation bits, " << report.channels.size() << " channels, "
      << std::setprecision(0) << timings["compress"] << " ms\n";
  if (parametric)
    out << "  parametric surface: three coordinate streams x, y, z (" << streamBytes["x"] << ", " << streamBytes["y"]
        << ", " << streamBytes["z"] << " bytes) in one component bundle\n";
  std::cout << out.str();
}

Registrar registerCompress([](CLI::App& app) {
  auto o = std::make_shared<CompressOptions>();
  CLI::App* cmd = app.add_subcommand("compress", "Compress a grid into a .swv stream (B-spline wavelets, paper §3)");
  cmd->add_option("input", o->input, "Input grid (.tif and other GDAL rasters, .nii, .nii.gz, .raw/.json)")->required();
  cmd->add_option("-o,--output", o->output, "Output .swv stream (written atomically)")->required();
  addSettingOptions(cmd, app::kCompression, {"order", "levels", "bits", "oracle", "coder"}, o->compression);
  std::vector<CLI::Option*> targets;
  targets.push_back(cmd->add_option("--keep", o->keep, "Keep this fraction of the coefficients, (0, 1]"));
  targets.push_back(cmd->add_option("--count", o->count, "Keep this many coefficients"));
  targets.push_back(cmd->add_option("--l2-error", o->l2Error, "Drop coefficients while the L2 (RMS) error stays below E (data units)"));
  targets.push_back(cmd->add_option("--psnr", o->psnr, "Smallest stream with at least this PSNR (dB) on the samples"));
  targets.push_back(cmd->add_option("--bpp", o->bpp, "Best PSNR within this many bits per value (whole stream)"));
  for (auto* a : targets)
    for (auto* b : targets)
      if (a != b) a->excludes(b);
  cmd->add_option("--roi", o->rois,
                  "Region of interest (local oracle, §2.3), repeatable: \"cx,cy[,cz];rx,ry[,rz];angle;falloff[;strength]\" "
                  "in sample-index units (x = column 0..nx-1); angle in degrees (2-D: one angle counter-clockwise "
                  "from x to y; 3-D: Euler angles \"z,y,x\" or 0); falloff = Gaussian sigma in samples; strength "
                  "default 1e6")
      ->allow_extra_args(false);
  cmd->add_option("--constraints", o->constraints,
                  "GeoJSON FeatureCollection of LineString/MultiLineString/Polygon features in the grid's world "
                  "coordinates (optional property \"width\" in world units, optional last coordinate = value), "
                  "kept losslessly (§3.3)");
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->add_flag("--as-volume", o->asVolume,
                "Compress a parametric surface (nu x nv x 3, components x, y, z) as one grid instead of three "
                "coordinate streams (paper §4.3: each coordinate a 2-D grid of its own)");
  cmd->add_option("--dump-quantized", o->dumpQuantized,
                  "Also write the quantised Fig. 7 coefficient vector (all channels) as little-endian int32");
  cmd->callback([o] { runCompress(*o); });
});

} // namespace

} // namespace splinewave::cli
