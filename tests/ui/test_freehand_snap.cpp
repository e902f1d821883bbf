// Issue 26's freehand tool, snapping, guides and rounded rectangles with real mouse and key events
// on the real canvas, each checked in the saved document: a freehand circle becomes a closed
// shape of few nodes whose target is the circle; an open stroke becomes a filled outline of the
// set width (area = length x width + the round caps); with snapping on (G) a rectangle lands
// exactly on the grid, a node dragged near another shape's node lands exactly on it, a corner near
// a guide dragged from the ruler lands on the guide, a drag starting near the frame's centre starts
// there; the rectangle tool with a corner radius makes exact arcs. Every gesture is one undo step.
#include "canvas_test.h"
#include "canvas_ruler.h"
#include "canvas_tools/freehand_tool.h"
#include "document/document.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "geometry/bezier_path.h"
#include "main_window.h"
#include "playback_controller.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFile>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks;

class TestFreehandSnap : public testing::CanvasTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void init() { openWindow(); }
    void cleanup() { closeWindow(); }
    void freehandCircleIsAClosedShape();
    void openStrokeIsAnOutlineOfItsWidth();
    void freehandKeys();
    void snappingLandsOnTheGrid();
    void nodeSnapsToAnotherShapesNode();
    void guideFromTheRulerAndFrameCentre();
    void roundedRectangle();
    void snapperPreferences();

private:
    /// A pointer stroke through `points` (widget pixels): press, a move to each, release at the last.
    void stroke(const std::vector<QPoint>& points, Qt::KeyboardModifiers releaseModifiers = {});
};

void TestFreehandSnap::stroke(const std::vector<QPoint>& points, Qt::KeyboardModifiers releaseModifiers)
{
    QTest::mousePress(canvas()->viewport(), Qt::LeftButton, {}, points.front());
    for (std::size_t i = 1; i < points.size(); ++i)
        moveTo(canvas()->viewport(), points[i]);
    QTest::mouseRelease(canvas()->viewport(), Qt::LeftButton, releaseModifiers, points.back());
}

void TestFreehandSnap::freehandCircleIsAClosedShape()
{
    QTest::keyClick(m_window, Qt::Key_F6);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Freehand);
    // A circle of radius 0.5 drawn by hand: a point every 4°, on whole pixels, a little wobble,
    // released where it started.
    const double r = 0.5;
    std::vector<QPoint> points;
    for (int i = 0; i <= 90; ++i) {
        const double a = i * 2.0 * std::numbers::pi / 90.0;
        const double wobble = i == 90 ? 0.0 : 0.004 * std::sin(7.0 * a);
        points.push_back(at({(r + wobble) * std::cos(a), (r + wobble) * std::sin(a)}));
    }
    const int steps = undo()->count();
    stroke(points);
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    const geometry::BezierShape& paths = s.shapes[0].paths;
    QCOMPARE(paths.paths.size(), std::size_t(1));
    const geometry::BezierPath& circle = paths.paths[0];
    QVERIFY(circle.closed);
    QVERIFY2(circle.nodes.size() >= 2 && circle.nodes.size() <= 8, qPrintable(QString::number(circle.nodes.size())));
    for (const geometry::PathNode& n : circle.nodes) {
        QVERIFY(n.in && n.out); // curves, not a polygon
        QVERIFY(std::abs(n.p.norm() - r) < 4.0 * unitsPerPixel());
    }
    const double area = targetArea(s, 0), exact = std::numbers::pi * r * r;
    qInfo("freehand circle: %zu nodes from %zu pointer positions, target area %.5f vs pi r^2 %.5f (%.2f%%)",
          circle.nodes.size(), points.size(), area, exact, 100.0 * std::abs(area - exact) / exact);
    QVERIFY2(std::abs(area - exact) / exact < 0.02, qPrintable(QString::number(area)));
    undo()->undo();
    QCOMPARE(scene().shapes.size(), std::size_t(0));
}

