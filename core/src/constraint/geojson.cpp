// SPDX-License-Identifier: AGPL-3.0-or-later
// GeoJSON (RFC 7946) LineString / MultiLineString / Polygon / MultiPolygon features → the
// constraint polylines of paper §3.3 in sample-index coordinates.
#include "splinewave/constraint/geojson.hpp"

#include "splinewave/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace splinewave::constraint {

namespace {

using nlohmann::json;

/// World → sample-index mapping of a grid's active axes.
struct WorldToIndex {
  std::vector<std::size_t> axes; ///< active axes of the grid
  bool geo = false;
  double inv[4] = {1, 0, 0, 1};  ///< inverse of [[gt1, gt2], [gt4, gt5]]
  double gt0 = 0, gt3 = 0;
  std::vector<double> origin, spacing; ///< per active axis
  double widthScale = 1;         ///< world units along x per sample

  void apply(const double* world, double* index) const {
    if (geo) {
      const double dx = world[0] - gt0, dy = world[1] - gt3;
      index[0] = inv[0] * dx + inv[1] * dy - 0.5;
      index[1] = inv[2] * dx + inv[3] * dy - 0.5;
      return;
    }
    for (std::size_t a = 0; a < axes.size(); ++a) index[a] = (world[a] - origin[a]) / spacing[a];
  }
};

WorldToIndex makeMapping(const grid::Grid& g, const std::string& name) {
  WorldToIndex m;
  for (std::size_t a = 0; a < g.dims.size(); ++a)
    if (g.dims[a] > 1) m.axes.push_back(a);
  if (m.axes.size() != 2 && m.axes.size() != 3)
    throw FileError(name, "constraints need a 2-D or 3-D grid, this one has " + std::to_string(m.axes.size()) + " axes with more than one sample");
  if (g.geo && m.axes.size() == 2 && m.axes[0] == 0 && m.axes[1] == 1) {
    const auto& gt = g.geo->geoTransform;
    const double det = gt[1] * gt[5] - gt[2] * gt[4];
    if (!(std::isfinite(det) && det != 0.0)) throw FileError(name, "the grid's geotransform is singular");
    m.geo = true;
    m.gt0 = gt[0];
    m.gt3 = gt[3];
    m.inv[0] = gt[5] / det;
    m.inv[1] = -gt[2] / det;
    m.inv[2] = -gt[4] / det;
    m.inv[3] = gt[1] / det;
    m.widthScale = std::hypot(gt[1], gt[4]);
  } else {
    for (std::size_t a : m.axes) {
      const double s = a < g.spacing.size() ? g.spacing[a] : 1.0;
      const double o = a < g.origin.size() ? g.origin[a] : 0.0;
      if (!(std::isfinite(s) && s != 0.0)) throw FileError(name, "the grid's spacing along axis " + std::to_string(a) + " is zero or not finite");
      m.spacing.push_back(s);
      m.origin.push_back(o);
    }
    m.widthScale = std::abs(m.spacing[0]);
  }
  return m;
}

class Reader {
public:
  Reader(const grid::Grid& g, std::string name) : m_map(makeMapping(g, name)), m_name(std::move(name)) {}

  void readRoot(const json& root) {
    if (!root.is_object()) fail("the top level is not a JSON object");
    const std::string type = typeOf(root, "the top level");
    if (type == "FeatureCollection") {
      const auto it = root.find("features");
      if (it == root.end() || !it->is_array()) fail("FeatureCollection without a \"features\" array");
      for (std::size_t i = 0; i < it->size(); ++i) readFeature((*it)[i], i);
    } else if (type == "Feature") {
      readFeature(root, 0);
    } else {
      m_feature = 0;
      m_width = 1.0;
      readGeometry(root);
    }
  }

  std::vector<Polyline> take() { return std::move(m_out); }

private:
  [[noreturn]] void fail(const std::string& what) const { throw FileError(m_name, what); }
  [[noreturn]] void failFeature(const std::string& what) const {
    throw FileError(m_name, "feature " + std::to_string(m_feature) + ": " + what);
  }

  std::string typeOf(const json& o, const std::string& where) const {
    const auto it = o.find("type");
    if (it == o.end() || !it->is_string()) fail(where + " has no string \"type\"");
    return it->get<std::string>();
  }

  void readFeature(const json& f, std::size_t index) {
    m_feature = index;
    if (!f.is_object()) failFeature("is not a JSON object");
    const auto t = f.find("type");
    if (t == f.end() || !t->is_string() || t->get<std::string>() != "Feature") failFeature("\"type\" is not \"Feature\"");
    m_width = 1.0;
    const auto props = f.find("properties");
    if (props != f.end() && props->is_object()) {
      const auto w = props->find("width");
      if (w != props->end() && !w->is_null()) {
        if (!w->is_number()) failFeature("property \"width\" is not a number");
        const double world = w->get<double>();
        if (!std::isfinite(world) || world < 0) failFeature("property \"width\" must be finite and ≥ 0");
        m_width = world / m_map.widthScale;
      }
    }
    const auto geom = f.find("geometry");
    if (geom == f.end()) failFeature("has no \"geometry\"");
    if (geom->is_null()) return;
    readGeometry(*geom);
  }

