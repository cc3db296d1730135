// SPDX-License-Identifier: AGPL-3.0-or-later
// Grid metadata ↔ JSON for the .swv header.
#include "splinewave/stream/grid_metadata.hpp"

#include <nlohmann/json.hpp>

namespace splinewave::stream {

std::string metadataToJson(const grid::Grid& g) {
  nlohmann::json j = nlohmann::json::object();
  if (g.geo) j["geo"] = {{"geotransform", g.geo->geoTransform}, {"wkt", g.geo->projectionWkt}};
  if (g.medical) {
    const auto& m = *g.medical;
    j["medical"] = {{"version", m.niftiVersion}, {"qform_code", m.qformCode}, {"sform_code", m.sformCode},
                    {"quatern", {m.quaternB, m.quaternC, m.quaternD}}, {"qoffset", {m.qoffsetX, m.qoffsetY, m.qoffsetZ}},
                    {"qfac", m.qfac}, {"srow", m.srow}, {"xyzt_units", m.xyztUnits}, {"descrip", m.description}};
  }
  if (g.noDataValue) j["no_data"] = *g.noDataValue;
  if (!g.components.empty()) j["components"] = g.components;
  return j.dump();
}

bool applyMetadataJson(const std::string& text, grid::Grid& g) {
  if (text.empty()) return true;
  try {
    const auto j = nlohmann::json::parse(text);
    grid::Grid copy = g;
    if (j.contains("geo")) {
      grid::GeoReference geo;
      geo.geoTransform = j["geo"]["geotransform"].get<std::array<double, 6>>();
      geo.projectionWkt = j["geo"]["wkt"].get<std::string>();
      copy.geo = geo;
    }
    if (j.contains("medical")) {
      const auto& m = j["medical"];
      grid::MedicalGeometry med;
      med.niftiVersion = m["version"].get<int>();
      med.qformCode = m["qform_code"].get<int>();
      med.sformCode = m["sform_code"].get<int>();
      const auto q = m["quatern"].get<std::array<double, 3>>();
      med.quaternB = q[0], med.quaternC = q[1], med.quaternD = q[2];
      const auto o = m["qoffset"].get<std::array<double, 3>>();
      med.qoffsetX = o[0], med.qoffsetY = o[1], med.qoffsetZ = o[2];
      med.qfac = m["qfac"].get<double>();
      med.srow = m["srow"].get<std::array<std::array<double, 4>, 3>>();
      med.xyztUnits = m["xyzt_units"].get<int>();
      med.description = m["descrip"].get<std::string>();
      copy.medical = med;
    }
    if (j.contains("no_data")) copy.noDataValue = j["no_data"].get<double>();
    if (j.contains("components")) copy.components = j["components"].get<std::vector<std::string>>();
    g = std::move(copy);
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

} // namespace splinewave::stream