void TestFreehandSnap::openStrokeIsAnOutlineOfItsWidth()
{
    auto* width = m_window->findChild<QDoubleSpinBox*>(QStringLiteral("freehandWidth"));
    QVERIFY(width);
    width->setValue(0.06);
    QCOMPARE(canvas()->freehandOptions().width, 0.06);
    canvas()->setTool(ui::Canvas::Tool::Freehand);
    // A gentle wave from x = -0.6 to 0.6.
    std::vector<QPoint> points;
    for (int i = 0; i <= 80; ++i) {
        const double x = -0.6 + 1.2 * i / 80.0;
        points.push_back(at({x, 0.15 * std::sin(x * 4.0)}));
    }
    // The length of the curve the hand followed (the pixel polyline's zigzag makes it 4% longer).
    double length = 0.0;
    for (int i = 0; i < 100000; ++i) {
        const double x = -0.6 + 1.2 * (i + 0.5) / 100000.0;
        length += std::sqrt(1.0 + std::pow(0.6 * std::cos(4.0 * x), 2)) * 1.2 / 100000.0;
    }
    const int steps = undo()->count();
    stroke(points);
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    QVERIFY(s.shapes[0].paths.rule == geometry::FillRule::NonZero);
    QVERIFY(!s.shapes[0].paths.paths.empty());
    const double w = 0.06;
    const double area = targetArea(s, 0), expected = length * w + std::numbers::pi * w * w / 4.0;
    qInfo("open stroke: length %.4f, width %.2f, target area %.5f vs length x width + caps %.5f (%.2f%%)", length, w,
          area, expected, 100.0 * std::abs(area - expected) / expected);
    QVERIFY2(std::abs(area - expected) / expected < 0.03, qPrintable(QString::number(area)));
    // The outline keeps curves.
    bool curved = false;
    for (const auto& p : s.shapes[0].paths.paths)
        for (const auto& n : p.nodes)
            curved = curved || n.in || n.out;
    QVERIFY(curved);
    undo()->undo();
    QCOMPARE(scene().shapes.size(), std::size_t(0));
}

void TestFreehandSnap::freehandKeys()
{
    canvas()->setTool(ui::Canvas::Tool::Freehand);
    auto* tool = dynamic_cast<ui::FreehandTool*>(canvas()->activeTool());
    QVERIFY(tool);
    // Shift at the release closes an open stroke: a region (here a half disc).
    std::vector<QPoint> arc;
    for (int i = 0; i <= 40; ++i) {
        const double a = i * std::numbers::pi / 40.0;
        arc.push_back(at({0.4 * std::cos(a), 0.4 * std::sin(a)}));
    }
    stroke(arc, Qt::ShiftModifier);
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    QVERIFY(scene().shapes[0].paths.paths.at(0).closed);
    const double half = std::numbers::pi * 0.16 / 2.0;
    const double area = targetArea(saved(), 0);
    QVERIFY2(std::abs(area - half) / half < 0.03, qPrintable(QString::number(area)));
    // Escape drops a stroke being drawn; a second Escape goes back to Select.
    QTest::mousePress(canvas()->viewport(), Qt::LeftButton, {}, at({-0.5, -0.5}));
    moveTo(canvas()->viewport(), at({-0.3, -0.6}));
    QVERIFY(tool->stroke().size() >= 2);
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QVERIFY(tool->stroke().empty());
    QTest::mouseRelease(canvas()->viewport(), Qt::LeftButton, {}, at({-0.3, -0.6}));
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Freehand);
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    // A click draws nothing.
    canvas()->setTool(ui::Canvas::Tool::Freehand);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at({0.0, -0.5}));
    QCOMPARE(scene().shapes.size(), std::size_t(1));
}

