#include "geometry/sampling.h"
#include "importers/image_targets.h"
#include "importers/import_error.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QTest>

using namespace ks;
using importers::ImageTargetDef;

namespace {

/// 40x20 transparent image: a red 10x10 square at pixels x 5..14, rows 5..14 and a blue ring
/// (outer 10x10 square at x 25..34 with a 4x4 hole at x 28..31, rows 8..11).
QByteArray testPng()
{
    QImage img(40, 20, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    for (int y = 5; y < 15; ++y)
        for (int x = 5; x < 15; ++x)
            img.setPixel(x, y, qRgba(255, 0, 0, 255));
    for (int y = 5; y < 15; ++y)
        for (int x = 25; x < 35; ++x)
            if (!(x >= 28 && x < 32 && y >= 8 && y < 12))
                img.setPixel(x, y, qRgba(0, 0, 255, 200));
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    img.save(&buf, "PNG");
    return bytes;
}

QString importError(const ImageTargetDef& def)
{
    try {
        importers::imageTargets(def);
    } catch (const importers::ImportError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestImageTargets : public QObject
{
    Q_OBJECT

private slots:
    void onePerPixelWithColour()
    {
        const auto t = importers::imageTargets(ImageTargetDef{.data = testPng()});
        QCOMPARE(t.positions.size(), std::size_t(100 + 84));
        QCOMPARE(t.colours.size(), t.positions.size());
        QCOMPARE(t.width, 40);
        // Row-major from the top row: the first target is pixel (5, 5), centre (5.5, 20 - 5.5), red.
        QCOMPARE(t.positions[0], geometry::Point(5.5, 14.5));
        QCOMPARE(t.colours[0][0], 1.0f);
        QCOMPARE(t.colours[0][2], 0.0f);
        int blue = 0;
        for (const auto& c : t.colours)
            if (c[2] == 1.0f) {
                ++blue;
                QVERIFY(std::abs(c[3] - 200.0f / 255.0f) < 1e-6f);
            }
        QCOMPARE(blue, 84);
    }

    void strideCountAndThreshold()
    {
        QCOMPARE(importers::imageTargets(ImageTargetDef{.data = testPng(), .stride = 2}).positions.size(),
                 std::size_t(25 + 21));
        // Alpha 200/255 ~ 0.78 fails a 0.9 threshold: only the red square.
        QCOMPARE(
            importers::imageTargets(ImageTargetDef{.data = testPng(), .threshold = 0.9}).positions.size(),
            std::size_t(100));
        const auto a = importers::imageTargets(ImageTargetDef{.data = testPng(), .count = 50, .seed = 3});
        QCOMPARE(a.positions.size(), std::size_t(50));
        QCOMPARE(importers::imageTargets(ImageTargetDef{.data = testPng(), .count = 50, .seed = 3}).positions,
                 a.positions);
        QVERIFY(
            importers::imageTargets(ImageTargetDef{.data = testPng(), .count = 50, .seed = 4}).positions !=
            a.positions);
        // Luminance: red (0.21) and blue (0.07 * alpha) are dark; darkness over white finds both.
        QCOMPARE(importers::imageTargets(ImageTargetDef{.data = testPng(),
                                                        .channel = importers::ImageChannel::Darkness,
                                                        .threshold = 0.5})
                     .positions.size(),
                 std::size_t(184));
    }

    void fittedIntoSceneRect()
    {
        const geometry::Bounds scene{geometry::Point(-1, -1), geometry::Point(1, 1), false};
        const auto t =
            importers::imageTargets(ImageTargetDef{.data = testPng(), .sceneRect = scene, .margin = 0.0});
        // 40x20 into 2x2: scale 0.05, image spans x -1..1, y -0.5..0.5.
        QCOMPARE(t.pixelSize, 0.05);
        for (const auto& p : t.positions)
            QVERIFY(p.x() > -1 && p.x() < 1 && p.y() > -0.5 && p.y() < 0.5);
        QVERIFY((t.positions[0] - geometry::Point(-1 + 5.5 * 0.05, -0.5 + 14.5 * 0.05)).norm() < 1e-12);
    }

    void contoursAsShape()
    {
        const auto s = importers::imageShape(ImageTargetDef{.data = testPng()});
        QCOMPARE(s.parts.size(), std::size_t(2));
        std::size_t holes = 0;
        for (const auto& p : s.parts)
            holes += p.holes.size();
        QCOMPARE(holes, std::size_t(1));
        // Contours run through pixel centres and cut the corners diagonally: the square of 10x10
        // pixels becomes a 9x9 square minus 4 half-pixel corner triangles: 81 - 0.5 = 80.5.
        const geometry::ShapeSampler sampler(s);
        const auto targets = importers::imageTargets(ImageTargetDef{.data = testPng()});
        for (const auto& p : targets.positions)
            QVERIFY(sampler.contains(p));
        QVERIFY(!sampler.contains(geometry::Point(30, 10))); // the ring's hole
        QVERIFY(!sampler.contains(geometry::Point(20, 10)));
    }

    void errors()
    {
        QVERIFY(importError(ImageTargetDef{.file = "/nonexistent.png"})
                    .startsWith("image /nonexistent.png: cannot read"));
        QVERIFY(importError(ImageTargetDef{.data = "not an image"}).startsWith("image data: cannot decode"));
        QVERIFY(importError(ImageTargetDef{.data = testPng(), .threshold = 0}).contains("threshold"));
        QVERIFY(importError(ImageTargetDef{.data = testPng(), .stride = 0}).contains("stride"));
        QVERIFY(importError(ImageTargetDef{.data = testPng(), .count = 1000})
                    .contains("asks for 1000 targets but only 184"));
        QImage empty(8, 8, QImage::Format_ARGB32);
        empty.fill(Qt::transparent);
        QByteArray bytes;
        QBuffer buf(&bytes);
        buf.open(QIODevice::WriteOnly);
        empty.save(&buf, "PNG");
        QVERIFY(importError(ImageTargetDef{.data = bytes}).contains("no pixel passes the threshold"));
    }
};

QTEST_MAIN(TestImageTargets)
#include "test_image_targets.moc"
