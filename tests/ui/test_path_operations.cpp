// Issue 26's selection and Path menu with real mouse and key events on the real canvas, each
// checked in the saved document: the rubber band selects two shapes, Path > Union makes them one
// drawn shape with the right area and undo gives both back; Shift+click and the right-click menu
// take a difference in which the surviving circle keeps its Bézier arcs; dragging one of several
// selected shapes moves them all in one step; Object to Path turns a text into a drawn shape with
// the same target area; and the "done when": a pen heart united with a text converted to
// outlines, minus a circle, is one shape that a keyframe forms.
#include "canvas_test.h"
#include "document/document.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "geometry/bezier_path.h"
#include "geometry/path_booleans.h"
#include "main_window.h"
#include "playback_controller.h"

#include <QElapsedTimer>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks;

class TestPathOperations : public testing::CanvasTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void init() { openWindow(); }
    void cleanup() { closeWindow(); }
    void rubberBandUnionUndo();
    void shiftClickRightClickDifference();
    void groupMove();
    void textObjectToPath();
    void svgObjectToPath();
    void overlappingSvgObjectToPath();
    void heartUnionTextMinusCircle();
    void nodeToolOpensAndClosesPaths();
    void alignAndDistribute();
    void refusals();

private:
    /// A rectangle drawn with the Rectangle tool (R), corner to corner.
    void drawRectangle(const geometry::Point& a, const geometry::Point& b);
    /// The menu bar's Path menu opened with a click, then `name`'s entry clicked.
    void clickPathMenu(const char* name);
    /// A right-click at `p`, then `name`'s entry in the menu that opens clicked.
    void clickContextMenu(const geometry::Point& p, const char* name);
};

void TestPathOperations::drawRectangle(const geometry::Point& a, const geometry::Point& b)
{
    QTest::keyClick(m_window, Qt::Key_R);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Rectangle);
    drag(at(a), at(b));
    QTest::keyClick(m_window, Qt::Key_V);
}

void TestPathOperations::clickPathMenu(const char* name)
{
    QMenuBar* bar = m_window->menuBar();
    auto* menu = m_window->findChild<QMenu*>(QStringLiteral("menuPath"));
    QVERIFY(menu);
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(menu->menuAction()).center());
    QTRY_VERIFY(menu->isVisible());
    QAction* action = m_window->action(QString::fromLatin1(name));
    QVERIFY(action && menu->actions().contains(action));
    QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(action).center());
    QTRY_VERIFY(!menu->isVisible());
}

void TestPathOperations::clickContextMenu(const geometry::Point& p, const char* name)
{
    // Through the window, as the window system delivers it: Qt makes the context menu event of the
    // right press there (a click sent to the widget itself would skip that).
    QTest::mouseClick(m_window->windowHandle(), Qt::RightButton, {}, canvas()->viewport()->mapTo(m_window, at(p)));
    QTRY_VERIFY(canvas()->contextMenu() && canvas()->contextMenu()->isVisible());
    QMenu* menu = canvas()->contextMenu();
    QAction* action = m_window->action(QString::fromLatin1(name));
    QVERIFY(action && menu->actions().contains(action));
    QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(action).center());
}

namespace {

/// The corners of a saved rectangle (a drawn shape of one four-corner path), placed.
QRectF rectOf(const doc::Shape& shape)
{
    QRectF r;
    const double k = shape.placement.scale; // unrotated here
    for (const auto& n : shape.paths.paths.at(0).nodes)
        r = r.united(QRectF(QPointF(k * n.p.x(), k * n.p.y()), QSizeF(1e-12, 1e-12)));
    return r.translated(shape.placement.offsetX, shape.placement.offsetY);
}

} // namespace