void TestFreehandSnap::snappingLandsOnTheGrid()
{
    QAction* snap = m_window->action(QStringLiteral("actionSnap"));
    QVERIFY(snap && !snap->isChecked());
    QTest::keyClick(m_window, Qt::Key_G);
    QVERIFY(snap->isChecked() && canvas()->snapping());
    const double grid = canvas()->snapper().gridSpacing();
    QCOMPARE(grid, 0.1);
    QTest::keyClick(m_window, Qt::Key_R);
    const int steps = undo()->count();
    // Off the grid and away from the frame's lines.
    drag(at({-0.33, -0.27}), at({0.41, 0.18}));
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    const auto onGrid = [&](double v) { return std::abs(v / grid - std::round(v / grid)) < 1e-9; };
    const geometry::BezierPath& rect = s.shapes[0].paths.paths.at(0);
    QCOMPARE(rect.nodes.size(), std::size_t(4));
    double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
    for (const geometry::PathNode& n : rect.nodes) {
        QVERIFY2(onGrid(n.p.x()) && onGrid(n.p.y()), qPrintable(QStringLiteral("%1 %2").arg(n.p.x()).arg(n.p.y())));
        minX = std::min(minX, n.p.x());
        maxX = std::max(maxX, n.p.x());
        minY = std::min(minY, n.p.y());
        maxY = std::max(maxY, n.p.y());
    }
    QVERIFY(std::abs(minX + 0.3) < 1e-9 && std::abs(maxX - 0.4) < 1e-9);
    QVERIFY(std::abs(minY + 0.3) < 1e-9 && std::abs(maxY - 0.2) < 1e-9);
    undo()->undo();
    QCOMPARE(scene().shapes.size(), std::size_t(0));
    // The pen snaps its nodes through the same snapper.
    QTest::keyClick(m_window, Qt::Key_N);
    for (const geometry::Point& p : {geometry::Point{-0.52, 0.13}, geometry::Point{0.07, 0.46}, geometry::Point{0.38, -0.22}})
        QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(p));
    QTest::keyClick(canvas(), Qt::Key_Return);
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    const geometry::BezierPath pen = scene().shapes[0].paths.paths.at(0);
    QCOMPARE(pen.nodes.size(), std::size_t(3));
    for (const geometry::PathNode& n : pen.nodes)
        QVERIFY2(onGrid(n.p.x()) && onGrid(n.p.y()), qPrintable(QStringLiteral("%1 %2").arg(n.p.x()).arg(n.p.y())));
    QVERIFY((pen.nodes[0].p - geometry::Point(-0.5, 0.1)).norm() < 1e-9);
    // The freehand tool snaps the ends of its stroke: a closed stroke starts on the grid.
    canvas()->setTool(ui::Canvas::Tool::Freehand);
    std::vector<QPoint> loop;
    for (int i = 0; i <= 60; ++i) {
        const double a = i * 2.0 * std::numbers::pi / 60.0;
        loop.push_back(at({0.203 + 0.3 * std::cos(a), 0.013 + 0.3 * std::sin(a)}));
    }
    stroke(loop);
    QCOMPARE(scene().shapes.size(), std::size_t(2));
    const geometry::BezierPath& ring = scene().shapes[1].paths.paths.at(0);
    QVERIFY(ring.closed);
    QVERIFY(std::any_of(ring.nodes.begin(), ring.nodes.end(), [&](const geometry::PathNode& n) {
        return onGrid(n.p.x()) && onGrid(n.p.y());
    }));
    if (const QByteArray dir = qgetenv("KEYSWARM_SHOT_DIR"); !dir.isEmpty())
        canvas()->grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/snap_grid.png"));
    undo()->undo();
    undo()->undo();
    QCOMPARE(scene().shapes.size(), std::size_t(0));
    // Off again: the same drag lands where the pointer was.
    QTest::keyClick(m_window, Qt::Key_G);
    QVERIFY(!canvas()->snapping());
    drag(at({-0.33, -0.27}), at({0.41, 0.18}));
    const geometry::Point corner = scene().shapes.at(0).paths.paths.at(0).nodes.at(0).p;
    QVERIFY(!onGrid(corner.x()) || !onGrid(corner.y()));
}

