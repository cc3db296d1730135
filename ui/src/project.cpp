// SPDX-License-Identifier: AGPL-3.0-or-later
// The .swproj project file: versioned JSON, atomic saves, strict loading with named errors.
#include "splinewave/ui/project.hpp"

#include "splinewave/app/settings.hpp"
#include "splinewave/error.hpp"

#include "splinewave/ui/color_map.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <limits>

namespace splinewave::ui {

namespace {

QJsonArray toArray(const double* values, std::size_t n) {
  QJsonArray a;
  for (std::size_t i = 0; i < n; ++i) a.append(values[i]);
  return a;
}

/// Strict reader of one JSON object: every accessor checks the type and names the field
/// (dotted path) in the ProjectError it throws. Missing fields keep their default.
class Reader {
public:
  Reader(QJsonObject object, QString path, const QString& file)
      : m_object(std::move(object)), m_path(std::move(path)), m_file(file) {}

  [[noreturn]] void fail(const QString& key, const QString& what) const {
    throw ProjectError(ProjectError::Kind::Corrupt,
                       QString("%1: field \"%2\" %3").arg(m_file, name(key), what));
  }
  QString name(const QString& key) const { return m_path.isEmpty() ? key : m_path + "." + key; }
  bool has(const QString& key) const { return m_object.contains(key); }
  const QJsonObject& raw() const { return m_object; }

  void read(const QString& key, double& out) const {
    if (!has(key)) return;
    const QJsonValue v = m_object.value(key);
    if (!v.isDouble() || !std::isfinite(v.toDouble())) fail(key, "must be a finite number");
    out = v.toDouble();
  }
  void read(const QString& key, int& out) const {
    if (!has(key)) return;
    double d = 0;
    read(key, d);
    if (d != std::floor(d) || std::abs(d) > 1e9) fail(key, "must be an integer");
    out = int(d);
  }
  void read(const QString& key, bool& out) const {
    if (!has(key)) return;
    const QJsonValue v = m_object.value(key);
    if (!v.isBool()) fail(key, "must be true or false");
    out = v.toBool();
  }
  void read(const QString& key, QString& out, const QStringList& allowed = {}) const {
    if (!has(key)) return;
    const QJsonValue v = m_object.value(key);
    if (!v.isString()) fail(key, "must be a string");
    if (!allowed.isEmpty() && !allowed.contains(v.toString()))
      fail(key, QString("must be one of %1, not \"%2\"").arg(allowed.join(", "), v.toString()));
    out = v.toString();
  }
  template <std::size_t N> void read(const QString& key, std::array<double, N>& out) const {
    if (!has(key)) return;
    const QJsonArray a = array(key);
    if (a.size() != qsizetype(N)) fail(key, QString("must have %1 numbers").arg(N));
    for (std::size_t i = 0; i < N; ++i) {
      if (!a[qsizetype(i)].isDouble() || !std::isfinite(a[qsizetype(i)].toDouble()))
        fail(key, "must hold finite numbers");
      out[i] = a[qsizetype(i)].toDouble();
    }
  }
  void read(const QString& key, std::vector<double>& out) const {
    if (!has(key)) return;
    out.clear();
    for (const QJsonValue& v : array(key)) {
      if (!v.isDouble() || !std::isfinite(v.toDouble())) fail(key, "must hold finite numbers");
      out.push_back(v.toDouble());
    }
  }
  QJsonArray array(const QString& key) const {
    const QJsonValue v = m_object.value(key);
    if (!v.isArray()) fail(key, "must be an array");
    return v.toArray();
  }
  Reader object(const QString& key) const {
    const QJsonValue v = m_object.value(key);
    if (has(key) && !v.isObject()) fail(key, "must be an object");
    return Reader(v.toObject(), name(key), m_file);
  }
  Reader element(const QString& key, qsizetype index, const QJsonValue& v) const {
    const QString n = QString("%1[%2]").arg(key).arg(index);
    if (!v.isObject()) fail(n, "must be an object");
    return Reader(v.toObject(), name(n), m_file);
  }
  void require(bool condition, const QString& key, const QString& what) const {
    if (!condition) fail(key, what);
  }

private:
  QJsonObject m_object;
  QString m_path;
  const QString& m_file;
};

ConstraintPath readConstraint(const Reader& r) {
  ConstraintPath c;
  const QJsonArray points = r.array("points");
  for (qsizetype i = 0; i < points.size(); ++i) {
    const QJsonArray p = points[i].toArray();
    if (!points[i].isArray() || p.size() != 2 || !p[0].isDouble() || !p[1].isDouble() ||
        !std::isfinite(p[0].toDouble()) || !std::isfinite(p[1].toDouble()))
      r.fail(QString("points[%1]").arg(i), "must be [x, y] with finite numbers");
    c.points.push_back({p[0].toDouble(), p[1].toDouble()});
  }
  r.require(!c.points.empty(), "points", "must hold at least one point");
  r.read("width", c.width);
  r.require(c.width >= 0, "width", "must be ≥ 0");
  r.read("closed", c.closed);
  return c;
}

EllipseRegion readRegion(const Reader& r) {
  EllipseRegion e;
  r.read("center", e.center);
  r.read("semi_axes", e.semiAxes);
  r.require(e.semiAxes[0] > 0 && e.semiAxes[1] > 0, "semi_axes", "must be positive");
  r.read("rotation", e.rotation);
  r.read("falloff", e.falloff);
  r.require(e.falloff >= 0, "falloff", "must be ≥ 0");
  r.read("strength", e.strength);
  r.require(e.strength >= 1, "strength", "must be ≥ 1");
  return e;
}


QJsonObject toQt(const nlohmann::json& j) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(j.dump())).object();
}

