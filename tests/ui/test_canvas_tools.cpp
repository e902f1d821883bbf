// Issue 26's drawing tools with real mouse and key events on the real canvas, each checked in the
// saved document: the pen draws a heart of two cubic segments whose target has the curve's
// analytic area; the ellipse tool makes four exact arcs; node editing inserts a node exactly on
// the curve (double-click), moves nodes with their handles, bends a smooth node's handles in line,
// box-selects and deletes nodes, toggles corner/smooth; every gesture is one undo step.
#include "canvas_test.h"
#include "canvas_tools/node_tool.h"
#include "canvas_tools/pen_tool.h"
#include "document/document.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "geometry/bezier_path.h"
#include "main_window.h"
#include "playback_controller.h"

#include <QFile>
#include <QMenuBar>
#include <QToolBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace ks;

namespace {

/// Twice the area enclosed by a closed cubic path, exactly: 1/2 ∮ x dy - y dx has a degree-5
/// polynomial integrand on each segment, which 3-point Gauss-Legendre integrates exactly.
double analyticArea(const geometry::BezierPath& path)
{
    const double w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    const double x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
    double area = 0.0;
    for (int i = 0; i < geometry::segmentCount(path); ++i) {
        const geometry::CubicSegment s = geometry::segment(path, i);
        for (int k = 0; k < 3; ++k) {
            const double t = 0.5 * (x[k] + 1.0);
            const double u = 1.0 - t;
            const geometry::Point p = geometry::pointAt(s, t);
            const geometry::Point d =
                3.0 * u * u * (s.p1 - s.p0) + 6.0 * u * t * (s.p2 - s.p1) + 3.0 * t * t * (s.p3 - s.p2);
            area += 0.5 * w[k] * 0.5 * (p.x() * d.y() - p.y() * d.x());
        }
    }
    return std::abs(area);
}

} // namespace

class TestCanvasTools : public testing::CanvasTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void init() { openWindow(); }
    void cleanup() { closeWindow(); }
    void penDrawsAHeart();
    void penKeys();
    void ellipseIsFourArcs();
    void nodeEditing();
    void penAndNodesFromTheDrawMenuAndToolbar();
};

void TestCanvasTools::penDrawsAHeart()
{
    // The Pen tool from its shortcut, as a user picks it.
    QTest::keyClick(m_window, Qt::Key_N);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Pen);
    const geometry::Point a{0.0, 0.25}, aIn{-0.6, 0.65}, aOut{0.6, 0.65};
    const geometry::Point b{0.0, -0.4}, bIn{0.65, 0.1}, bOut{-0.65, 0.1};
    const int steps = undo()->count();
    // A smooth node at the notch: the drag pulls its out handle.
    drag(at(a), at(aOut));
    // At the tip a cusp: drag out the mirror of the wanted in handle, then Alt moves the out
    // handle alone.
    QTest::mousePress(canvas()->viewport(), Qt::LeftButton, {}, at(b));
    dragTo(at(b) + QPoint(-10, -10));
    dragTo(at(2.0 * b - bIn));
    dragTo(at(bOut), Qt::AltModifier);
    QTest::mouseRelease(canvas()->viewport(), Qt::LeftButton, Qt::AltModifier, at(bOut));
    QCOMPARE(scene().shapes.size(), std::size_t(0)); // still drawing, nothing in the document yet
    // Close on the first node; the Alt-drag there points its in handle, leaving the out handle.
    drag(at(a), at(2.0 * a - aIn), Qt::AltModifier);
    QCOMPARE(undo()->count(), steps + 1); // the whole path is one undo step
    QCOMPARE(scene().shapes.size(), std::size_t(1));

    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    const geometry::BezierShape& paths = s.shapes[0].paths;
    QCOMPARE(paths.paths.size(), std::size_t(1));
    const geometry::BezierPath& heart = paths.paths[0];
    QVERIFY(heart.closed);
    QCOMPARE(heart.nodes.size(), std::size_t(2));
    QCOMPARE(geometry::segmentCount(heart), 2);
    // Where the pointer was, within two pixels.
    const double px = 2.0 * unitsPerPixel();
    const auto near = [&](const std::optional<geometry::Point>& p, const geometry::Point& want) {
        return p && (*p - want).norm() < px;
    };
    QVERIFY(near(heart.nodes[0].p, a) && near(heart.nodes[0].in, aIn) && near(heart.nodes[0].out, aOut));
    QVERIFY(near(heart.nodes[1].p, b) && near(heart.nodes[1].in, bIn) && near(heart.nodes[1].out, bOut));
    // The target the particles form has the curve's own area, within 0.5%.
    const double exact = analyticArea(heart);
    const double target = geometry::area(doc::resolveShape(s, 0, QDir::current()).shape);
    QVERIFY2(std::abs(target - exact) / exact < 0.005, qPrintable(QStringLiteral("%1 vs %2").arg(target).arg(exact)));
    QVERIFY(exact > 0.3);
    qInfo("heart: target area %.6f, analytic %.6f, relative difference %.2e", target, exact,
          std::abs(target - exact) / exact);

    if (const QByteArray dir = qgetenv("KEYSWARM_SHOT_DIR"); !dir.isEmpty()) // to look at it
        canvas()->grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/pen_heart.png"));
    undo()->undo();
    QCOMPARE(scene().shapes.size(), std::size_t(0));
}