void TestFreehandSnap::nodeSnapsToAnotherShapesNode()
{
    // Two shapes drawn without snapping: a rectangle and an ellipse.
    QTest::keyClick(m_window, Qt::Key_R);
    drag(at({-0.63, -0.23}), at({-0.17, 0.21}));
    QTest::keyClick(m_window, Qt::Key_E);
    drag(at({0.13, -0.19}), at({0.57, 0.19}));
    QCOMPARE(scene().shapes.size(), std::size_t(2));
    const std::uint32_t rectId = scene().shapes[0].id, ellipseId = scene().shapes[1].id;
    geometry::Point target{0, 0}; // the rectangle's top-right corner
    for (const auto& n : scene().shapes[0].paths.paths[0].nodes)
        if (n.p.x() + n.p.y() > target.x() + target.y() || target == geometry::Point(0, 0))
            target = n.p;
    QTest::keyClick(m_window, Qt::Key_G); // snapping on
    QTest::keyClick(m_window, Qt::Key_A); // node tool on the selected ellipse
    QCOMPARE(canvas()->selectedShape(), std::optional<std::uint32_t>(ellipseId));
    const geometry::Point node0 = scene().shapes[1].paths.paths[0].nodes[0].p; // its rightmost node
    const int steps = undo()->count();
    // Drag it to 4 px right and 3 px below the rectangle's corner.
    drag(at(node0), at(target) + QPoint(4, 3));
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene s = saved();
    const geometry::PathNode& moved = s.findShape(ellipseId)->paths.paths[0].nodes[0];
    QVERIFY2((moved.p - target).norm() < 1e-9, qPrintable(QStringLiteral("%1 %2 vs %3 %4")
                                                               .arg(moved.p.x())
                                                               .arg(moved.p.y())
                                                               .arg(target.x())
                                                               .arg(target.y())));
    // Its handles came along.
    QVERIFY(moved.in && moved.out);
    QVERIFY(std::abs((*moved.out - moved.p).norm() - (*scene().shapes[1].paths.paths[0].nodes[0].out - moved.p).norm()) <
            1e-9);
    QCOMPARE(s.findShape(rectId)->paths, scene().shapes[0].paths); // the rectangle did not move
    undo()->undo();
    QCOMPARE(scene().findShape(ellipseId)->paths.paths[0].nodes[0].p, node0);
}

