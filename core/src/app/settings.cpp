// SPDX-License-Identifier: AGPL-3.0-or-later
// The settings schema (DESIGN.md "one settings schema"): names, types, ranges, defaults, the
// paper's choices, help; validation and the typed views the pipeline uses.
#include "splinewave/app/settings.hpp"

#include "splinewave/error.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace splinewave::app {

namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

SettingSpec make(std::string_view group, std::string name, std::string label, SettingType type, json def, double lo,
                 double hi, std::vector<std::string> choices, std::string paper, std::string help,
                 std::string flag = {}) {
  SettingSpec s;
  s.group = std::string(group);
  s.name = std::move(name);
  s.label = std::move(label);
  s.type = type;
  s.defaultValue = std::move(def);
  s.min = lo;
  s.max = hi;
  s.choices = std::move(choices);
  s.paper = std::move(paper);
  s.help = std::move(help);
  s.flag = std::move(flag);
  return s;
}

std::vector<SettingSpec> buildSchema() {
  using T = SettingType;
  const auto C = kCompression, R = kReconstruction, I = kImplicit;
  return {
      make(C, "order", "B-spline order", T::Integer, 4, 2, 12, {}, "4 (cubic)",
           "B-spline order k (degree k − 1; 4 = cubic, 2 = linear)"),
      make(C, "levels", "decomposition levels", T::Integer, -1, -1, 30, {}, "",
           "Decomposition levels M; −1: as many as the size allows (rate / PSNR targets also try one more)"),
      make(C, "target", "compression target", T::Choice, "all", -kInf, kInf,
           {"all", "keep", "count", "l2_error", "psnr", "bpp"}, "keep",
           "What decides how many coefficients survive: all (only quantisation loses), keep (a fraction), "
           "count, l2_error (an RMS bound in data units), psnr (dB on the samples), bpp (bits per value)"),
      make(C, "target_value", "target value", T::Real, 0.0, 0, kInf, {}, "",
           "The target's value: fraction (keep), count, data units (l2_error), dB (psnr), bits per value (bpp)"),
      make(C, "bits", "quantisation bits", T::Integer, 0, 0, 31, {}, "20",
           "Quantisation bits n of eq. (8), 2…31; 0: 12, or searched for psnr and bpp targets"),
      make(C, "oracle", "oracle", T::Choice, "greedy", -kInf, kInf, {"greedy", "magnitude", "none"}, "greedy",
           "Coefficient selection: greedy L2 (paper §2.2), magnitude, none"),
      make(C, "coder", "entropy coder", T::Choice, "auto", -kInf, kInf, {"auto", "paper", "context", "bitplane"}, "paper",
           "Entropy coder of the channels: paper (§3.2 Huffman 2-tuples + zero runs), context (context-"
           "modelling arithmetic coder of the same integers, ≈ 0.67× the bytes), bitplane (embedded SPECK-style "
           "bit-plane coder: every channel rate-scalable; psnr / bpp targets met by truncation, no oracle) or "
           "auto: bitplane for a psnr target without local-oracle regions (smaller at 11 of 12 measured anchors, "
           "5–10× faster on volumes), context otherwise"),
      make(C, "local_oracle", "local oracle", T::Bool, true, -kInf, kInf, {}, "yes",
           "Use the regions of interest (ellipses) as local oracles (§2.3)"),

      make(R, "epsilon", "threshold ε", T::Real, nullptr, 0, kInf, {}, "",
           "Threshold ε in data units (metres for a DEM); unset: epsilon_rel"),
      make(R, "epsilon_rel", "relative threshold", T::Real, nullptr, 0, kInf, {}, "",
           "Threshold as a fraction of the value range (surfaces: of the diagonal); unset: 0.005, volumes 0.1"),
      make(R, "max_triangles", "element budget", T::Integer, 0, 0, 1e12, {}, "",
           "Triangle budget (tetrahedra for a volume) instead of a threshold; 0: none"),
      make(R, "progressive", "progressive refinement", T::Bool, false, -kInf, kInf, {}, "yes",
           "Refine channel by channel with ε(s) = ε0·e^(M−s) (eq. 9) instead of one shot on the final function"),
      make(R, "simplify", "guaranteed simplification", T::Bool, true, -kInf, kInf, {}, "no",
           "One-shot terrain: afterwards remove vertices greedily while every sample stays within ε (DEM, ε = 5 m: "
           "greedy 0.63× the triangles, quadtree 0.30×); progressive meshes never simplify (the tree keeps growing)"),
      make(R, "mesher", "terrain mesher", T::Choice, "greedy", -kInf, kInf, {"greedy", "quadtree"}, "quadtree",
           "One-shot terrain: greedy (worst sample first into a Delaunay triangulation, in tiles, both cores) or "
           "quadtree (the paper's §4.2 insertion); progressive meshes use the quadtree"),
      make(R, "split_test", "split test", T::Choice, "all", -kInf, kInf, {"all", "paper"}, "paper",
           "all: every sample of a cell against its triangles (guarantees ε); paper: next-level vertices against "
           "the bilinear interpolant"),
      make(R, "tets", "tetrahedralisation", T::Choice, "octree", -kInf, kInf, {"octree", "tetgen"}, "",
           "Volumes: octree (conforming octree-cell split) or tetgen (weighted Delaunay)"),
      make(R, "keep_no_data", "keep no-data", T::Bool, false, -kInf, kInf, {}, "",
           "Keep triangles whose three vertices are no-data samples"),
      make(R, "triangulation", "triangulation", T::Choice, "auto", -kInf, kInf, {"auto", "adaptive", "full"}, "",
           "adaptive: point insertion; full: every sample a vertex; auto: adaptive for meshes and the studio, the "
           "full lattice for iso / region unless a threshold is given"),

      make(I, "isovalues", "isovalues", T::RealList, json::array(), -kInf, kInf, {}, "",
           "Isovalue(s) τ in data units, comma separated", "tau"),
      make(I, "method", "crossing method", T::Choice, "auto", -kInf, kInf,
           {"auto", "bspline", "linear", "mc", "bspline-mc"}, "bspline",
           "auto: bspline-mc for volume isosurfaces on the full grid, bspline elsewhere; bspline: crossings by "
           "bracketed search on the continuous B-spline (the paper's marching tetrahedra for volumes); linear: "
           "linear interpolation; mc: marching cubes (volumes, full grid); bspline-mc: marching cubes with the "
           "B-spline crossings (volumes, full grid, the fastest)"),
      make(I, "surface_tolerance", "surface tolerance", T::Real, implicit::kDefaultSurfaceTolerance, 0, kInf, {}, "",
           "Volumes on adaptive meshes, bspline: refine where τ crosses until the cut is within this many samples "
           "of the B-spline's level set (volumes exact to it); 0: the mesh as it is"),
      make(I, "side", "region side", T::Choice, "interior", -kInf, kInf, {"interior", "exterior"}, "interior",
           "Regions: interior (f > τ) or exterior (f ≤ τ)"),
  };
}