nlohmann::json toJson(const QJsonObject& o) {
  return nlohmann::json::parse(QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString());
}

/// The studio's own keys of the implicit section (view state, not schema settings).
const char* const kStudioImplicitKeys[] = {"show_interior", "show_exterior", "interior_volume",
                                           "clip_axis",     "clip_position", "compare_methods"};

/// Version-1 spellings of schema names and values.
void upgradeVersion1(std::string_view group, nlohmann::json& o) {
  auto rename = [&](const char* from, const char* to) {
    if (o.contains(from)) {
      o[to] = o[from];
      o.erase(from);
    }
  };
  if (group == app::kCompression) {
    rename("quant_bits", "bits");
    if (o.value("target", "") == "l2") o["target"] = "l2_error";
  } else if (group == app::kReconstruction) {
    rename("epsilon0", "epsilon_rel");
  } else if (o.value("method", "") == "marching_cubes") {
    o["method"] = "mc";
  }
}

QString qs(const nlohmann::json& v) { return QString::fromStdString(v.get<std::string>()); }

/// The validated schema values of \p group into \p p.
void fillFromSchema(std::string_view group, const nlohmann::json& v, Project& p) {
  if (group == app::kCompression) {
    CompressionOptions& c = p.compression;
    c.order = v["order"];
    c.levels = v["levels"];
    c.target = qs(v["target"]);
    c.targetValue = v["target_value"];
    c.quantBits = v["bits"];
    c.oracle = qs(v["oracle"]);
    c.coder = qs(v["coder"]);
    c.localOracle = v["local_oracle"];
  } else if (group == app::kReconstruction) {
    ReconstructionOptions& r = p.reconstruction;
    if (!v["epsilon_rel"].is_null()) r.epsilon0 = v["epsilon_rel"];
    r.progressive = v["progressive"];
    const std::string t = v["triangulation"];
    r.triangulation = t == "full" ? "full" : "adaptive";
    r.simplify = v["simplify"];
    r.mesher = qs(v["mesher"]);
    r.splitTest = qs(v["split_test"]);
    r.tets = qs(v["tets"]);
    r.keepNoData = v["keep_no_data"];
    r.maxTriangles = v["max_triangles"];
    r.epsilon = v["epsilon"].is_null() ? 0.0 : v["epsilon"].get<double>();
  } else {
    ImplicitOptions& i = p.implicit;
    i.isovalues = v["isovalues"].get<std::vector<double>>();
    i.method = qs(v["method"]);
    i.side = qs(v["side"]);
    i.surfaceTolerance = v["surface_tolerance"];
  }
}