void TestPathOperations::rubberBandUnionUndo()
{
    drawRectangle({0.0, -0.3}, {0.5, 0.2});
    drawRectangle({0.3, -0.1}, {0.8, 0.4});
    QCOMPARE(scene().shapes.size(), std::size_t(2));
    const doc::Scene before = saved();
    const QRectF a = rectOf(before.shapes[0]), b = rectOf(before.shapes[1]);
    const QRectF overlap = a.intersected(b);
    const double want = a.width() * a.height() + b.width() * b.height() - overlap.width() * overlap.height();

    // The rubber band from empty canvas around both selects both.
    canvas()->selectShape(std::nullopt);
    drag(at({-0.1, 0.6}), at({0.95, -0.45}));
    QCOMPARE(canvas()->selectedShapes().size(), std::size_t(2));
    const int steps = undo()->count();
    clickPathMenu("actionPathUnion");
    QCOMPARE(undo()->count(), steps + 1);

    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    QCOMPARE(s.shapes[0].origin, doc::ShapeOrigin::Drawn);
    QCOMPARE(s.shapes[0].id, before.shapes[0].id); // the first shape became the union
    QCOMPARE(s.shapes[0].paths.paths.size(), std::size_t(1));
    QCOMPARE(s.shapes[0].paths.paths[0].nodes.size(), std::size_t(8)); // an L-less stair: 8 corners
    const double got = targetArea(s, 0);
    QVERIFY2(std::abs(got - want) < 1e-9, qPrintable(QStringLiteral("%1 vs %2").arg(got).arg(want)));

    undo()->undo();
    const doc::Scene back = saved();
    QCOMPARE(back.shapes.size(), std::size_t(2));
    QVERIFY(back.shapes == before.shapes);
}

void TestPathOperations::shiftClickRightClickDifference()
{
    drawRectangle({0.0, -0.4}, {0.8, 0.4});
    QTest::keyClick(m_window, Qt::Key_E);
    drag(at({0.2, -0.2}), at({0.6, 0.2}));
    QTest::keyClick(m_window, Qt::Key_V);
    QCOMPARE(scene().shapes.size(), std::size_t(2));
    const doc::Scene before = saved();
    const std::uint32_t rect = before.shapes[0].id, disk = before.shapes[1].id;

    // Click the rectangle (outside the disk), Shift+click the disk: both, the rectangle first.
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at({0.05, 0.35}));
    QCOMPARE(canvas()->selectedShapes(), std::vector<std::uint32_t>({rect}));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ShiftModifier, at({0.4, 0.0}));
    QCOMPARE(canvas()->selectedShapes(), std::vector<std::uint32_t>({rect, disk}));
    // Shift+click again takes it out, and once more puts it back.
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ShiftModifier, at({0.4, 0.0}));
    QCOMPARE(canvas()->selectedShapes(), std::vector<std::uint32_t>({rect}));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ShiftModifier, at({0.4, 0.0}));

    // Right-click on the selection keeps it; Difference: the rectangle minus the disk.
    clickContextMenu({0.4, 0.0}, "actionPathDifference");
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    QCOMPARE(s.shapes[0].id, rect);
    const geometry::BezierShape& paths = s.shapes[0].paths;
    QCOMPARE(paths.paths.size(), std::size_t(2));
    // The hole is the ellipse itself: its four arcs survive whole.
    const geometry::BezierPath& ellipse = before.shapes[1].paths.paths[0];
    QVERIFY(paths.paths[0] == ellipse || paths.paths[1] == ellipse);
    // The rectangle's area minus the ellipse's analytic one, pi rx ry: the hole is flattened again
    // at the result's own tolerance (1e-4 of its size), the target then simplified for sampling.
    const auto& e = ellipse.nodes;
    const double rx = 0.5 * (e[0].p.x() - e[2].p.x()), ry = 0.5 * (e[1].p.y() - e[3].p.y());
    const double want = geometry::area(geometry::fillOf(before.shapes[0].paths)) - std::numbers::pi * rx * ry;
    const double got = targetArea(s, 0);
    QVERIFY2(std::abs(got - want) < 5e-4 * want, qPrintable(QStringLiteral("%1 vs %2").arg(got).arg(want)));
    undo()->undo();
    QCOMPARE(saved().shapes, before.shapes);
}