  void readGeometry(const json& geom) {
    if (!geom.is_object()) failFeature("geometry is not a JSON object");
    const auto t = geom.find("type");
    if (t == geom.end() || !t->is_string()) failFeature("geometry has no string \"type\"");
    const std::string type = t->get<std::string>();
    const auto c = geom.find("coordinates");
    if (c == geom.end() || !c->is_array()) failFeature(type + " has no \"coordinates\" array");
    if (type == "LineString") {
      readLine(*c, false, "LineString");
    } else if (type == "MultiLineString") {
      for (std::size_t i = 0; i < c->size(); ++i) readLine((*c)[i], false, "MultiLineString line " + std::to_string(i));
    } else if (type == "Polygon") {
      readPolygon(*c, "Polygon");
    } else if (type == "MultiPolygon") {
      for (std::size_t i = 0; i < c->size(); ++i) readPolygon((*c)[i], "MultiPolygon polygon " + std::to_string(i));
    } else {
      failFeature("geometry type \"" + type + "\" is not a line or polygon (LineString, MultiLineString, Polygon, MultiPolygon)");
    }
  }

  void readPolygon(const json& rings, const std::string& where) {
    if (!rings.is_array()) failFeature(where + ": rings are not an array");
    for (std::size_t r = 0; r < rings.size(); ++r) readLine(rings[r], true, where + " ring " + std::to_string(r));
  }

  void readLine(const json& positions, bool ring, const std::string& where) {
    if (!positions.is_array()) failFeature(where + ": positions are not an array");
    const std::size_t d = m_map.axes.size();
    Polyline p;
    p.rank = d;
    p.closed = ring;
    p.width = m_width;
    std::size_t withValue = 0;
    std::vector<double> world(d), index(d);
    for (std::size_t v = 0; v < positions.size(); ++v) {
      const json& pos = positions[v];
      const std::string at = where + " vertex " + std::to_string(v);
      if (!pos.is_array()) failFeature(at + ": position is not an array");
      if (pos.size() != d && pos.size() != d + 1)
        failFeature(at + ": position has " + std::to_string(pos.size()) + " numbers, expected " + std::to_string(d) +
                    " (world coordinates) or " + std::to_string(d + 1) + " (coordinates and value)");
      for (std::size_t k = 0; k < pos.size(); ++k) {
        if (!pos[k].is_number()) failFeature(at + ": coordinate " + std::to_string(k) + " is not a number");
        const double x = pos[k].get<double>();
        if (!std::isfinite(x)) failFeature(at + ": coordinate " + std::to_string(k) + " is NaN or infinite");
        if (k < d) world[k] = x;
      }
      m_map.apply(world.data(), index.data());
      p.coords.insert(p.coords.end(), index.begin(), index.end());
      if (pos.size() == d + 1) {
        p.values.push_back(pos[d].get<double>());
        ++withValue;
      } else {
        p.values.push_back(std::numeric_limits<double>::quiet_NaN());
      }
    }
    if (withValue != 0 && withValue != p.values.size())
      failFeature(where + ": only " + std::to_string(withValue) + " of " + std::to_string(p.values.size()) +
                  " vertices have a value (extra coordinate); give it for all or none");
    if (ring) {
      // GeoJSON repeats the first position at the end of a ring; the closed flag says it.
      const std::size_t n = p.values.size();
      if (n >= 2 && std::equal(p.coords.begin(), p.coords.begin() + std::ptrdiff_t(d), p.coords.end() - std::ptrdiff_t(d))) {
        p.coords.resize(p.coords.size() - d);
        p.values.pop_back();
      }
    }
    if (p.values.empty()) failFeature(where + ": has no vertex");
    m_out.push_back(std::move(p));
  }

  WorldToIndex m_map;
  std::string m_name;
  std::vector<Polyline> m_out;
  std::size_t m_feature = 0;
  double m_width = 1.0;
};

} // namespace

std::vector<Polyline> parseGeoJsonConstraints(const std::string& text, const grid::Grid& g, const std::string& name) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) { // parse_error, and out_of_range for overflowing numbers (1e999)
    throw FileError(name, std::string("not valid JSON (") + e.what() + ")");
  }
  Reader reader(g, name);
  reader.readRoot(root);
  return reader.take();
}

std::vector<Polyline> readGeoJsonConstraints(const std::string& path, const grid::Grid& g) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open the GeoJSON file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError(path, "read error");
  return parseGeoJsonConstraints(text.str(), g, path);
}

} // namespace splinewave::constraint