/// Reads the compression, reconstruction and implicit sections through the settings schema:
/// missing keys keep the studio's defaults; an unknown key, a wrong type or a value out of range
/// is an error naming the field.
void readSchemaGroups(const Reader& root, int version, Project& p) {
  for (std::string_view group : {app::kCompression, app::kReconstruction, app::kImplicit}) {
    const Reader section = root.object(QString::fromUtf8(group.data(), qsizetype(group.size())));
    nlohmann::json o = toJson(section.raw());
    if (version < 2) upgradeVersion1(group, o);
    if (group == app::kImplicit)
      for (const char* k : kStudioImplicitKeys) o.erase(k);
    if (group == app::kCompression && o.contains("target") && !o.contains("target_value") && o["target"].is_string())
      o["target_value"] = defaultTargetValue(qs(o["target"]));
    nlohmann::json merged = schemaSettings(Project{}, group); // the studio's defaults
    for (const auto& [k, v] : o.items()) merged[k] = v;
    nlohmann::json values;
    try {
      values = app::validated(group, merged);
      if (group == app::kCompression) app::compressionSettings(values);
      if (group == app::kReconstruction) app::meshSettings(values);
      if (group == app::kImplicit) app::implicitSettings(values);
    } catch (const InvalidSetting& e) {
      section.fail(QString::fromStdString(e.setting()), QString::fromStdString(e.what()));
    }
    fillFromSchema(group, values, p);
  }
}
} // namespace