void TestPathOperations::groupMove()
{
    drawRectangle({0.0, -0.3}, {0.2, -0.1});
    drawRectangle({0.4, 0.1}, {0.6, 0.3});
    const doc::Scene before = saved();
    canvas()->selectShape(std::nullopt);
    drag(at({-0.1, 0.4}), at({0.7, -0.4}));
    QCOMPARE(canvas()->selectedShapes().size(), std::size_t(2));
    const int steps = undo()->count();
    // Drag the second one: both move by the same amount, one undo step.
    drag(at({0.5, 0.2}), at({0.5, 0.0}));
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene s = saved();
    const double dy0 = s.shapes[0].placement.offsetY - before.shapes[0].placement.offsetY;
    const double dy1 = s.shapes[1].placement.offsetY - before.shapes[1].placement.offsetY;
    QVERIFY(std::abs(dy0 + 0.2) < 0.01);
    QCOMPARE(dy0, dy1);
    QCOMPARE(s.shapes[0].placement.offsetX - before.shapes[0].placement.offsetX,
             s.shapes[1].placement.offsetX - before.shapes[1].placement.offsetX);
    QCOMPARE(canvas()->selectedShapes().size(), std::size_t(2));
    undo()->undo();
    QCOMPARE(saved().shapes, before.shapes);

    // The scale handle of the two scales both about the selection's centre, one step; the
    // rotate handle turns both about it.
    const auto corner = canvas()->handlePosition(ui::Canvas::Handle::ScaleTopRight);
    QVERIFY(corner);
    const QPointF centre(0.3, 0.0); // the middle of the two rectangles' bounds
    const QPointF to = centre + 1.5 * (*corner - centre);
    drag(canvas()->toWidget(*corner), canvas()->toWidget(to));
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene scaled = saved();
    const double k = scaled.shapes[0].placement.scale;
    QVERIFY2(std::abs(k - 1.5) < 0.03, qPrintable(QString::number(k)));
    QCOMPARE(scaled.shapes[1].placement.scale, k);
    // Each shape's own offset scaled about the common centre: the gap between them grew by k too.
    const QRectF a = rectOf(scaled.shapes[0]), b = rectOf(scaled.shapes[1]);
    QVERIFY(std::abs(b.left() - a.left() - k * 0.4) < 1e-2);
    undo()->undo();
    QCOMPARE(saved().shapes, before.shapes);

    // The rotate handle dragged a quarter turn about the selection's centre: both shapes turn by
    // the same angle and each one's place turns about that centre, one step.
    const auto grip = canvas()->handlePosition(ui::Canvas::Handle::Rotate);
    QVERIFY(grip);
    const QPointF pivot = rectOf(before.shapes[0]).united(rectOf(before.shapes[1])).center(); // as drawn
    const QPointF v = *grip - pivot;
    drag(canvas()->toWidget(*grip), canvas()->toWidget(pivot + QPointF(-v.y(), v.x())));
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene turned = saved();
    const double angle = turned.shapes[0].placement.rotationDegrees;
    QVERIFY2(std::abs(std::abs(angle) - 90.0) < 2.0, qPrintable(QString::number(angle)));
    QCOMPARE(turned.shapes[1].placement.rotationDegrees, angle);
    // Where the first node of each lands: placed = R(angle) · (scale · node) + offset.
    auto placed = [](const doc::Shape& shape) {
        const double a = shape.placement.rotationDegrees * M_PI / 180.0, k = shape.placement.scale;
        const geometry::Point n = shape.paths.paths.at(0).nodes.at(0).p * k;
        return QPointF(std::cos(a) * n.x() - std::sin(a) * n.y() + shape.placement.offsetX,
                       std::sin(a) * n.x() + std::cos(a) * n.y() + shape.placement.offsetY);
    };
    const double turn = angle * M_PI / 180.0;
    for (std::size_t i = 0; i < 2; ++i) {
        const QPointF was = placed(before.shapes[i]) - pivot;
        const QPointF want = pivot + QPointF(std::cos(turn) * was.x() - std::sin(turn) * was.y(),
                                              std::sin(turn) * was.x() + std::cos(turn) * was.y());
        const QPointF got = placed(turned.shapes[i]);
        QVERIFY2(std::hypot(got.x() - want.x(), got.y() - want.y()) < 1e-6,
                 qPrintable(QStringLiteral("shape %1: (%2, %3) for (%4, %5)")
                                .arg(i).arg(got.x()).arg(got.y()).arg(want.x()).arg(want.y())));
    }
    undo()->undo();
    QCOMPARE(saved().shapes, before.shapes);
}