std::string rangeText(const SettingSpec& s) {
  std::ostringstream o;
  auto num = [&](double v) {
    if (std::isinf(v)) o << (v < 0 ? "−∞" : "∞");
    else o << v;
  };
  num(s.min);
  o << "…";
  num(s.max);
  return o.str();
}

[[noreturn]] void fail(const SettingSpec& s, const std::string& problem) {
  throw InvalidSetting(s.name, s.label + " " + problem);
}

json checkNumber(const SettingSpec& s, const json& v) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(s, "must be a finite number");
  const double d = v.get<double>();
  if (s.type == SettingType::Integer && d != std::floor(d)) fail(s, "must be an integer, got " + v.dump());
  if (d < s.min || d > s.max) fail(s, "must be " + rangeText(s) + ", got " + v.dump());
  return s.type == SettingType::Integer ? json(std::int64_t(d)) : json(d);
}

json checkValue(const SettingSpec& s, const json& v) {
  if (v.is_null()) {
    if (!s.defaultValue.is_null()) fail(s, "must be set");
    return v;
  }
  switch (s.type) {
  case SettingType::Bool:
    if (!v.is_boolean()) fail(s, "must be true or false");
    return v;
  case SettingType::Integer:
  case SettingType::Real: return checkNumber(s, v);
  case SettingType::Choice: {
    if (!v.is_string()) fail(s, "must be a string");
    for (const auto& c : s.choices)
      if (c == v.get<std::string>()) return v;
    std::string all;
    for (const auto& c : s.choices) all += (all.empty() ? "" : ", ") + c;
    fail(s, "must be one of " + all + ", not \"" + v.get<std::string>() + "\"");
  }
  case SettingType::RealList: {
    if (!v.is_array()) fail(s, "must be a list of numbers");
    json out = json::array();
    for (const auto& e : v) out.push_back(checkNumber(s, e));
    return out;
  }
  }
  return v;
}

double parseReal(const SettingSpec& s, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) fail(s, "must be a number, not \"" + text + "\"");
  return v;
}

} // namespace

std::string SettingSpec::cliFlag() const {
  std::string f = flag.empty() ? name : flag;
  for (char& c : f)
    if (c == '_') c = '-';
  return "--" + f;
}

const std::vector<SettingSpec>& schema() {
  static const std::vector<SettingSpec> s = buildSchema();
  return s;
}

std::vector<const SettingSpec*> groupSettings(std::string_view group) {
  std::vector<const SettingSpec*> out;
  for (const auto& s : schema())
    if (s.group == group) out.push_back(&s);
  return out;
}

const SettingSpec& settingSpec(std::string_view group, std::string_view name) {
  for (const auto& s : schema())
    if (s.group == group && s.name == name) return s;
  throw InvalidSetting(std::string(name), std::string(group) + ": unknown setting \"" + std::string(name) + "\"");
}

json defaults(std::string_view group) {
  json out = json::object();
  for (const SettingSpec* s : groupSettings(group)) out[s->name] = s->defaultValue;
  return out;
}