void TestCanvasTools::penKeys()
{
    canvas()->setTool(ui::Canvas::Tool::Pen);
    auto* pen = dynamic_cast<ui::PenTool*>(canvas()->activeTool());
    QVERIFY(pen);
    for (const geometry::Point& p : {geometry::Point{-0.5, 0.0}, geometry::Point{0.0, 0.3}, geometry::Point{0.5, 0.0}})
        QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(p));
    QCOMPARE(pen->draft().nodes.size(), std::size_t(3));
    // Clicks are corners.
    QVERIFY(!pen->draft().nodes[1].in && !pen->draft().nodes[1].out);
    QTest::keyClick(canvas(), Qt::Key_Backspace);
    QCOMPARE(pen->draft().nodes.size(), std::size_t(2));
    // Shift keeps the next node on a 45° ray from the last one.
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ShiftModifier, at({0.4, 0.35}));
    const geometry::Point d = pen->draft().nodes[2].p - pen->draft().nodes[1].p;
    QVERIFY2(std::abs(std::abs(d.x()) - std::abs(d.y())) < 1e-9 || std::abs(d.y()) < 1e-9 || std::abs(d.x()) < 1e-9,
             qPrintable(QStringLiteral("%1 %2").arg(d.x()).arg(d.y())));
    // Escape drops the path (nothing in the document), a second Escape goes back to Select.
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QCOMPARE(pen->draft().nodes.size(), std::size_t(0));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Pen);
    QCOMPARE(scene().shapes.size(), std::size_t(0));
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    // Enter finishes an open path; a double-click too.
    canvas()->setTool(ui::Canvas::Tool::Pen);
    for (const geometry::Point& p : {geometry::Point{-0.5, 0.0}, geometry::Point{0.0, 0.3}, geometry::Point{0.5, 0.0}})
        QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(p));
    QTest::keyClick(canvas(), Qt::Key_Return);
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    QVERIFY(!scene().shapes[0].paths.paths[0].closed);
    QCOMPARE(scene().shapes[0].paths.paths[0].nodes.size(), std::size_t(3));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at({-0.5, -0.5}));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at({0.0, -0.7}));
    QTest::mouseDClick(canvas()->viewport(), Qt::LeftButton, {}, at({0.0, -0.7}));
    QCOMPARE(scene().shapes.size(), std::size_t(2));
    QCOMPARE(scene().shapes[1].paths.paths[0].nodes.size(), std::size_t(2));
    QVERIFY(!scene().shapes[1].paths.paths[0].closed);
}

