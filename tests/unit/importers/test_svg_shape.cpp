#include "geometry/polygon_union.h"
#include "geometry/sampling.h"
#include "importers/import_error.h"
#include "importers/svg_shape.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace ks;
using importers::SvgDef;

namespace {

QString dataFile(const char* name)
{
    return qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + "/tests/data/" + name;
}

QString importError(const SvgDef& def)
{
    try {
        importers::svgImport(def);
    } catch (const importers::ImportError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

double partArea(const geometry::PolygonWithHoles& p)
{
    double a = std::abs(geometry::signedArea(p.outer));
    for (const auto& h : p.holes)
        a -= std::abs(geometry::signedArea(h));
    return a;
}

/// Fraction of pixel centres, over the viewBox, where the imported shape and QtSvg's own
/// rasterisation (alpha > 0.5, every fill made opaque by rendering at full opacity) disagree.
double rasterDisagreement(const QString& file, const geometry::Shape& shape, int res)
{
    QSvgRenderer renderer(file);
    QRectF vb = renderer.viewBoxF();
    if (vb.isEmpty())
        vb = QRectF(QPointF(0, 0), QSizeF(renderer.defaultSize()));
    QImage img(res, res, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    {
        QPainter painter(&img);
        renderer.render(&painter, QRectF(0, 0, res, res));
    }
    const geometry::ShapeSampler sampler(shape);
    int bad = 0, total = 0;
    for (int y = 0; y < res; ++y)
        for (int x = 0; x < res; ++x) {
            const double sx = vb.left() + (x + 0.5) * vb.width() / res;
            const double sy = vb.top() + vb.bottom() - (vb.top() + (y + 0.5) * vb.height() / res);
            const geometry::Point p(sx, sy);
            // Pixels the outline passes through are antialiased: not a fair comparison.
            if (sampler.distanceToBoundary(p) < 0.75 * vb.width() / res)
                continue;
            ++total;
            const bool painted = qAlpha(img.pixel(x, y)) > 0;
            if (painted != sampler.contains(p))
                ++bad;
        }
    return total > 0 ? double(bad) / total : 1.0;
}

/// Fraction of `count` points sampled from `shape` (blue noise, as `keyswarm quick --svg` forms a
/// target) that land on pixels librsvg paints (alpha > 0) when it rasterises `file` at res x res.
/// -1 when rsvg-convert is not installed.
double insideRsvgFraction(const QString& file, const geometry::Shape& shape, int res, std::size_t count)
{
    const QString png = QDir::temp().filePath(QStringLiteral("ks_rsvg_%1_%2.png")
                                                  .arg(QCoreApplication::applicationPid())
                                                  .arg(QFileInfo(file).completeBaseName()));
    QProcess rsvg;
    rsvg.start(QStringLiteral("rsvg-convert"),
               {QStringLiteral("-w"), QString::number(res), QStringLiteral("-h"), QString::number(res),
                QStringLiteral("-o"), png, file});
    if (!rsvg.waitForFinished(60000) || rsvg.exitStatus() != QProcess::NormalExit || rsvg.exitCode() != 0)
        return -1.0;
    const QImage img(png);
    QFile::remove(png);
    QSvgRenderer renderer(file);
    QRectF vb = renderer.viewBoxF();
    if (vb.isEmpty())
        vb = QRectF(QPointF(0, 0), QSizeF(renderer.defaultSize()));
    if (img.isNull())
        return 0.0;
    const geometry::ShapeSampler sampler(shape);
    const std::vector<geometry::Point> points = sampler.sample(count, geometry::SamplingMethod::BlueNoise, 26);
    std::size_t inside = 0;
    for (const geometry::Point& p : points) {
        // Shape y is up: flip back to SVG's y down, then to pixels.
        const double svgY = vb.top() + vb.bottom() - p.y();
        const int x = std::clamp(int((p.x() - vb.left()) / vb.width() * img.width()), 0, img.width() - 1);
        const int y = std::clamp(int((svgY - vb.top()) / vb.height() * img.height()), 0, img.height() - 1);
        if (qAlpha(img.pixel(x, y)) > 0)
            ++inside;
    }
    return points.empty() ? 0.0 : double(inside) / double(points.size());
}

} // namespace

class TestSvgShape : public QObject
{
    Q_OBJECT

private slots:
    void groupsTransformsAndFillRules()
    {
        const auto result =
            importers::svgImport(SvgDef{.file = dataFile("groups_evenodd.svg"), .outlineStrokes = false});
        const auto& s = result.shape;
        QCOMPARE(s.parts.size(), std::size_t(4));
        QCOMPARE(result.strokedElements, 1); // the line
        QVERIFY(result.notes.join(' ').contains("stroke-only"));
        std::vector<std::pair<double, std::size_t>> parts; // (area, holes), sorted by area
        for (const auto& p : s.parts)
            parts.emplace_back(partArea(p), p.holes.size());
        std::sort(parts.begin(), parts.end());
        QVERIFY(std::abs(parts[0].first - 78.54) < 0.5); // the <use>d disk
        QCOMPARE(parts[0].second, std::size_t(0));
        QVERIFY(std::abs(parts[1].first - 200.0) < 1e-6);  // rotated, scaled rect
        QVERIFY(std::abs(parts[2].first - 1200.0) < 1e-6); // evenodd: square with a hole
        QCOMPARE(parts[2].second, std::size_t(1));
        QVERIFY(std::abs(parts[3].first - 1600.0) < 1e-6); // nonzero: same path, no hole
        QCOMPARE(parts[3].second, std::size_t(0));
        // y up inside the viewBox: the rotated rect (SVG y 10..30) lands at y 30..50.
        const geometry::ShapeSampler sampler(s);
        QVERIFY(sampler.contains(geometry::Point(110, 40)));
        QVERIFY(!sampler.contains(geometry::Point(110, 20)));
        QVERIFY(!sampler.contains(geometry::Point(30, 35))); // the evenodd hole (SVG y 25)
        QVERIFY(sampler.contains(geometry::Point(80, 35)));  // the nonzero square's middle
    }

    void strokesOutlinedOnRequest()
    {
        const QString file = dataFile("strokes_only.svg");
        QVERIFY(importError(SvgDef{.file = file, .outlineStrokes = false})
                    .contains("no fillable area (only stroke-only elements"));
        const auto s = importers::svgShape(SvgDef{.file = file});
        QCOMPARE(s.parts.size(), std::size_t(1));
        // Two 80-long legs, 10 wide, sharing a corner: about 2 * 80 * 10 - overlap.
        QVERIFY(std::abs(geometry::area(s) - 1625.0) < 30.0);
    }

    void areaOutsideTheViewBoxIsCutOff()
    {
        // As drawn: the rect pokes out of the 10x10 page, off-page text is dropped entirely.
        const auto result = importers::svgImport(SvgDef{
            .data = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>"
                    "<rect x='5' y='0' width='10' height='10'/>"
                    "<rect x='20' y='-30' width='4' height='4'/></svg>"});
        QVERIFY(result.clipped);
        QCOMPARE(result.shape.parts.size(), std::size_t(1));
        QVERIFY(std::abs(geometry::area(result.shape) - 50.0) < 1e-6);
    }

    void strokeOfAFilledElementWidensIt()
    {
        const QByteArray svg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='-5 -5 30 30'>"
                               "<rect x='0' y='0' width='20' height='20' stroke='black' stroke-width='2'/></svg>";
        const double outlined = geometry::area(importers::svgShape(SvgDef{.data = svg}));
        const double fillOnly = geometry::area(importers::svgShape(SvgDef{.data = svg, .outlineStrokes = false}));
        QVERIFY(std::abs(fillOnly - 400.0) < 1e-6);
        QVERIFY(std::abs(outlined - 484.0) < 1e-6); // 22 x 22 with miter joins
    }

    void errors()
    {
        QVERIFY(importError(SvgDef{.file = dataFile("broken.svg")}).contains("broken XML at line"));
        QVERIFY(importError(SvgDef{.file = "/nonexistent.svg"})
                    .startsWith("SVG file /nonexistent.svg: cannot read"));
        QVERIFY(importError(SvgDef{.data = "<html/>"}).contains("not <svg>"));
        QVERIFY(importError(SvgDef{.data = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 5 5'/>"})
                    .contains("no fillable area"));
        QVERIFY(importError(SvgDef{.data = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 5 5'>"
                                           "<rect width='5' height='5' fill='none' stroke='none'/></svg>"})
                    .contains("no fillable area"));
    }

    void realIconWithExpectedParts_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("parts");
        QTest::addColumn<int>("holes");
        const QString a = "/usr/share/icons/Adwaita/scalable/";
        QTest::newRow("user-home") << a + "places/user-home-symbolic.svg" << 1 << 1;
    }

    void realIconWithExpectedParts()
    {
        QFETCH(QString, file);
        QFETCH(int, parts);
        QFETCH(int, holes);
        if (!QFile::exists(file))
            QSKIP(qPrintable(file + " is not installed (adwaita-icon-theme)"));
        const auto s = importers::svgShape(SvgDef{.file = file});
        QCOMPARE(int(s.parts.size()), parts);
        int h = 0;
        for (const auto& p : s.parts)
            h += int(p.holes.size());
        QCOMPARE(h, holes);
        QVERIFY(rasterDisagreement(file, s, 128) < 0.005);
    }

    void realIconsMatchTheirRasterisation()
    {
        // Every icon of a few Adwaita folders must import and cover what QtSvg paints.
        const QString root = "/usr/share/icons/Adwaita/scalable/";
        QStringList files;
        for (const char* dir : {"places", "devices", "emblems"})
            for (const QString& f : QDir(root + dir).entryList({"*.svg"}, QDir::Files, QDir::Name))
                files << root + dir + "/" + f;
        if (files.isEmpty())
            QSKIP("adwaita-icon-theme is not installed");
        int imported = 0;
        for (const QString& f : files) {
            importers::SvgImport r;
            try {
                r = importers::svgImport(SvgDef{.file = f});
            } catch (const importers::ImportError& e) {
                QFAIL(e.what());
            }
            ++imported;
            const double bad = rasterDisagreement(f, r.shape, 96);
            QVERIFY2(bad < 0.01, qPrintable(QString("%1: %2% of pixels disagree").arg(f).arg(100 * bad)));
        }
        qInfo("%d real icons imported and checked", imported);
    }

    void overlappingArtFillsInsideItsLibrsvgRaster_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("minElements");
        // 64 overlapping, self-crossing cubic paths (as overlapping as a clip-art scorpion), and one
        // 3,000-segment self-crossing path; both were refused as "too complex to fill" before.
        QTest::newRow("overlapping blobs") << dataFile("overlapping_blobs.svg") << 64;
        QTest::newRow("3000-segment star") << dataFile("star_3000.svg") << 1;
        const QString a = "/usr/share/icons/Adwaita/scalable/";
        for (const char* icon : {"places/user-trash-symbolic.svg", "places/folder-music-symbolic.svg",
                                 "places/network-workgroup-symbolic.svg", "apps/help-contents-symbolic.svg",
                                 "places/start-here-symbolic.svg"})
            QTest::newRow(icon) << a + icon << 1;
    }

    void overlappingArtFillsInsideItsLibrsvgRaster()
    {
        QFETCH(QString, file);
        QFETCH(int, minElements);
        if (!QFile::exists(file))
            QSKIP(qPrintable(file + " is not installed (adwaita-icon-theme)"));
        importers::SvgImport r;
        QElapsedTimer timer;
        timer.start();
        try {
            r = importers::svgImport(SvgDef{.file = file});
        } catch (const importers::ImportError& e) {
            QFAIL(e.what());
        }
        qInfo("%s: %d filled elements, filled in %lld ms", qPrintable(QFileInfo(file).fileName()), r.filledElements,
              static_cast<long long>(timer.elapsed()));
        QVERIFY(r.filledElements >= minElements);
        const double inside = insideRsvgFraction(file, r.shape, 512, 4000);
        if (inside < 0)
            QSKIP("rsvg-convert (librsvg) is not installed");
        QVERIFY2(inside >= 0.99, qPrintable(QString("%1: only %2% of the target inside librsvg's raster")
                                                .arg(file)
                                                .arg(100 * inside)));
        // And the other way round: the fill is not a sliver of the drawing.
        QVERIFY2(rasterDisagreement(file, r.shape, 128) < 0.01, qPrintable(file));
    }

    void pathsAtTheSegmentLimitStayBounded_data()
    {
        QTest::addColumn<int>("segments");
        QTest::addColumn<int>("step");
        QTest::addColumn<QString>("limit");
        // Just under the segment limit, every chord crossing ~80 others (~4M crossings): the sweep
        // spends its work budget and gives up, naming the file and the budget. (Over the segment
        // limit is refused before any sweep: test_polygon_union.)
        QTest::newRow("at the limit, crossing everywhere")
            << int(geometry::kMaxUnionSegments - 10) << 41 << QString::number(geometry::kMaxUnionWork);
    }

    void pathsAtTheSegmentLimitStayBounded()
    {
        QFETCH(int, segments);
        QFETCH(int, step);
        QFETCH(QString, limit);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString file = dir.filePath(QStringLiteral("limit.svg"));
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QByteArray d = "M";
            for (int i = 0; i < segments; ++i) {
                const double a = 2.0 * M_PI * double((static_cast<long long>(i) * step) % segments) / segments;
                const double r = 90.0 * (1.0 + 0.05 * std::sin(7.0 * a));
                d += QByteArray::number(100.0 + r * std::cos(a), 'f', 4) + ' ' +
                     QByteArray::number(100.0 + r * std::sin(a), 'f', 4) + (i + 1 < segments ? " L" : "Z");
            }
            f.write("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 200 200\">"
                    "<path fill-rule=\"evenodd\" d=\"" +
                    d + "\"/></svg>");
        }
        QElapsedTimer timer;
        timer.start();
        const QString message = importError(SvgDef{.file = file});
        qInfo("%d segments: refused in %lld ms: %s", segments, static_cast<long long>(timer.elapsed()),
              qPrintable(message));
        QVERIFY2(message.contains(file), qPrintable(message));
        QVERIFY2(message.contains(limit), qPrintable(message));
        QVERIFY(!message.contains('\n'));
    }

    void aPathQtSvgCutsShortIsNamed()
    {
        // QtSvg reads at most 32,767 elements of one path and drops the rest with a warning
        // (librsvg draws it whole): the import says so in its notes instead of forming a part of
        // the drawing in silence. (More segments than the union takes, over several paths, are
        // refused before any sweep: test_polygon_union.)
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("long.svg"));
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QByteArray d = "M";
            const int points = 40'000;
            for (int i = 0; i < points; ++i) {
                const double a = 2.0 * M_PI * i / points;
                d += QByteArray::number(100.0 + 90.0 * std::cos(a), 'f', 4) + ' ' +
                     QByteArray::number(100.0 + 90.0 * std::sin(a), 'f', 4) + (i + 1 < points ? " L" : "Z");
            }
            f.write("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 200 200\"><path d=\"" + d + "\"/></svg>");
        }
        const importers::SvgImport cut = importers::svgImport(SvgDef{.file = file});
        QVERIFY2(cut.notes.filter(QStringLiteral("1 path(s) cut short by Qt's SVG reader")).size() == 1,
                 qPrintable(cut.notes.join(QStringLiteral("; "))));
        // A path within QtSvg's reach has no such note.
        QVERIFY(importers::svgImport(SvgDef{.data = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\">"
                                         "<path d=\"M1 1 L9 1 L5 9Z\"/></svg>"})
                    .notes.isEmpty());
    }

