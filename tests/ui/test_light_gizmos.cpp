// Issue 24: the look's lights on the canvas. A point light's bulb dragged with the mouse moves the
// light by the drag in scene units (z kept); a directional light's arrow head dragged turns its
// direction in the canvas plane (z kept, unit length); each drag is one undo step, checked in the
// document the editor's own Save writes. View > Light Gizmos hides them (a press then reaches the
// tools underneath).
#include "canvas_test.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <cmath>

using namespace ks;

class TestLightGizmos : public testing::CanvasTest
{
    Q_OBJECT

    void setLights()
    {
        doc::Scene s = scene();
        s.settings.shading = render::Shading::Volumetric;
        render::Light point;
        point.kind = render::LightKind::Point;
        point.position = {0.3, 0.2, 1.5};
        render::Light sun;
        sun.kind = render::LightKind::Directional;
        sun.direction = Eigen::Vector3d(-2.0, 0.0, -1.0).normalized();
        s.settings.lights = {point, sun};
        m_window->document()->resetScene(s);
        QCOMPARE(undo()->count(), 0);
    }

    QPoint handleAt(std::size_t light) const
    {
        const auto h = canvas()->lightGizmos().handle(light);
        return h ? canvas()->toWidget(*h) : QPoint(-1, -1);
    }

private slots:
    void initTestCase() { prepare(); }
    void init()
    {
        openWindow();
        setLights();
    }
    void cleanup() { closeWindow(); }

    void draggingABulbMovesThePointLightInOneUndoStep()
    {
        const QPoint from = handleAt(0);
        QVERIFY(canvas()->viewport()->rect().contains(from));
        const QPoint to = from + QPoint(60, -40); // right and up on screen
        drag(from, to);
        QCOMPARE(undo()->count(), 1);
        // The inspector shows the scene's look with the lights' rows, following the drag.
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        auto* x = m_window->findChild<QDoubleSpinBox*>(QStringLiteral("lightVector:0:0"));
        QVERIFY(x);
        QCOMPARE(x->value(), std::round(scene().settings.lights[0].position.x() * 1000.0) / 1000.0);
        const doc::Scene s = saved();
        QCOMPARE(s.settings.lights.size(), std::size_t(2));
        const Eigen::Vector3d moved = s.settings.lights[0].position;
        const double px = unitsPerPixel();
        QVERIFY2(std::abs(moved.x() - (0.3 + 60 * px)) <= px, qPrintable(QString::number(moved.x())));
        QVERIFY2(std::abs(moved.y() - (0.2 + 40 * px)) <= px, qPrintable(QString::number(moved.y())));
        QCOMPARE(moved.z(), 1.5);
        QCOMPARE(s.settings.lights[1], scene().settings.lights[1]); // the other light is untouched

        undo()->undo();
        QCOMPARE(saved().settings.lights[0].position, Eigen::Vector3d(0.3, 0.2, 1.5));
    }

    void draggingAnArrowHeadTurnsTheDirectionalLight()
    {
        const auto tail = canvas()->lightGizmos().arrowTail(1);
        QVERIFY(tail);
        const QPoint head = handleAt(1);
        QVERIFY(canvas()->viewport()->rect().contains(head));
        // Turn it to point straight down on screen: the head dragged below the tail.
        const QPoint tailPx = canvas()->toWidget(*tail);
        const int length = std::abs(head.x() - tailPx.x());
        const QPoint to = tailPx + QPoint(0, length);
        drag(head, to);
        QCOMPARE(undo()->count(), 1);
        const doc::Scene s = saved();
        const Eigen::Vector3d d = s.settings.lights[1].direction;
        const Eigen::Vector3d before = Eigen::Vector3d(-2.0, 0.0, -1.0).normalized();
        QVERIFY2(std::abs(d.x()) < 0.02, qPrintable(QString::number(d.x())));
        QVERIFY2(d.y() < 0.0, qPrintable(QString::number(d.y())));
        QVERIFY(std::abs(d.z() - before.z()) < 1e-9); // z kept
        QVERIFY(std::abs(d.norm() - 1.0) < 1e-9);     // unit length
        QCOMPARE(s.settings.lights[0], scene().settings.lights[0]);

        undo()->undo();
        const Eigen::Vector3d back = saved().settings.lights[1].direction;
        QVERIFY((back - before).norm() < 1e-9);
    }

    void hiddenGizmosLetThePressThrough()
    {
        QAction* toggle = m_window->findChild<QAction*>(QStringLiteral("actionLightGizmos"));
        QVERIFY(toggle);
        QVERIFY(toggle->isChecked());
        const QPoint from = handleAt(0);
        toggle->trigger();
        QVERIFY(!canvas()->lightGizmos().handle(0));
        drag(from, from + QPoint(60, -40));
        QCOMPARE(saved().settings.lights[0].position, Eigen::Vector3d(0.3, 0.2, 1.5));
        toggle->trigger();
        QVERIFY(canvas()->lightGizmos().handle(0));
    }
};

QTEST_MAIN(TestLightGizmos)
#include "test_light_gizmos.moc"