void TestCanvasTools::ellipseIsFourArcs()
{
    QTest::keyClick(m_window, Qt::Key_E);
    drag(at({-0.4, -0.3}), at({0.4, 0.3}));
    const doc::Scene s = saved();
    QCOMPARE(s.shapes.size(), std::size_t(1));
    const geometry::BezierPath& e = s.shapes[0].paths.paths.at(0);
    QCOMPARE(e.nodes.size(), std::size_t(4));
    for (const auto& n : e.nodes)
        QVERIFY(n.in && n.out);
    const double rx = 0.4, ry = 0.3, px = unitsPerPixel();
    const double area = geometry::area(doc::resolveShape(s, 0, QDir::current()).shape);
    QVERIFY2(std::abs(area - M_PI * rx * ry) < 2.0 * M_PI * 0.4 * px, qPrintable(QString::number(area)));
}

void TestCanvasTools::nodeEditing()
{
    QTest::keyClick(m_window, Qt::Key_E);
    drag(at({-0.4, -0.3}), at({0.4, 0.3}));
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    const std::uint32_t id = scene().shapes[0].id;
    QTest::keyClick(m_window, Qt::Key_A);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Nodes);
    auto* tool = dynamic_cast<ui::NodeTool*>(canvas()->activeTool());
    QVERIFY(tool);
    QCOMPARE(canvas()->selectedShape(), std::optional<std::uint32_t>(id));
    const auto path = [&] { return scene().findShape(id)->paths.paths.at(0); };
    const geometry::BezierPath original = path();

    // Double-click on the curve halfway along segment 0: a node exactly there, the curve unchanged.
    int steps = undo()->count();
    const geometry::Point mid = geometry::pointAt(geometry::segment(original, 0), 0.5);
    QTest::mouseDClick(canvas()->viewport(), Qt::LeftButton, {}, at(mid));
    QCOMPARE(undo()->count(), steps + 1);
    QCOMPARE(path().nodes.size(), std::size_t(5));
    QVERIFY((path().nodes[1].p - mid).norm() < 2.0 * unitsPerPixel());
    QVERIFY(geometry::nearestOnPath(original, path().nodes[1].p).distance < 1e-9);
    for (int i = 0; i < geometry::segmentCount(path()); ++i) {
        for (double t : {0.1, 0.37, 0.8})
            QVERIFY(geometry::nearestOnPath(original, geometry::pointAt(geometry::segment(path(), i), t)).distance < 1e-7);
    }
    QCOMPARE(tool->selectedNodes(), (std::set<ui::NodeTool::NodeRef>{{0, 1}}));
    if (const QByteArray dir = qgetenv("KEYSWARM_SHOT_DIR"); !dir.isEmpty())
        canvas()->grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/node_insert.png"));
    undo()->undo();
    QCOMPARE(path(), original);
    undo()->redo();

    // Drag node 0 (right end) by 30 px to the right: it moves with its handles, one undo step.
    steps = undo()->count();
    const geometry::PathNode before = path().nodes[0];
    drag(at(before.p), at(before.p) + QPoint(30, 0));
    QCOMPARE(undo()->count(), steps + 1);
    const geometry::PathNode after = path().nodes[0];
    QVERIFY(std::abs(after.p.x() - before.p.x() - 30 * unitsPerPixel()) < 2 * unitsPerPixel());
    QVERIFY((*after.out - *before.out - (after.p - before.p)).norm() < 1e-9);
    QVERIFY((*after.in - *before.in - (after.p - before.p)).norm() < 1e-9);

    // Drag the out handle of the smooth node 2 (top): the in handle turns to stay in line.
    steps = undo()->count();
    const geometry::PathNode top = path().nodes[2];
    drag(at(*top.out), at(*top.out) + QPoint(0, -25));
    QCOMPARE(undo()->count(), steps + 1);
    const geometry::PathNode bent = path().nodes[2];
    const geometry::Point din = *bent.in - bent.p, dout = *bent.out - bent.p;
    QVERIFY(std::abs(din.x() * dout.y() - din.y() * dout.x()) < 1e-9);
    QVERIFY(din.dot(dout) < 0.0);
    QVERIFY(std::abs(din.norm() - (*top.in - top.p).norm()) < 1e-9);
    // With Alt the handle breaks: the other one stays.
    drag(at(*bent.out), at(*bent.out) + QPoint(15, 15), Qt::AltModifier);
    QCOMPARE(*path().nodes[2].in, *bent.in);

    // Corner, then smooth again: C drops the handles of the selected node, S puts them back in line.
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(path().nodes[3].p));
    QCOMPARE(tool->selectedNodes(), (std::set<ui::NodeTool::NodeRef>{{0, 3}}));
    steps = undo()->count();
    QTest::keyClick(canvas(), Qt::Key_C);
    QVERIFY(!path().nodes[3].in && !path().nodes[3].out);
    QTest::keyClick(canvas(), Qt::Key_S);
    QVERIFY(path().nodes[3].in && path().nodes[3].out);
    QCOMPARE(undo()->count(), steps + 2);

    // A rubber band around the two lower-left nodes (3 and 4), then Delete: one undo step.
    const geometry::Point n3 = path().nodes[3].p, n4 = path().nodes[4].p;
    const geometry::Point lo = n3.cwiseMin(n4) - geometry::Point(0.05, 0.05);
    const geometry::Point hi = n3.cwiseMax(n4) + geometry::Point(0.05, 0.05);
    drag(at(lo), at(hi));
    QCOMPARE(tool->selectedNodes(), (std::set<ui::NodeTool::NodeRef>{{0, 3}, {0, 4}}));
    steps = undo()->count();
    QTest::keyClick(canvas(), Qt::Key_Delete);
    QCOMPARE(undo()->count(), steps + 1);
    QCOMPARE(path().nodes.size(), std::size_t(3));
    QCOMPARE(scene().shapes.size(), std::size_t(1)); // the shape stays: only its nodes went

    // The saved document has the edited paths; undo walks every gesture back to the ellipse.
    const doc::Scene s = saved();
    QCOMPARE(s.shapes[0].paths.paths[0], path());
    while (undo()->count() > 0 && scene().findShape(id) && scene().findShape(id)->paths.paths[0] != original)
        undo()->undo();
    QCOMPARE(path(), original);
}