void TestPathOperations::textObjectToPath()
{
    canvas()->setTextOptions(QStringLiteral("Howdy"), QStringLiteral("DejaVu Sans"), 0.4);
    QTest::keyClick(m_window, Qt::Key_T);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at({0.3, 0.3}));
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    const doc::Scene before = saved();
    QCOMPARE(before.shapes[0].origin, doc::ShapeOrigin::Text);
    const double textArea = targetArea(before, 0);

    // Path > Object to Path from its shortcut.
    QCOMPARE(canvas()->selectedShapes().size(), std::size_t(1));
    const int steps = undo()->count();
    QTest::keyClick(m_window, Qt::Key_C, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    QCOMPARE(s.shapes[0].origin, doc::ShapeOrigin::Drawn);
    QCOMPARE(s.shapes[0].id, before.shapes[0].id);
    // Curves, not a polyline: the glyphs' quadratic/cubic outlines as Bézier nodes.
    int curved = 0, nodes = 0;
    for (const auto& p : s.shapes[0].paths.paths)
        for (const auto& n : p.nodes) {
            ++nodes;
            curved += (n.in || n.out) ? 1 : 0;
        }
    QVERIFY(s.shapes[0].paths.paths.size() >= 6); // H o w d y, and the counters of o and d
    QVERIFY2(curved > nodes / 3, qPrintable(QStringLiteral("%1 of %2").arg(curved).arg(nodes)));
    const double area = targetArea(s, 0);
    QVERIFY2(std::abs(area - textArea) / textArea < 0.005,
             qPrintable(QStringLiteral("%1 vs %2").arg(area).arg(textArea)));
    qInfo("Object to Path: text target %.6f, paths target %.6f, relative %.2e, %d nodes", textArea, area,
          std::abs(area - textArea) / textArea, nodes);
    undo()->undo();
    QCOMPARE(saved().shapes, before.shapes);
}

void TestPathOperations::svgObjectToPath()
{
    // Groups with transforms, both fill rules, <use> of a circle, an outlined stroke.
    const QString file = qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/tests/data/groups_evenodd.svg");
    const auto id = canvas()->importFile(doc::ShapeOrigin::Svg, file);
    QVERIFY(id);
    const doc::Scene before = saved();
    const double svgArea = targetArea(before, 0);
    clickContextMenu({0.0, 0.0}, "actionObjectToPath");
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    QCOMPARE(s.shapes[0].origin, doc::ShapeOrigin::Drawn);
    QCOMPARE(s.shapes[0].id, *id);
    // The disk overlaps nothing: it comes through as its four arcs.
    int curved = 0;
    for (const auto& p : s.shapes[0].paths.paths)
        curved += std::any_of(p.nodes.begin(), p.nodes.end(), [](const geometry::PathNode& n) { return n.in || n.out; });
    QCOMPARE(curved, 1);
    const double area = targetArea(s, 0);
    QVERIFY2(std::abs(area - svgArea) / svgArea < 0.005, qPrintable(QStringLiteral("%1 vs %2").arg(area).arg(svgArea)));
    qInfo("SVG Object to Path: target %.6f, paths %.6f, relative %.2e", svgArea, area, std::abs(area - svgArea) / svgArea);
}

void TestPathOperations::overlappingSvgObjectToPath()
{
    // 64 overlapping, self-crossing filled cubic paths (issue 26's stand-in for the scorpion).
    const QString file =
        qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/tests/data/overlapping_blobs.svg");
    QVERIFY(canvas()->importFile(doc::ShapeOrigin::Svg, file));
    const doc::Scene before = saved();
    const double svgArea = targetArea(before, 0);
    QElapsedTimer timer;
    timer.start();
    QVERIFY(canvas()->convertSelectedToPaths());
    const qint64 ms = timer.elapsed();
    const doc::Scene s = saved();
    QCOMPARE(s.shapes[0].origin, doc::ShapeOrigin::Drawn);
    const double area = targetArea(s, 0);
    QVERIFY2(std::abs(area - svgArea) / svgArea < 0.005, qPrintable(QStringLiteral("%1 vs %2").arg(area).arg(svgArea)));
    std::size_t nodes = 0;
    for (const auto& p : s.shapes[0].paths.paths)
        nodes += p.nodes.size();
    qInfo("overlapping SVG Object to Path: %lld ms, %zu paths, %zu nodes, area %.6f vs %.6f", ms,
          s.shapes[0].paths.paths.size(), nodes, area, svgArea);
}

