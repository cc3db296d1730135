// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's settings come from the one schema (app/settings.hpp): every compression,
// reconstruction and implicit setting has a widget named after it whose choices and range are
// the schema's; projects store the schema's names, reject unknown ones naming the field, and
// version-1 projects still open.
#include "splinewave/app/settings.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/project.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QTest>

using namespace splinewave;

class SettingsSchemaTest : public QObject {
  Q_OBJECT

private slots:
  void everySettingHasAWidgetWithTheSchemasChoicesAndRange() {
    ui::CompressionPanel compression;
    ui::ReconstructionPanel reconstruction;
    ui::ImplicitPanel implicit;
    const std::pair<std::string_view, QWidget*> panels[] = {
        {app::kCompression, &compression}, {app::kReconstruction, &reconstruction}, {app::kImplicit, &implicit}};
    for (const auto& [group, panel] : panels)
      for (const app::SettingSpec* s : app::groupSettings(group)) {
        const QString name = QString::fromStdString(s->name);
        QWidget* w = panel->findChild<QWidget*>(name);
        QVERIFY2(w, qPrintable("no widget for " + QString::fromStdString(std::string(group)) + "." + name));
        QVERIFY2(!w->toolTip().isEmpty(), qPrintable(name));
        if (auto* box = qobject_cast<QComboBox*>(w)) {
          QStringList offered;
          for (int i = 0; i < box->count(); ++i) offered << box->itemData(i).toString();
          for (const QString& key : offered)
            QVERIFY2(std::find(s->choices.begin(), s->choices.end(), key.toStdString()) != s->choices.end(),
                     qPrintable(name + " offers " + key));
          // Every choice but the command line's "auto" triangulation is offered.
          for (const auto& c : s->choices)
            if (!(s->name == "triangulation" && c == "auto"))
              QVERIFY2(offered.contains(QString::fromStdString(c)), qPrintable(name + " lacks " + QString::fromStdString(c)));
        } else if (auto* spin = qobject_cast<QSpinBox*>(w)) {
          QVERIFY2(spin->minimum() >= s->min && spin->maximum() <= s->max, qPrintable(name));
          if (std::isfinite(s->max) && s->max < 1e6) QCOMPARE(double(spin->maximum()), s->max);
          if (std::isfinite(s->min)) QCOMPARE(double(spin->minimum()), s->min);
        } else if (auto* dspin = qobject_cast<QDoubleSpinBox*>(w)) {
          QVERIFY2(dspin->minimum() >= s->min && dspin->maximum() <= s->max, qPrintable(name));
        } else {
          QVERIFY2(qobject_cast<QCheckBox*>(w) || qobject_cast<QLineEdit*>(w), qPrintable(name));
        }
      }
  }

  void projectsStoreTheSchemasNamesAndRoundTrip() {
    ui::Project p;
    p.compression.coder = "paper";
    p.compression.target = "bpp";
    p.compression.targetValue = 1.5;
    p.reconstruction.simplify = false;
    p.reconstruction.splitTest = "paper";
    p.implicit.method = "mc";
    p.implicit.side = "exterior";
    const QByteArray json = ui::projectToJson(p, "/tmp");
    QVERIFY(json.contains("\"bits\"") && json.contains("\"epsilon_rel\"") && json.contains("\"coder\": \"paper\""));
    QVERIFY(!json.contains("quant_bits") && !json.contains("epsilon0"));
    QCOMPARE(ui::projectFromJson(json, "/tmp", "p.swproj"), p);
    const compress::CompressSettings s = ui::compressSettings(p);
    QCOMPARE(int(s.target), int(compress::TargetKind::Bpp));
    QCOMPARE(int(s.coder), int(stream::Coder::Paper));
  }

  void unknownAndOutOfRangeSettingsNameTheField() {
    auto error = [](const char* compression) {
      const QByteArray json = QByteArray(R"({"format": "splinewave-studio-project", "version": 2, "compression": )") +
                              compression + "}";
      try {
        ui::projectFromJson(json, "/tmp", "p.swproj");
      } catch (const ui::ProjectError& e) {
        return QString(e.what());
      }
      return QString();
    };
    QCOMPARE(error(R"({"bitz": 3})"), QString("p.swproj: field \"compression.bitz\" compression: unknown setting \"bitz\""));
    QCOMPARE(error(R"({"bits": 40})"), QString("p.swproj: field \"compression.bits\" quantisation bits must be 0…31, got 40"));
    QCOMPARE(error(R"({"coder": "zip"})"),
             QString("p.swproj: field \"compression.coder\" entropy coder must be one of auto, paper, context, bitplane, not \"zip\""));
  }

  void versionOneProjectsStillOpen() {
    const QByteArray v1 = R"({"format": "splinewave-studio-project", "version": 1,
      "compression": {"order": 2, "target": "l2", "target_value": 3.5, "quant_bits": 14, "oracle": "magnitude"},
      "reconstruction": {"epsilon0": 0.02, "progressive": false, "triangulation": "full"},
      "implicit": {"isovalues": [40], "method": "marching_cubes", "show_interior": true}})";
    const ui::Project p = ui::projectFromJson(v1, "/tmp", "old.swproj");
    QCOMPARE(p.compression.order, 2);
    QCOMPARE(p.compression.target, QString("l2_error"));
    QCOMPARE(p.compression.targetValue, 3.5);
    QCOMPARE(p.compression.quantBits, 14);
    QCOMPARE(p.compression.oracle, QString("magnitude"));
    QCOMPARE(p.reconstruction.epsilon0, 0.02);
    QCOMPARE(p.reconstruction.triangulation, QString("full"));
    QCOMPARE(p.implicit.method, QString("mc"));
    QVERIFY(p.implicit.showInterior);
  }
};

QTEST_MAIN(SettingsSchemaTest)
#include "settings_schema_test.moc"