json validated(std::string_view group, const json& values) {
  if (!values.is_object()) throw InvalidSetting(std::string(group), std::string(group) + " settings must be an object");
  json out = defaults(group);
  for (const auto& [key, v] : values.items()) {
    const SettingSpec& s = settingSpec(group, key);
    out[key] = checkValue(s, v);
  }
  return out;
}

json parseSettingText(const SettingSpec& s, const std::string& text) {
  switch (s.type) {
  case SettingType::Bool:
    if (text == "true" || text == "1" || text == "on" || text == "yes") return true;
    if (text == "false" || text == "0" || text == "off" || text == "no") return false;
    fail(s, "must be true or false, not \"" + text + "\"");
  case SettingType::Integer:
  case SettingType::Real: return checkValue(s, parseReal(s, text));
  case SettingType::Choice: return checkValue(s, text);
  case SettingType::RealList: {
    json list = json::array();
    std::string cur;
    std::istringstream in(text);
    while (std::getline(in, cur, ',')) list.push_back(parseReal(s, cur));
    return checkValue(s, list);
  }
  }
  return nullptr;
}

compress::CompressSettings compressionSettings(const json& c) {
  compress::CompressSettings s;
  s.order = c.at("order").get<int>();
  s.levels = c.at("levels").get<int>();
  const std::string oracle = c.at("oracle").get<std::string>();
  s.oracle = oracle == "greedy" ? compress::OracleMethod::Greedy
             : oracle == "magnitude" ? compress::OracleMethod::Magnitude
                                     : compress::OracleMethod::None;
  const std::string coder = c.at("coder").get<std::string>();
  s.coder = coder == "paper" ? stream::Coder::Paper : coder == "bitplane" ? stream::Coder::Bitplane : stream::Coder::Context;
  s.coderAuto = coder == "auto"; // compress::resolvedCoder() picks, context where the rule leaves it
  const std::string target = c.at("target").get<std::string>();
  s.targetValue = c.at("target_value").get<double>();
  using K = compress::TargetKind;
  s.target = target == "keep" ? K::KeepFraction
             : target == "count" ? K::Count
             : target == "l2_error" ? K::L2Error
             : target == "psnr" ? K::Psnr
             : target == "bpp" ? K::Bpp
                               : K::All;
  const int bits = c.at("bits").get<int>();
  if (bits == 1) throw InvalidSetting("bits", "quantisation bits must be 2…31 (or 0 for automatic), got 1");
  const bool searched = s.target == K::Psnr || s.target == K::Bpp;
  s.quantBits = bits != 0 ? bits : searched ? 0 : 12;
  return s;
}

bool MeshSettings::adaptive() const {
  if (triangulation == Triangulation::Adaptive) return true;
  if (triangulation == Triangulation::Full) return false;
  return epsilon.has_value() || epsilonRel.has_value() || maxTriangles > 0 || progressive;
}

MeshSettings meshSettings(const json& r) {
  MeshSettings m;
  if (!r.at("epsilon").is_null()) m.epsilon = r.at("epsilon").get<double>();
  if (!r.at("epsilon_rel").is_null()) m.epsilonRel = r.at("epsilon_rel").get<double>();
  m.maxTriangles = r.at("max_triangles").get<std::size_t>();
  const int given = int(m.epsilon.has_value()) + int(m.epsilonRel.has_value()) + int(m.maxTriangles > 0);
  if (given > 1)
    throw InvalidSetting(m.epsilon ? "epsilon" : "epsilon_rel",
                         "give one of threshold ε, relative threshold and element budget");
  m.progressive = r.at("progressive").get<bool>();
  m.simplify = r.at("simplify").get<bool>();
  m.keepNoData = r.at("keep_no_data").get<bool>();
  m.mesher = r.at("mesher").get<std::string>() == "quadtree" ? TerrainMethod::Quadtree : TerrainMethod::Greedy;
  m.splitTest = r.at("split_test").get<std::string>() == "paper" ? mesh::SplitTest::NextLevelVertices
                                                                 : mesh::SplitTest::AllSamples;
  m.tets = r.at("tets").get<std::string>() == "tetgen" ? Tetrahedralization::TetGen : Tetrahedralization::Octree;
  const std::string t = r.at("triangulation").get<std::string>();
  m.triangulation = t == "adaptive" ? Triangulation::Adaptive : t == "full" ? Triangulation::Full : Triangulation::Auto;
  return m;
}

ImplicitSettings implicitSettings(const json& i) {
  ImplicitSettings s;
  s.isovalues = i.at("isovalues").get<std::vector<double>>();
  const std::string method = i.at("method").get<std::string>();
  s.automatic = method == "auto";
  s.method = s.automatic ? implicit::Method::BSpline : implicit::parseMethod(method);
  s.interior = i.at("side").get<std::string>() == "interior";
  s.surfaceTolerance = i.at("surface_tolerance").get<double>();
  return s;
}

} // namespace splinewave::app