QTEST_MAIN(TestCanvasTools)
void TestCanvasTools::penAndNodesFromTheDrawMenuAndToolbar()
{
    // Draw > Pen, clicked through the menu bar, draws a path into the document.
    QMenuBar* bar = m_window->menuBar();
    QMenu* draw = nullptr;
    for (QAction* a : bar->actions())
        if (a->menu() && a->text() == QStringLiteral("&Draw"))
            draw = a->menu();
    QVERIFY(draw);
    QAction* pen = m_window->action(QStringLiteral("actionToolPen"));
    QAction* nodes = m_window->action(QStringLiteral("actionToolNodes"));
    QVERIFY(pen && nodes && draw->actions().contains(pen) && draw->actions().contains(nodes));
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(draw->menuAction()).center());
    QTRY_VERIFY(draw->isVisible());
    QTest::mouseClick(draw, Qt::LeftButton, {}, draw->actionGeometry(pen).center());
    QTRY_VERIFY(!draw->isVisible());
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Pen);
    for (const geometry::Point& p : {geometry::Point{-0.5, 0.0}, geometry::Point{0.0, 0.4}, geometry::Point{0.5, 0.0}})
        QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(p));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at({-0.5, 0.0})); // the first node closes it
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    QVERIFY(scene().shapes[0].paths.paths[0].closed);
    QCOMPARE(scene().shapes[0].paths.paths[0].nodes.size(), std::size_t(3));

    // Edit Nodes from the Draw toolbar's button.
    auto* toolbar = m_window->findChild<QToolBar*>(QStringLiteral("DrawToolBar"));
    QVERIFY(toolbar);
    QWidget* button = toolbar->widgetForAction(nodes);
    QVERIFY(button && button->isVisible());
    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Nodes);
}

#include "test_canvas_tools.moc"