QByteArray projectToJson(const Project& p, const QString& projectDir) {
  QJsonObject root;
  root["format"] = kProjectFormatTag;
  root["version"] = kProjectVersion;
  root["dataset"] = p.datasetPath.isEmpty() ? QString() : QDir(projectDir).relativeFilePath(p.datasetPath);

  // The settings groups in the schema's JSON form (app/settings.hpp), plus the studio's own keys.
  root["compression"] = toQt(schemaSettings(p, app::kCompression));
  root["reconstruction"] = toQt(schemaSettings(p, app::kReconstruction));
  QJsonObject implicit = toQt(schemaSettings(p, app::kImplicit));
  const ImplicitOptions& im = p.implicit;
  implicit["show_interior"] = im.showInterior;
  implicit["show_exterior"] = im.showExterior;
  implicit["interior_volume"] = im.interiorVolume;
  implicit["clip_axis"] = im.clipAxis;
  implicit["clip_position"] = im.clipPosition;
  implicit["compare_methods"] = im.compareMethods;
  root["implicit"] = implicit;
  root["stream"] = QJsonObject{{"bandwidth_kBps", p.stream.bandwidthKBps},
                               {"channels", p.stream.channels}};
  QJsonArray constraints;
  for (const ConstraintPath& path : p.constraints) {
    QJsonArray points;
    for (const auto& q : path.points) points.append(QJsonArray{q[0], q[1]});
    constraints.append(QJsonObject{{"points", points}, {"width", path.width}, {"closed", path.closed}});
  }
  root["constraints"] = constraints;
  QJsonArray regions;
  for (const EllipseRegion& e : p.regions)
    regions.append(QJsonObject{{"center", toArray(e.center.data(), 2)},
                               {"semi_axes", toArray(e.semiAxes.data(), 2)},
                               {"rotation", e.rotation},
                               {"falloff", e.falloff},
                               {"strength", e.strength}});
  root["regions"] = regions;
  QJsonObject camera{{"valid", p.camera.valid}};
  if (p.camera.valid) {
    camera["focal_point"] = toArray(p.camera.focalPoint.data(), 3);
    camera["orientation"] = toArray(p.camera.orientation.data(), 4);
    camera["distance"] = p.camera.distance;
  }
  root["camera"] = camera;
  const ViewOptions& v = p.view;
  root["view"] = QJsonObject{{"wireframe", v.wireframe},       {"show_isolines", v.showIsolines},
                             {"show_constraints", v.showConstraints},
                             {"show_regions", v.showRegions}, {"color_bar", v.colorBar},
                             {"show_reconstruction", v.showReconstruction},
                             {"exaggeration", v.exaggeration},
                             {"slice_axis", v.sliceAxis},
                             {"slice_index", v.sliceIndex},
                             {"slice_with_surface", v.sliceWithSurface},
                             {"color_map", v.colorMap}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Project projectFromJson(const QByteArray& json, const QString& projectDir, const QString& fileName) {
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
  if (doc.isNull())
    throw ProjectError(ProjectError::Kind::Corrupt,
                       QString("%1: not a valid project file (JSON error at byte %2: %3)")
                           .arg(fileName)
                           .arg(error.offset)
                           .arg(error.errorString()));
  if (!doc.isObject() || doc.object().value("format").toString() != kProjectFormatTag)
    throw ProjectError(ProjectError::Kind::Corrupt,
                       QString("%1: not a Splinewave Studio project (no \"format\": \"%2\")")
                           .arg(fileName, kProjectFormatTag));
  const Reader root(doc.object(), {}, fileName);
  int version = 0;
  root.read("version", version);
  if (version > kProjectVersion)
    throw ProjectError(ProjectError::Kind::NewerVersion,
                       QString("%1 was written by a newer Splinewave Studio (project version %2; "
                               "this version reads up to %3). It was not changed.")
                           .arg(fileName)
                           .arg(version)
                           .arg(kProjectVersion));
  root.require(version >= 1, "version", "must be a positive integer");

  Project p;
  QString dataset;
  root.read("dataset", dataset);
  if (!dataset.isEmpty())
    p.datasetPath = QDir::cleanPath(QDir(projectDir).absoluteFilePath(dataset));

  readSchemaGroups(root, version, p);
  const Reader im = root.object("implicit");
  im.read("show_interior", p.implicit.showInterior);
  im.read("show_exterior", p.implicit.showExterior);
  im.read("interior_volume", p.implicit.interiorVolume);
  im.read("clip_axis", p.implicit.clipAxis);
  im.require(p.implicit.clipAxis >= 0 && p.implicit.clipAxis <= 2, "clip_axis", "must be 0, 1 or 2");
  im.read("clip_position", p.implicit.clipPosition);
  im.require(p.implicit.clipPosition >= 0 && p.implicit.clipPosition <= 1, "clip_position", "must be 0 … 1");
  im.read("compare_methods", p.implicit.compareMethods);

  const Reader s = root.object("stream");
  s.read("bandwidth_kBps", p.stream.bandwidthKBps);
  s.require(p.stream.bandwidthKBps > 0, "bandwidth_kBps", "must be positive");
  s.read("channels", p.stream.channels);

  if (root.has("constraints")) {
    const QJsonArray a = root.array("constraints");
    for (qsizetype i = 0; i < a.size(); ++i)
      p.constraints.push_back(readConstraint(root.element("constraints", i, a[i])));
  }
  if (root.has("regions")) {
    const QJsonArray a = root.array("regions");
    for (qsizetype i = 0; i < a.size(); ++i)
      p.regions.push_back(readRegion(root.element("regions", i, a[i])));
  }

  const Reader cam = root.object("camera");
  cam.read("valid", p.camera.valid);
  if (p.camera.valid) {
    cam.read("focal_point", p.camera.focalPoint);
    cam.read("orientation", p.camera.orientation);
    cam.read("distance", p.camera.distance);
    cam.require(p.camera.distance > 0, "distance", "must be positive");
  }

  const Reader v = root.object("view");
  v.read("wireframe", p.view.wireframe);
  v.read("show_isolines", p.view.showIsolines);
  v.read("show_constraints", p.view.showConstraints);
  v.read("show_regions", p.view.showRegions);
  v.read("color_bar", p.view.colorBar);
  v.read("show_reconstruction", p.view.showReconstruction);
  v.read("exaggeration", p.view.exaggeration);
  v.require(p.view.exaggeration >= 0, "exaggeration", "must be ≥ 0");
  v.read("slice_axis", p.view.sliceAxis);
  v.require(p.view.sliceAxis >= 0 && p.view.sliceAxis <= 2, "slice_axis", "must be 0, 1 or 2");
  v.read("slice_index", p.view.sliceIndex);
  v.require(p.view.sliceIndex >= -1, "slice_index", "must be ≥ −1");
  v.read("slice_with_surface", p.view.sliceWithSurface);
  v.read("color_map", p.view.colorMap, colorMapNames());
  return p;
}

void saveProject(const Project& project, const QString& path) {
  const QFileInfo info(path);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    throw ProjectError(ProjectError::Kind::Unwritable,
                       QString("%1: cannot write: %2").arg(path, file.errorString()));
  const QByteArray json = projectToJson(project, info.absolutePath());
  if (file.write(json) != json.size() || !file.commit())
    throw ProjectError(ProjectError::Kind::Unwritable,
                       QString("%1: cannot write: %2 (the previous file is unchanged)")
                           .arg(path, file.errorString()));
}

Project loadProject(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw ProjectError(ProjectError::Kind::Unreadable,
                       QString("%1: cannot open: %2").arg(path, file.errorString()));
  const QByteArray json = file.readAll();
  Project p = projectFromJson(json, QFileInfo(path).absolutePath(), path);
  if (!p.datasetPath.isEmpty() && !QFileInfo::exists(p.datasetPath))
    throw ProjectError(ProjectError::Kind::MissingDataset,
                       QString("%1: its dataset %2 does not exist (moved or deleted?). The project "
                               "file was not changed.")
                           .arg(path, p.datasetPath));
  return p;
}

double defaultTargetValue(const QString& target) {
  if (target == "keep") return 0.05;
  if (target == "psnr") return 45.0;
  return 0.0;
}

nlohmann::json schemaSettings(const Project& p, std::string_view group) {
  nlohmann::json j;
  if (group == app::kCompression) {
    const CompressionOptions& c = p.compression;
    j = {{"order", c.order},          {"levels", c.levels},   {"target", c.target.toStdString()},
         {"target_value", c.targetValue}, {"bits", c.quantBits}, {"oracle", c.oracle.toStdString()},
         {"coder", c.coder.toStdString()}, {"local_oracle", c.localOracle}};
  } else if (group == app::kReconstruction) {
    const ReconstructionOptions& r = p.reconstruction;
    j = {{"epsilon_rel", r.epsilon0},          {"progressive", r.progressive},
         {"triangulation", r.triangulation.toStdString()}, {"simplify", r.simplify},
         {"mesher", r.mesher.toStdString()},
         {"split_test", r.splitTest.toStdString()}, {"tets", r.tets.toStdString()},
         {"keep_no_data", r.keepNoData},       {"max_triangles", r.maxTriangles}};
    if (r.maxTriangles > 0 || r.epsilon > 0) j.erase("epsilon_rel"); // a budget or an absolute ε instead
    if (r.epsilon > 0 && r.maxTriangles == 0) j["epsilon"] = r.epsilon;
  } else {
    const ImplicitOptions& i = p.implicit;
    j = {{"isovalues", i.isovalues},
         {"method", i.method.toStdString()},
         {"side", i.side.toStdString()},
         {"surface_tolerance", i.surfaceTolerance}};
  }
  return app::validated(group, j);
}

Project scaledGeometry(Project p, const std::vector<double>& factor) {
  if (factor.size() < 2) return p;
  const double mean = (factor[0] + factor[1]) / 2; // lengths: a lattice's axes differ by under a sample
  for (ConstraintPath& c : p.constraints) {
    for (auto& q : c.points) q = {q[0] * factor[0], q[1] * factor[1]};
    c.width *= mean;
  }
  for (EllipseRegion& e : p.regions) {
    e.center = {e.center[0] * factor[0], e.center[1] * factor[1]};
    e.semiAxes = {e.semiAxes[0] * mean, e.semiAxes[1] * mean};
    e.falloff *= mean;
  }
  return p;
}

compress::CompressSettings compressSettings(const Project& project) {
  const CompressionOptions& o = project.compression;
  compress::CompressSettings s = app::compressionSettings(schemaSettings(project, app::kCompression));
  if (o.localOracle) {
    for (const EllipseRegion& e : project.regions) {
      oracle::Region r;
      r.center = {e.center[0], e.center[1]};
      r.semiAxes = {e.semiAxes[0], e.semiAxes[1]};
      r.rotation = {e.rotation};
      r.falloff = e.falloff;
      r.strength = e.strength;
      s.regions.push_back(r);
    }
  }
  for (const ConstraintPath& c : project.constraints) {
    if (c.points.empty()) continue;
    constraint::Polyline line;
    line.rank = 2;
    for (const auto& q : c.points) line.coords.insert(line.coords.end(), {q[0], q[1]});
    // NaN values: the compressor fills them in from the data (lossless in the stream).
    line.values.assign(c.points.size(), std::numeric_limits<double>::quiet_NaN());
    line.width = c.width;
    line.closed = c.closed;
    s.constraints.push_back(std::move(line));
  }
  return s;
}

} // namespace splinewave::ui