void TestPathOperations::heartUnionTextMinusCircle()
{
    // The pen heart of test_ui_canvas_tools: two nodes, two cubic segments.
    QTest::keyClick(m_window, Qt::Key_N);
    const geometry::Point a{0.3, 0.25}, aIn{-0.3, 0.65}, aOut{0.9, 0.65};
    const geometry::Point b{0.3, -0.4}, bIn{0.95, 0.1}, bOut{-0.35, 0.1};
    drag(at(a), at(aOut));
    QTest::mousePress(canvas()->viewport(), Qt::LeftButton, {}, at(b));
    dragTo(at(b) + QPoint(-10, -10));
    dragTo(at(2.0 * b - bIn));
    dragTo(at(bOut), Qt::AltModifier);
    QTest::mouseRelease(canvas()->viewport(), Qt::LeftButton, Qt::AltModifier, at(bOut));
    drag(at(a), at(2.0 * a - aIn), Qt::AltModifier);
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    const std::uint32_t heart = scene().shapes[0].id;

    // A text over the heart's right lobe, converted to outlines.
    canvas()->setTextOptions(QStringLiteral("Hi"), QStringLiteral("DejaVu Sans"), 0.3);
    QTest::keyClick(m_window, Qt::Key_T);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at({0.75, 0.3}));
    QCOMPARE(scene().shapes.size(), std::size_t(2));
    QTest::keyClick(m_window, Qt::Key_C, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(scene().shapes[1].origin, doc::ShapeOrigin::Drawn);

    // A keyframe forms the heart; it will form what the heart becomes.
    QCOMPARE(canvas()->selectedShape(), std::optional<std::uint32_t>(scene().shapes[1].id));
    canvas()->selectShape(heart);
    QTest::keyClick(m_window, Qt::Key_K);
    QCOMPARE(scene().keyframes.size(), std::size_t(1));

    const doc::Scene operands = saved();
    const double heartArea = targetArea(operands, 0), textArea = targetArea(operands, 1);

    // Union by the rubber band and the shortcut.
    canvas()->selectShape(std::nullopt);
    drag(at({-0.35, 0.9}), at({1.3, -0.6}));
    QCOMPARE(canvas()->selectedShapes().size(), std::size_t(2));
    QTest::keyClick(m_window, Qt::Key_Plus, Qt::ControlModifier);
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    const doc::Scene united = saved();
    const double unionArea = targetArea(united, 0);
    // Inclusion-exclusion: |A u B| = |A| + |B| - |A n B|, the intersection by the same menu's sibling.
    const auto outline = [](const doc::Scene& s, std::size_t i) { return doc::outlineOf(s, i, QDir::current()); };
    const double common = geometry::area(geometry::fillOf(
        geometry::booleanOf(geometry::BooleanOp::Intersection, {outline(operands, 0), outline(operands, 1)})));
    QVERIFY(common > 0.0); // the text does overlap the lobe
    QVERIFY2(std::abs(unionArea - (heartArea + textArea - common)) < 2e-3 * unionArea,
             qPrintable(QStringLiteral("%1 vs %2").arg(unionArea).arg(heartArea + textArea - common)));

    // A circle over the notch, then the union minus the circle from the right-click menu.
    QTest::keyClick(m_window, Qt::Key_E);
    drag(at({0.15, 0.1}), at({0.45, 0.4}));
    QCOMPARE(scene().shapes.size(), std::size_t(2));
    const std::uint32_t circle = scene().shapes[1].id;
    QTest::keyClick(m_window, Qt::Key_V);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at({0.3, -0.2}));
    QCOMPARE(canvas()->selectedShapes(), std::vector<std::uint32_t>({heart}));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ShiftModifier, at({0.3, 0.25}));
    QCOMPARE(canvas()->selectedShapes(), std::vector<std::uint32_t>({heart, circle}));
    const doc::Scene withCircle = saved();
    clickContextMenu({0.3, 0.25}, "actionPathDifference");

    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    QCOMPARE(s.shapes[0].id, heart);
    const double cut = geometry::area(geometry::fillOf(
        geometry::booleanOf(geometry::BooleanOp::Intersection, {outline(withCircle, 0), outline(withCircle, 1)})));
    const double got = targetArea(s, 0);
    QVERIFY(cut > 0.0);
    QVERIFY2(std::abs(got - (unionArea - cut)) < 2e-3 * got,
             qPrintable(QStringLiteral("%1 vs %2").arg(got).arg(unionArea - cut)));
    // The particles form it: the keyframe still targets the shape, and the scene builds.
    QCOMPARE(s.keyframes.size(), std::size_t(1));
    QCOMPARE(s.keyframes[0].target.shape, heart);
    const sim::SceneDef def = doc::toSceneDef(s, QDir::current());
    QVERIFY(!def.keyframes.empty());
    qInfo("heart %.4f + text %.4f - common %.4f = union %.4f; minus circle overlap %.4f = %.4f", heartArea, textArea,
          common, unionArea, cut, got);
    if (const QByteArray dir = qgetenv("KEYSWARM_SHOT_DIR"); !dir.isEmpty())
        canvas()->grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/heart_text_circle.png"));
}

