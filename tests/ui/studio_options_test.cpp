// SPDX-License-Identifier: AGPL-3.0-or-later
// Command-line parsing of splinewave-studio.
#include "splinewave/ui/studio_options.hpp"

#include "splinewave/error.hpp"

#include <QtTest>

using namespace splinewave;

class StudioOptionsTest : public QObject {
  Q_OBJECT

private slots:
  void sizeAcceptsWidthByHeight() {
    QCOMPARE(ui::parseSize("1280x800"), std::optional<QSize>(QSize(1280, 800)));
    QCOMPARE(ui::parseSize(" 64X48 "), std::optional<QSize>(QSize(64, 48)));
    for (const char* bad : {"", "1280", "1280x", "x800", "0x10", "10x0", "-5x5", "1e3x2",
                            "99999x10", "12by34"})
      QVERIFY2(!ui::parseSize(bad), bad);
  }

  void screenshotOptionsAreParsed() {
    const ui::StudioOptions o = ui::parseStudioArguments(
        {"studio", "dem.tif", "--screenshot", "out.png", "--size", "320x200"});
    QCOMPARE(o.file, QString("dem.tif"));
    QCOMPARE(o.screenshotPath, QString("out.png"));
    QCOMPARE(o.size, QSize(320, 200));
    QCOMPARE(o.channels, -1);
    QVERIFY(!o.channelCosts);
    QVERIFY(ui::parseStudioArguments({"studio", "dem.tif", "--screenshot", "o.png", "--channel-costs"}).channelCosts);
    QCOMPARE(ui::parseStudioArguments({"studio", "p.swproj", "--screenshot", "o.png", "--channels", "3"}).channels, 3);
    QCOMPARE(ui::parseStudioArguments({"studio"}).file, QString());
    QCOMPARE(ui::parseStudioArguments({"studio", "a.tif", "--screenshot", "o.png"}).size,
             QSize(1280, 800));
    QVERIFY(!ui::parseStudioArguments({"studio", "a.tif", "--screenshot", "o.png"}).firstPicture);
    QVERIFY(ui::parseStudioArguments({"studio", "a.tif", "--screenshot", "o.png", "--first-picture"}).firstPicture);
  }

  void badCommandLinesThrow() {
    const QList<QStringList> bad = {
        {"studio", "a.tif", "--screenshot", "o.png", "--size", "big"},
        {"studio", "--screenshot", "o.png"},
        {"studio", "a.tif", "--size", "10x10"},
        {"studio", "a.tif", "b.tif"},
        {"studio", "--no-such-option"},
        {"studio", "a.tif", "--screenshot", "o.png", "--channels", "0"},
        {"studio", "a.tif", "--screenshot", "o.png", "--channels", "two"},
        {"studio", "a.tif", "--channels", "2"},
        {"studio", "a.tif", "--first-picture"},
        {"studio", "a.tif", "--screenshot", "o.png", "--first-picture", "--channels", "2"},
        {"studio", "a.tif", "--channel-costs"},
    };
    for (const QStringList& arguments : bad)
      QVERIFY_THROWS_EXCEPTION(InvalidArgument, ui::parseStudioArguments(arguments));
  }
};

QTEST_APPLESS_MAIN(StudioOptionsTest)
#include "studio_options_test.moc"
