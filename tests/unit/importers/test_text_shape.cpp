#include "geometry/assignment.h"
#include "geometry/sampling.h"
#include "importers/import_error.h"
#include "importers/text_shape.h"
#include "base/rng.h"

#include <QFile>
#include <QFont>
#include <QFontDatabase>
#include <QPainterPath>
#include <QTest>
#include <QTextStream>

using namespace ks;
using ks::importers::TextDef;

namespace {

const QString kDejaVu = QStringLiteral("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");

std::size_t holeCount(const geometry::Shape& s)
{
    std::size_t n = 0;
    for (const auto& p : s.parts)
        n += p.holes.size();
    return n;
}

/// tests/data/howdy_dejavu_sans.rings: the importer's "Howdy" (DejaVu Sans, 100 px, tolerance 0.1)
/// for Qt-free consumers (keyswarm_bench's assign case). Lines: "part", "outer N" / "hole N", then
/// N "x y" lines. Rewritten when KEYSWARM_REGENERATE=1.
QString ringsFile()
{
    return qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + "/tests/data/howdy_dejavu_sans.rings";
}

void writeRings(const geometry::Shape& s, const QString& path)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text));
    QTextStream out(&f);
    out << "# keyswarm rings: DejaVu Sans \"Howdy\", pixelSize 100, flattenTolerance 0.1, y up\n";
    auto ring = [&](const char* kind, const geometry::Ring& r) {
        out << kind << ' ' << r.points.size() << '\n';
        for (const auto& p : r.points)
            out << QString::number(p.x(), 'g', 10) << ' ' << QString::number(p.y(), 'g', 10) << '\n';
    };
    for (const auto& part : s.parts) {
        out << "part\n";
        ring("outer", part.outer);
        for (const auto& h : part.holes)
            ring("hole", h);
    }
}

geometry::Shape readRings(const QString& path)
{
    geometry::Shape s;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return s;
    QTextStream in(&f);
    while (!in.atEnd()) {
        const QStringList w = in.readLine().split(' ', Qt::SkipEmptyParts);
        if (w.isEmpty() || w[0].startsWith('#'))
            continue;
        if (w[0] == "part") {
            s.parts.emplace_back();
            continue;
        }
        geometry::Ring r;
        for (int i = 0, n = w[1].toInt(); i < n; ++i) {
            const QStringList xy = in.readLine().split(' ');
            r.points.emplace_back(xy[0].toDouble(), xy[1].toDouble());
        }
        if (w[0] == "outer")
            s.parts.back().outer = r;
        else
            s.parts.back().holes.push_back(r);
    }
    return s;
}