void TestPathOperations::nodeToolOpensAndClosesPaths()
{
    QTest::keyClick(m_window, Qt::Key_E);
    drag(at({0.0, -0.3}), at({0.6, 0.3}));
    const doc::Scene before = saved();
    const geometry::BezierPath ellipse = before.shapes.at(0).paths.paths.at(0);
    const double area = targetArea(before, 0);
    QTest::keyClick(m_window, Qt::Key_A);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Nodes);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(ellipse.nodes[1].p));
    const int steps = undo()->count();
    // Shift+B opens the path at the selected node: two ends on that point, the curve unchanged.
    QTest::keyClick(canvas(), Qt::Key_B, Qt::ShiftModifier);
    QCOMPARE(undo()->count(), steps + 1);
    doc::Scene s = saved();
    const geometry::BezierPath& open = s.shapes[0].paths.paths.at(0);
    QVERIFY(!open.closed);
    QCOMPARE(open.nodes.size(), std::size_t(5));
    QVERIFY(open.nodes.front().p == ellipse.nodes[1].p && open.nodes.back().p == ellipse.nodes[1].p);
    QVERIFY(!open.nodes.front().in && open.nodes.front().out == ellipse.nodes[1].out);
    QVERIFY(open.nodes.back().in == ellipse.nodes[1].in && !open.nodes.back().out);
    QVERIFY(std::abs(targetArea(s, 0) - area) < 1e-9);
    // Shift+J closes it again: the two ends become one node, the ellipse as it was (node order
    // starting at the opened node).
    QTest::keyClick(canvas(), Qt::Key_J, Qt::ShiftModifier);
    QCOMPARE(undo()->count(), steps + 2);
    s = saved();
    const geometry::BezierPath& closed = s.shapes[0].paths.paths.at(0);
    QVERIFY(closed.closed);
    QCOMPARE(closed.nodes.size(), std::size_t(4));
    for (std::size_t i = 0; i < 4; ++i)
        QVERIFY(closed.nodes[i] == ellipse.nodes[(i + 1) % 4]);
    undo()->undo();
    undo()->undo();
    QCOMPARE(saved().shapes, before.shapes);
}