void TestFreehandSnap::guideFromTheRulerAndFrameCentre()
{
    // A frame off the grid, so its centre is a target of its own.
    doc::Scene off = scene();
    off.settings.viewCenterX = 0.033;
    off.settings.viewCenterY = -0.017;
    m_window->document()->resetScene(off);
    auto* ruler = canvas()->findChild<ui::CanvasRuler*>(QStringLiteral("canvasRulerTop"));
    QVERIFY(ruler && ruler->isVisible());
    QVERIFY(ruler->height() == ui::CanvasRuler::kThickness);
    // Drag from the top ruler down onto the canvas, to y = 0.37.
    const QPoint onCanvas = at({0.25, 0.37});
    const QPoint inRuler(ruler->mapFromGlobal(canvas()->viewport()->mapToGlobal(QPoint(onCanvas.x(), 0))).x(),
                         ui::CanvasRuler::kThickness / 2);
    QTest::mousePress(ruler, Qt::LeftButton, {}, inRuler);
    const QPoint rulerTarget = ruler->mapFromGlobal(canvas()->viewport()->mapToGlobal(onCanvas));
    for (int i = 1; i <= 4; ++i)
        moveTo(ruler, inRuler + (rulerTarget - inRuler) * i / 4);
    QTest::mouseRelease(ruler, Qt::LeftButton, {}, rulerTarget);
    QCOMPARE(canvas()->snapper().guides().size(), std::size_t(1));
    const ui::Guide guide = canvas()->snapper().guides()[0];
    QCOMPARE(guide.orientation, Qt::Horizontal);
    QVERIFY(std::abs(guide.position - 0.37) < 2.0 * unitsPerPixel());
    // With snapping on, a rectangle whose top corner is 3 px off the guide ends on it; its other
    // corner starts 2 px from the frame's centre and starts there.
    QTest::keyClick(m_window, Qt::Key_G);
    QTest::keyClick(m_window, Qt::Key_R);
    const doc::Settings& st = scene().settings;
    const geometry::Point centre{st.viewCenterX, st.viewCenterY};
    drag(at(centre) + QPoint(2, -1), canvas()->toWidget(QPointF(0.52, guide.position)) + QPoint(0, 3));
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    double maxY = -1e9;
    bool hasCentre = false;
    for (const auto& n : s.shapes[0].paths.paths[0].nodes) {
        maxY = std::max(maxY, n.p.y());
        hasCentre = hasCentre || (n.p - centre).norm() < 1e-12;
    }
    QVERIFY2(std::abs(maxY - guide.position) < 1e-12, qPrintable(QString::number(maxY - guide.position)));
    QVERIFY(hasCentre);
    if (const QByteArray dir = qgetenv("KEYSWARM_SHOT_DIR"); !dir.isEmpty())
        canvas()->grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/guide.png"));
    // With Select, the guide is dragged to move it (over the rectangle under it), and back onto
    // the ruler to remove it.
    QTest::keyClick(m_window, Qt::Key_V);
    const QPoint onGuide = canvas()->toWidget(QPointF(0.3, guide.position));
    const int stepsBefore = undo()->count();
    drag(onGuide + QPoint(0, 1), onGuide + QPoint(0, 41));
    QCOMPARE(canvas()->snapper().guides().size(), std::size_t(1));
    QVERIFY(std::abs(canvas()->snapper().guides()[0].position - (guide.position - 40 * unitsPerPixel())) <
            2.0 * unitsPerPixel());
    QCOMPARE(undo()->count(), stepsBefore); // a view change, nothing in the document moved
    const QPoint moved = canvas()->toWidget(QPointF(0.3, canvas()->snapper().guides()[0].position));
    QTest::mousePress(canvas()->viewport(), Qt::LeftButton, {}, moved);
    moveTo(canvas()->viewport(), moved + QPoint(0, -20));
    const QPoint overRuler = canvas()->viewport()->mapFromGlobal(ruler->mapToGlobal(inRuler));
    moveTo(canvas()->viewport(), overRuler);
    QTest::mouseRelease(canvas()->viewport(), Qt::LeftButton, {}, overRuler);
    QVERIFY(canvas()->snapper().guides().empty());
    canvas()->addGuide(guide);
    // A right-click on the ruler clears its guides; dragging back onto the ruler places none.
    QTest::mouseClick(ruler, Qt::RightButton, {}, inRuler);
    QVERIFY(canvas()->snapper().guides().empty());
    QTest::mousePress(ruler, Qt::LeftButton, {}, inRuler);
    moveTo(ruler, inRuler + QPoint(10, 0));
    QTest::mouseRelease(ruler, Qt::LeftButton, {}, inRuler + QPoint(10, 0));
    QVERIFY(canvas()->snapper().guides().empty());
    QCOMPARE(ui::CanvasRuler::tickStep(0.003), 0.2);
    QCOMPARE(ui::CanvasRuler::tickStep(0.01), 1.0);
}

void TestFreehandSnap::roundedRectangle()
{
    auto* radius = m_window->findChild<QDoubleSpinBox*>(QStringLiteral("rectangleRadius"));
    QVERIFY(radius);
    radius->setValue(0.1);
    QTest::keyClick(m_window, Qt::Key_R);
    const int steps = undo()->count();
    drag(at({-0.4, -0.3}), at({0.4, 0.3}));
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    const geometry::BezierPath& rr = s.shapes[0].paths.paths.at(0);
    QCOMPARE(rr.nodes.size(), std::size_t(8));
    int curved = 0;
    for (const auto& n : rr.nodes)
        curved += n.in || n.out ? 1 : 0;
    QCOMPARE(curved, 8); // each node ends or starts an arc
    // Drawn from pixels: the rectangle is where the pointer was, within a pixel.
    const geometry::Point a = sceneOf(at({-0.4, -0.3})), b = sceneOf(at({0.4, 0.3}));
    const double w = std::abs(b.x() - a.x()), h = std::abs(b.y() - a.y()), r = 0.1;
    const double exact = w * h - (4.0 - std::numbers::pi) * r * r;
    const double area = targetArea(s, 0);
    qInfo("rounded rectangle: target area %.6f vs exact %.6f (%.3f%%)", area, exact, 100.0 * std::abs(area - exact) / exact);
    QVERIFY2(std::abs(area - exact) / exact < 0.002, qPrintable(QString::number(area)));
    undo()->undo();
    QCOMPARE(scene().shapes.size(), std::size_t(0));
    // Radius 0: a plain four-corner rectangle, as before.
    radius->setValue(0.0);
    drag(at({-0.4, -0.3}), at({0.4, 0.3}));
    QCOMPARE(scene().shapes.at(0).paths.paths.at(0).nodes.size(), std::size_t(4));
}

