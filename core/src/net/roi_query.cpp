// SPDX-License-Identifier: AGPL-3.0-or-later
// Region-of-interest queries of `splinewave serve` (local oracle, paper §2.3).
#include "splinewave/net/roi_query.hpp"

#include "splinewave/error.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>

namespace splinewave::net {

namespace {

double number(const std::string& name, const std::string& text) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto r = std::from_chars(b, e, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
    throw InvalidArgument("roi: " + name + "=\"" + text.substr(0, 64) + "\" is not a finite number");
  return v;
}

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

} // namespace

RoiQuery parseRoiQuery(const std::vector<std::pair<std::string, std::string>>& args) {
  static const char* known[] = {"cx", "cy", "cz", "rx", "ry", "rz", "angle", "falloff", "psnr", "bpp"};
  std::map<std::string, double> v;
  for (const auto& [name, value] : args) {
    bool ok = false;
    for (const char* k : known) ok = ok || name == k;
    if (!ok) throw InvalidArgument("roi: unknown parameter \"" + name.substr(0, 64) + "\" (known: cx cy cz rx ry rz angle falloff psnr bpp)");
    if (v.count(name)) throw InvalidArgument("roi: parameter " + name + " given twice");
    v[name] = number(name, value);
  }
  for (const char* k : {"cx", "cy", "rx", "ry"})
    if (!v.count(k)) throw InvalidArgument(std::string("roi: missing parameter ") + k + " (need cx, cy, rx, ry; cz, rz in 3-D)");
  if (v.count("cz") != v.count("rz")) throw InvalidArgument("roi: cz and rz go together (3-D) or not at all (2-D)");
  RoiQuery q;
  q.center = {v["cx"], v["cy"]};
  q.radii = {v["rx"], v["ry"]};
  if (v.count("cz")) {
    q.center.push_back(v["cz"]);
    q.radii.push_back(v["rz"]);
  }
  for (double r : q.radii)
    if (!(r > 0)) throw InvalidArgument("roi: radii (rx, ry, rz) must be > 0");
  if (v.count("angle")) q.angleDegrees = v["angle"];
  if (v.count("falloff")) {
    q.falloff = v["falloff"];
    if (q.falloff < 0) throw InvalidArgument("roi: falloff must be >= 0");
  }
  if (v.count("psnr") && v.count("bpp")) throw InvalidArgument("roi: give psnr or bpp, not both");
  if (v.count("psnr")) {
    q.psnr = v["psnr"];
    if (!(*q.psnr > 0 && *q.psnr <= 200)) throw InvalidArgument("roi: psnr must be in (0, 200] dB");
  }
  if (v.count("bpp")) {
    q.bpp = v["bpp"];
    if (!(*q.bpp > 0 && *q.bpp <= 64)) throw InvalidArgument("roi: bpp must be in (0, 64] bits per value");
  }
  return q;
}

std::string canonicalRoiQuery(const RoiQuery& q) {
  std::string s = "c=";
  auto list = [&s](const std::vector<double>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) s += ',';
      s += shortest(v[i]);
    }
  };
  auto field = [&s](const char* name, double v) {
    s += ';';
    s += name;
    s += '=';
    s += shortest(v);
  };
  list(q.center);
  s += ";r=";
  list(q.radii);
  field("angle", q.angleDegrees);
  field("falloff", q.falloff);
  if (q.psnr) field("psnr", *q.psnr);
  if (q.bpp) field("bpp", *q.bpp);
  return s;
}

oracle::Region roiRegion(const RoiQuery& q, std::size_t rank) {
  if (q.center.size() != rank)
    throw InvalidArgument("roi: a " + std::to_string(q.center.size()) + "-D region for a grid with " + std::to_string(rank) +
                          " axes (give cz and rz for a volume, neither for an image)");
  oracle::Region r;
  r.center = q.center;
  r.semiAxes = q.radii;
  r.falloff = q.falloff;
  const double a = q.angleDegrees * std::numbers::pi / 180.0;
  if (a != 0) r.rotation = rank == 2 ? std::vector<double>{a} : std::vector<double>{a, 0.0, 0.0};
  return r;
}

} // namespace splinewave::net