void TestPathOperations::alignAndDistribute()
{
    drawRectangle({0.0, -0.3}, {0.2, -0.2});
    drawRectangle({0.3, 0.0}, {0.6, 0.2});
    drawRectangle({0.9, -0.1}, {1.0, 0.3});
    canvas()->selectShape(std::nullopt);
    drag(at({-0.1, 0.5}), at({1.1, -0.45}));
    QCOMPARE(canvas()->selectedShapes().size(), std::size_t(3));
    const doc::Scene before = saved();
    const int steps = undo()->count();

    // Path > Align and Distribute > Align Left Edges, clicked through the menus.
    QMenuBar* bar = m_window->menuBar();
    auto* path = m_window->findChild<QMenu*>(QStringLiteral("menuPath"));
    auto* align = m_window->findChild<QMenu*>(QStringLiteral("menuAlign"));
    QVERIFY(path && align);
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(path->menuAction()).center());
    QTRY_VERIFY(path->isVisible());
    QTest::mouseClick(path, Qt::LeftButton, {}, path->actionGeometry(align->menuAction()).center());
    QTRY_VERIFY(align->isVisible());
    QAction* left = m_window->action(QStringLiteral("actionAlignLeft"));
    QTest::mouseClick(align, Qt::LeftButton, {}, align->actionGeometry(left).center());
    QTRY_VERIFY(!align->isVisible());
    QCOMPARE(undo()->count(), steps + 1);
    doc::Scene s = saved();
    for (std::size_t i = 0; i < 3; ++i)
        QVERIFY(std::abs(rectOf(s.shapes[i]).left() - rectOf(before.shapes[0]).left()) < 1e-9);
    undo()->undo();

    // Distribute horizontally: equal steps between centres, the outer two stay.
    QCOMPARE(canvas()->selectedShapes().size(), std::size_t(3));
    canvas()->alignSelected(ui::Alignment::DistributeHorizontally);
    s = saved();
    const double c0 = rectOf(s.shapes[0]).center().x(), c1 = rectOf(s.shapes[1]).center().x(),
                 c2 = rectOf(s.shapes[2]).center().x();
    QVERIFY(std::abs((c1 - c0) - (c2 - c1)) < 1e-9);
    QCOMPARE(c0, rectOf(before.shapes[0]).center().x());
    // Top edges: the highest one's.
    canvas()->alignSelected(ui::Alignment::Top);
    s = saved();
    for (std::size_t i = 0; i < 3; ++i)
        QVERIFY(std::abs(rectOf(s.shapes[i]).bottom() - rectOf(before.shapes[2]).bottom()) < 1e-9);
}

void TestPathOperations::refusals()
{
    drawRectangle({0.0, -0.3}, {0.5, 0.2});
    drawRectangle({0.3, -0.1}, {0.8, 0.4});
    QSignalSpy rejected(canvas(), &ui::Canvas::editRejected);
    // One shape: a union needs two.
    QVERIFY(!canvas()->combineSelected(geometry::BooleanOp::Union));
    QCOMPARE(rejected.size(), 1);
    QVERIFY(rejected.last().at(0).toString().contains(QStringLiteral("two or more")));
    // A shape a source still emits from cannot be combined away; nothing changes.
    canvas()->selectShape(scene().shapes[1].id);
    QTest::keyClick(m_window, Qt::Key_Escape);
    QVERIFY(canvas()->addSourceFromSelectedShape());
    canvas()->selectShapes({scene().shapes[0].id, scene().shapes[1].id});
    const doc::Scene before = saved();
    const int steps = undo()->count();
    QVERIFY(!canvas()->combineSelected(geometry::BooleanOp::Union));
    QCOMPARE(rejected.size(), 2);
    QVERIFY2(rejected.last().at(0).toString().contains(QStringLiteral("used by")),
             qPrintable(rejected.last().at(0).toString()));
    QCOMPARE(undo()->count(), steps);
    QCOMPARE(saved().shapes, before.shapes);
    // Delete with both selected: refused as a whole, neither removed.
    canvas()->setFocus();
    QTest::keyClick(canvas(), Qt::Key_Delete);
    QCOMPARE(rejected.size(), 3);
    QCOMPARE(undo()->count(), steps);
    QCOMPARE(saved().shapes, before.shapes);
    // Disjoint shapes have no intersection: refused, not an empty shape.
    drawRectangle({0.0, 0.6}, {0.1, 0.7});
    canvas()->selectShapes({scene().shapes[0].id, scene().shapes[2].id});
    QVERIFY(!canvas()->combineSelected(geometry::BooleanOp::Intersection));
    QVERIFY(rejected.last().at(0).toString().contains(QStringLiteral("nothing")));
    // Object to Path on a drawn shape: it is a path already.
    QVERIFY(!canvas()->convertSelectedToPaths());
    QCOMPARE(undo()->count(), steps + 1); // only the third rectangle
}

QTEST_MAIN(TestPathOperations)
#include "test_path_operations.moc"