void TestFreehandSnap::snapperPreferences()
{
    // The order the Snapper prefers, on a scene of its own: a node, then the frame's points, then
    // guides and frame lines per coordinate, then the grid; the edited shape's own nodes are no
    // targets; off, nothing moves.
    doc::Scene sc;
    sc.settings.viewCenterX = 0.0;
    sc.settings.viewCenterY = 0.0;
    sc.settings.viewHeight = 2.0;
    sc.settings.width = 200;
    sc.settings.height = 100; // the frame spans x in [-2, 2], y in [-1, 1]
    doc::Shape a;
    a.id = 10;
    a.origin = doc::ShapeOrigin::Drawn;
    a.placement.offsetX = 0.5; // placed: the node at local (0.213, 0.377) is at (0.713, 0.377)
    geometry::BezierPath path;
    path.nodes = {geometry::PathNode{{0.213, 0.377}, {}, {}}, geometry::PathNode{{0.3, 0.377}, {}, {}}};
    a.paths.paths.push_back(path);
    sc.shapes.push_back(a);
    const auto placement = [](std::uint32_t) {
        QTransform t;
        t.translate(0.5, 0.0);
        return t;
    };
    ui::Snapper snapper;
    const double radius = 0.02;
    QCOMPARE(snapper.snap(QPointF(0.71, 0.38), sc, placement, radius).point, QPointF(0.71, 0.38)); // off
    snapper.setEnabled(true);
    snapper.addGuide(ui::Guide{Qt::Horizontal, 0.383});
    snapper.addGuide(ui::Guide{Qt::Vertical, -0.777});
    // The node wins over the guide 5 thousandths away.
    ui::Snapper::Result r = snapper.snap(QPointF(0.71, 0.38), sc, placement, radius);
    QCOMPARE(r.point, QPointF(0.713, 0.377));
    QCOMPARE(r.x, ui::Snapper::Kind::Node);
    // Not when it is the shape being edited: then the guide takes y and the grid x.
    r = snapper.snap(QPointF(0.71, 0.38), sc, placement, radius, 10u);
    QCOMPARE(r.y, ui::Snapper::Kind::Guide);
    QCOMPARE(r.x, ui::Snapper::Kind::Grid);
    QVERIFY(std::abs(r.point.y() - 0.383) < 1e-15 && std::abs(r.point.x() - 0.7) < 1e-12);
    // The vertical guide and the frame's top edge, each on its own coordinate.
    r = snapper.snap(QPointF(-0.77, 0.99), sc, placement, radius);
    QCOMPARE(r.x, ui::Snapper::Kind::Guide);
    QCOMPARE(r.y, ui::Snapper::Kind::Frame);
    QCOMPARE(r.point, QPointF(-0.777, 1.0));
    // The frame's corner is a point: both coordinates at once.
    r = snapper.snap(QPointF(1.99, -0.99), sc, placement, radius);
    QCOMPARE(r.point, QPointF(2.0, -1.0));
    QCOMPARE(r.x, ui::Snapper::Kind::Frame);
    // Nothing near: the grid, at any spacing.
    snapper.setGridSpacing(0.25);
    snapper.setGridSpacing(-1.0); // refused
    QCOMPARE(snapper.gridSpacing(), 0.25);
    r = snapper.snap(QPointF(1.13, -0.4), sc, placement, radius);
    QCOMPARE(r.point, QPointF(1.25, -0.5));
    snapper.clearGuides(Qt::Horizontal);
    QCOMPARE(snapper.guides().size(), std::size_t(1));
}

QTEST_MAIN(TestFreehandSnap)
#include "test_freehand_snap.moc"