QString importError(const TextDef& def)
{
    try {
        importers::textShape(def);
    } catch (const importers::ImportError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestTextShape : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        if (!QFile::exists(kDejaVu))
            QSKIP("DejaVu Sans is not installed (fonts-dejavu-core)");
    }

    void howdyHasFivePartsAndTwoHoles()
    {
        const geometry::Shape s = importers::textShape(TextDef{.text = "Howdy", .fontFamily = "DejaVu Sans"});
        QCOMPARE(s.parts.size(), std::size_t(5));
        // Parts in reading order by their left edge: H, o, w, d, y; only o and d enclose a counter.
        std::vector<std::pair<double, std::size_t>> byX;
        for (const auto& p : s.parts) {
            double minX = 1e300;
            for (const auto& v : p.outer.points)
                minX = std::min(minX, v.x());
            byX.emplace_back(minX, p.holes.size());
        }
        std::sort(byX.begin(), byX.end());
        const std::size_t expected[] = {0, 1, 0, 1, 0};
        for (std::size_t i = 0; i < 5; ++i)
            QCOMPARE(byX[i].second, expected[i]);
        // y is up: the cap height sits above the baseline (y = 0), the descender of y below it.
        const auto b = geometry::bounds(s);
        QVERIFY(b.max.y() > 60.0 && b.max.y() < 80.0);
        QVERIFY(b.min.y() < -15.0);
    }

    void holesOfTrickyGlyphs_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("parts");
        QTest::addColumn<int>("holes");
        QTest::newRow("O") << "O" << 1 << 1;
        QTest::newRow("B") << "B" << 1 << 2;
        QTest::newRow("8") << "8" << 1 << 2;
        QTest::newRow("A") << "A" << 1 << 1;
        QTest::newRow("e") << "e" << 1 << 1;
        QTest::newRow("@") << "@" << 1 << 1;
        QTest::newRow("i") << "i" << 2 << 0;
        QTest::newRow("%") << "%" << 3 << 2;
        QTest::newRow("two lines") << "OB\nii" << 6 << 3;
    }

    void holesOfTrickyGlyphs()
    {
        QFETCH(QString, text);
        QFETCH(int, parts);
        QFETCH(int, holes);
        const geometry::Shape s = importers::textShape(TextDef{.text = text, .fontFamily = "DejaVu Sans"});
        QCOMPARE(int(s.parts.size()), parts);
        QCOMPARE(int(holeCount(s)), holes);
    }

    void fillAgreesWithQtGlyphRendering()
    {
        // Independent check of the nesting: Qt's own fill of the glyph path (y flipped) against the
        // sampler's point test on a grid, away from the outline.
        const QString text = "B8@%e&";
        const double size = 100.0;
        const geometry::Shape s = importers::textShape(TextDef{.text = text, .pixelSize = size});
        const geometry::ShapeSampler sampler(s);
        QFont font("DejaVu Sans");
        font.setPixelSize(512);
        font.setHintingPreference(QFont::PreferNoHinting);
        QPainterPath path;
        path.addText(0, 0, font, text);
        path = QTransform::fromScale(size / 512, -size / 512).map(path);
        const auto b = geometry::bounds(s);
        int checked = 0;
        for (double y = b.min.y(); y <= b.max.y(); y += 0.7)
            for (double x = b.min.x(); x <= b.max.x(); x += 0.7) {
                const geometry::Point p(x, y);
                if (sampler.distanceToBoundary(p) < 0.2)
                    continue;
                ++checked;
                QVERIFY2(sampler.contains(p) == path.contains(QPointF(x, y)),
                         qPrintable(QString("(%1, %2)").arg(x).arg(y)));
            }
        QVERIFY(checked > 10000);
    }

    void fontFileSizeWeightItalic()
    {
        const auto fromFile =
            importers::textShape(TextDef{.text = "Hi", .fontFile = kDejaVu, .pixelSize = 50});
        const auto fromFamily = importers::textShape(TextDef{.text = "Hi", .pixelSize = 50});
        QCOMPARE(fromFile.parts.size(), fromFamily.parts.size());
        QVERIFY(std::abs(geometry::area(fromFile) - geometry::area(fromFamily)) <
                1e-3 * geometry::area(fromFamily));
        const auto big = importers::textShape(TextDef{.text = "Hi", .pixelSize = 100});
        QVERIFY(std::abs(geometry::area(big) / geometry::area(fromFamily) - 4.0) < 0.01);
        const auto bold = importers::textShape(TextDef{.text = "Hi", .pixelSize = 50, .weight = 700});
        QVERIFY(geometry::area(bold) > 1.2 * geometry::area(fromFamily));
    }

    void fontFileAndStyleNamesPickTheirFace()
    {
        const auto regular = importers::textShape(TextDef{.text = "Hi", .pixelSize = 50});
        const auto boldFile = importers::textShape(TextDef{
            .text = "Hi", .fontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf", .pixelSize = 50});
        QVERIFY(geometry::area(boldFile) > 1.2 * geometry::area(regular));
        const auto boldName =
            importers::textShape(TextDef{.text = "Hi", .fontFamily = "DejaVu Sans Bold", .pixelSize = 50});
        QVERIFY(std::abs(geometry::area(boldName) - geometry::area(boldFile)) < 1e-3 * geometry::area(boldFile));
    }

    void familiesOfTwoFoundriesResolveByTheirPlainName()
    {
        // fonts-urw-base35 installs every family twice (.t1 and .otf), which Qt lists as
        // "Nimbus Roman [urw]" and "Nimbus Roman [UKWN]"; users type the name fc-list prints.
        if (!QFontDatabase::families().contains(QStringLiteral("Nimbus Roman [urw]")))
            QSKIP("fonts-urw-base35 is not installed");
        const auto roman = importers::textShape(TextDef{.text = "Ag", .fontFamily = "Nimbus Roman", .pixelSize = 50});
        QVERIFY(geometry::area(roman) > 0.0);
        const auto bold = importers::textShape(TextDef{.text = "Ag", .fontFamily = "Nimbus Roman Bold", .pixelSize = 50});
        QVERIFY(geometry::area(bold) > 1.1 * geometry::area(roman));
        const auto again = importers::textShape(TextDef{.text = "Ag", .fontFamily = "nimbus roman", .pixelSize = 50});
        QCOMPARE(again.parts.size(), roman.parts.size());
        QCOMPARE(geometry::area(again), geometry::area(roman));
    }

    void howdyRingsFileIsCurrent()
    {
        const geometry::Shape s = importers::textShape(TextDef{.text = "Howdy"});
        if (qEnvironmentVariableIntValue("KEYSWARM_REGENERATE") == 1)
            writeRings(s, ringsFile());
        const geometry::Shape stored = readRings(ringsFile());
        QCOMPARE(stored.parts.size(), s.parts.size());
        QVERIFY(std::abs(geometry::area(stored) - geometry::area(s)) < 1e-3 * geometry::area(s));
    }

    void errors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("family");
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QTest::newRow("unknown family") << "Hi"
                                        << "No Such Font Family"
                                        << ""
                                        << "font family \"No Such Font Family\" is not installed";
        QTest::newRow("spaces only") << "   "
                                     << "DejaVu Sans"
                                     << ""
                                     << "has no glyph area";
        QTest::newRow("empty") << ""
                               << "DejaVu Sans"
                               << ""
                               << "has no glyph area";
        QTest::newRow("missing file") << "Hi"
                                      << ""
                                      << "/nonexistent/font.ttf"
                                      << "font file /nonexistent/font.ttf: does not exist";
        QTest::newRow("not a font") << "Hi"
                                    << "" << QFINDTESTDATA("test_text_shape.cpp") << "not a font Qt can load";
        QTest::newRow("missing glyph") << QString::fromUtf8("Hi\u4e2d") << "DejaVu Sans"
                                       << ""
                                       << "has no glyph for U+4E2D";
    }

    void errors()
    {
        QFETCH(QString, text);
        QFETCH(QString, family);
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const QString message = importError(TextDef{.text = text, .fontFamily = family, .fontFile = file});
        QVERIFY2(message.contains(expected), qPrintable("got: " + message));
    }

    void badSizes()
    {
        QVERIFY(importError(TextDef{.text = "a", .pixelSize = 0}).contains("pixelSize"));
        QVERIFY(importError(TextDef{.text = "a", .flattenTolerance = -1}).contains("flattenTolerance"));
    }

    void howdyLeastTravelBeatsRandom()
    {
        // The default scene's morph: a ball of 12,000 particles (a 3D ball seen from the front, its
        // radius equal to the text height, as the radius-1 ball against "Howdy" fitted to the frame)
        // centred on "Howdy" becomes the text. The gain is bounded by the geometry: even the optimum
        // saves only ~30% when the ball is half as big (every particle must reach the far letters).
        const geometry::ShapeSampler howdy(importers::textShape(TextDef{.text = "Howdy"}));
        const auto b = geometry::bounds(howdy.shape());
        const geometry::Point centre = 0.5 * (b.min + b.max);
        const double radius = b.max.y() - b.min.y();
        std::vector<geometry::Point> src;
        for (std::uint64_t i = 0; i < 12000; ++i) {
            auto u = [i](std::uint64_t c) {
                return sim::uniformDouble(sim::randomBits(5, i, sim::RandomPurpose::SourcePosition, c));
            };
            const double r = std::cbrt(u(0)), cosTheta = 2.0 * u(1) - 1.0, phi = 2.0 * M_PI * u(2);
            const double sinTheta = std::sqrt(1.0 - cosTheta * cosTheta);
            src.push_back(centre + radius * r * sinTheta * geometry::Point(std::cos(phi), std::sin(phi)));
        }
        const auto dst = howdy.sample(12000, geometry::SamplingMethod::UniformRandom, 2);
        const double random = geometry::totalTravel(
            src, dst, geometry::assign(src, dst, geometry::AssignmentMethod::Random, 3));
        const double least = geometry::totalTravel(
            src, dst, geometry::assign(src, dst, geometry::AssignmentMethod::LeastTravel, 3));
        qInfo("Howdy 12k: random %.0f least-travel %.0f (%.1f%% less)", random, least,
              100.0 * (1.0 - least / random));
        QVERIFY(least <= 0.7 * random);
        for (const auto& p : dst)
            QVERIFY(howdy.contains(p));
    }
};

QTEST_MAIN(TestTextShape)
#include "test_text_shape.moc"