    void translucentShadowsCanBeLeftOut()
    {
        // A 20 % drop shadow beside an opaque square: kept by default, left out at minOpacity 0.5
        // (by fill-opacity or by opacity alike), with a note.
        for (const char* how : {"fill-opacity=\"0.2\"", "opacity=\"0.2\""}) {
            const QByteArray svg = QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">"
                                              "<rect x=\"10\" y=\"10\" width=\"40\" height=\"40\"/>"
                                              "<rect x=\"60\" y=\"60\" width=\"30\" height=\"30\" ") +
                                   how + "/></svg>";
            const auto all = importers::svgImport(SvgDef{.data = svg});
            QCOMPARE(int(all.shape.parts.size()), 2);
            const auto opaque = importers::svgImport(SvgDef{.data = svg, .minOpacity = 0.5});
            QCOMPARE(int(opaque.shape.parts.size()), 1);
            QCOMPARE(partArea(opaque.shape.parts.front()), 1600.0);
            QVERIFY2(opaque.notes.join(' ').contains("minOpacity"), qPrintable(opaque.notes.join(' ')));
            // At or below the shadow's own opacity it stays.
            QCOMPARE(int(importers::svgImport(SvgDef{.data = svg, .minOpacity = 0.2}).shape.parts.size()), 2);
        }
        QVERIFY(importError(SvgDef{.data = "<svg/>", .minOpacity = 2}).contains("minOpacity"));
    }
};

QTEST_MAIN(TestSvgShape)
#include "test_svg_shape.moc"
