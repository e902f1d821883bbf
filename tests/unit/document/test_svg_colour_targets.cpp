// Colours from an SVG target (target.colorsFromShape): a real two-colour SVG, particles at arrival
// take the colour of the half they landed in; off by default; only an SVG carries colours.
#include "document/document_error.h"
#include "document/quick_scene.h"
#include "document/scene_builder.h"
#include "sim/world.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <array>
#include <cmath>

using namespace ks;

namespace {

// Red on the left, translucent blue on the right (fill-opacity 0.5).
const char kTwoColours[] = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 200 100'>"
                            "<rect x='0' y='0' width='100' height='100' fill='#ff0000'/>"
                            "<rect x='100' y='0' width='100' height='100' fill='#0000ff' fill-opacity='0.5'/>"
                            "</svg>";

struct Particle
{
    double x = 0.0;
    std::array<double, 4> rgba{};
};

class Fixture
{
public:
    Fixture()
    {
        m_svg = m_dir.filePath(QStringLiteral("two.svg"));
        QFile f(m_svg);
        if (f.open(QIODevice::WriteOnly))
            f.write(kTwoColours);
    }

    doc::Scene scene(bool colours, double rotationDegrees = 0.0) const
    {
        doc::QuickTarget target;
        target.svgFile = m_svg;
        target.particles = 2000;
        doc::Scene s = doc::quickScene(target);
        s.shapes.front().placement.rotationDegrees = rotationDegrees;
        // The quick scene's attribute keyframes set the opacity over the form; the SVG's own is asked here.
        std::erase_if(s.keyframes, [](const doc::Keyframe& k) { return k.kind == sim::KeyframeKind::Attribute; });
        for (doc::Keyframe& k : s.keyframes)
            if (k.kind == sim::KeyframeKind::Position)
                k.target.colorsFromShape = colours;
        return s;
    }

private:
    QTemporaryDir m_dir;
    QString m_svg;
};

/// The particles of `scene` at its form keyframe's arrival, and the middle x of the placed SVG.
std::vector<Particle> atArrival(const doc::Scene& scene, double& middle)
{
    const geometry::Bounds b = geometry::bounds(doc::resolveShape(scene, 0, QDir::current()).shape);
    middle = 0.5 * (b.min.x() + b.max.x());
    sim::World world(doc::toSceneDef(scene, QDir::current()), sim::WorldOptions{2});
    const auto form = std::find_if(scene.keyframes.begin(), scene.keyframes.end(),
                                   [](const doc::Keyframe& k) { return k.kind == sim::KeyframeKind::Position; });
    world.advanceTo(world.def().grid.frameToStep(static_cast<std::int64_t>(form->arrival)));
    const auto& p = world.particles();
    std::vector<Particle> out;
    for (std::size_t i = 0; i < p.x().size(); ++i)
        out.push_back({p.x()[i], {p.r()[i], p.g()[i], p.b()[i], p.a()[i]}});
    return out;
}

bool near(const std::array<double, 4>& a, const std::array<double, 4>& b)
{
    for (std::size_t c = 0; c < 4; ++c)
        if (std::abs(a[c] - b[c]) > 0.02)
            return false;
    return true;
}

constexpr std::array<double, 4> kRed{1.0, 0.0, 0.0, 1.0};
constexpr std::array<double, 4> kHalfBlue{0.0, 0.0, 1.0, 128 / 255.0};

/// Counts the particles clearly left / right of `middle` that have the expected colours.
void expectHalves(const std::vector<Particle>& ps, double middle, const std::array<double, 4>& left,
                  const std::array<double, 4>& right)
{
    std::size_t l = 0, r = 0, lOk = 0, rOk = 0;
    for (const Particle& q : ps) {
        if (q.x < middle - 0.01) {
            ++l;
            lOk += near(q.rgba, left);
        } else if (q.x > middle + 0.01) {
            ++r;
            rOk += near(q.rgba, right);
        }
    }
    QVERIFY(l > ps.size() / 3 && r > ps.size() / 3);
    QCOMPARE(lOk, l);
    QCOMPARE(rOk, r);
}

} // namespace

class TestSvgColourTargets : public QObject
{
    Q_OBJECT

private slots:
    void particlesTakeTheColourOfTheirRegion()
    {
        const Fixture f;
        double middle = 0.0;
        const auto ps = atArrival(f.scene(true), middle);
        expectHalves(ps, middle, kRed, kHalfBlue);
    }

    void theColoursFollowThePlacement()
    {
        const Fixture f;
        double middle = 0.0;
        const auto ps = atArrival(f.scene(true, 180.0), middle);
        expectHalves(ps, middle, kHalfBlue, kRed);
    }

    void offByDefault()
    {
        const Fixture f;
        const doc::Scene s = f.scene(false);
        const auto form = std::find_if(s.keyframes.begin(), s.keyframes.end(),
                                       [](const doc::Keyframe& k) { return k.kind == sim::KeyframeKind::Position; });
        QVERIFY(!form->target.colorsFromShape);
        double middle = 0.0;
        const auto ps = atArrival(s, middle);
        const auto red = std::count_if(ps.begin(), ps.end(), [](const Particle& q) { return near(q.rgba, kRed); });
        QCOMPARE(red, 0);
    }

    void onlyAnSvgCarriesColours()
    {
        const Fixture f;
        doc::Scene s = f.scene(true);
        s.shapes.front().origin = doc::ShapeOrigin::Drawn;
        geometry::PolygonWithHoles square;
        square.outer.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        s.shapes.front().paths = geometry::pathsFrom(geometry::Shape{{square}});
        try {
            doc::toSceneDef(s, QDir::current());
            QFAIL("colours from a drawn shape were accepted");
        } catch (const doc::DocumentError& e) {
            const QString what = QString::fromUtf8(e.what());
            QVERIFY2(what.contains(QLatin1String(".target.colorsFromShape")) && what.contains(QLatin1String("not an SVG")),
                     e.what());
        }
    }
};

QTEST_MAIN(TestSvgColourTargets)
#include "test_svg_colour_targets.moc"
