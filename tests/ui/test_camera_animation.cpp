// Animating the render camera in the real editor with real input (issue 25): the camera's position
// is keyed at two frames with the inspector's key button and an edit at the second frame
// (auto-key), eased in the Graph Editor with a preset, and the saved document, read back and
// exported, puts the camera where the eased curve says at a middle frame. Each gesture is one undo
// step, and undoing each is checked in the saved file.
#include "document/document.h"
#include "document/export_request.h"
#include "document/scene_reader.h"
#include "graph_editor/graph_editor.h"
#include "graph_editor/graph_view.h"
#include "inspector.h"
#include "key_button.h"
#include "main_window.h"
#include "timeline.h"
#include "timeline_test.h"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSpinBox>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 3,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 120,
                  "camera": { "position": [-2, 0, 6], "target": [0, 0, 0] } },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ]
})";

} // namespace

class TestCameraAnimation : public testing::TimelineTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void cleanup() { closeWindow(); }
    void theCameraPositionIsKeyedAndEased();

private:
    void goTo(int frame);
    void typeEyeX(double value);
    QJsonValue savedPosition();
};

void TestCameraAnimation::goTo(int frame)
{
    QSpinBox* box = m_timeline->frameBox();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(frame));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(m_timeline->currentFrame(), frame);
    QTRY_COMPARE(m_window->inspector()->currentFrame(), frame);
}

void TestCameraAnimation::typeEyeX(double value)
{
    auto* editor = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:camera.position"));
    QVERIFY(editor);
    const QList<QDoubleSpinBox*> boxes = editor->findChildren<QDoubleSpinBox*>();
    QCOMPARE(boxes.size(), 3);
    QDoubleSpinBox* x = boxes[0];
    x->setFocus();
    x->selectAll();
    QTest::keyClicks(x, QString::number(value));
    QTest::keyClick(x, Qt::Key_Return);
}

QJsonValue TestCameraAnimation::savedPosition()
{
    return saved()[QStringLiteral("settings")]
        .toObject()[QStringLiteral("camera")]
        .toObject()[QStringLiteral("position")];
}

void TestCameraAnimation::theCameraPositionIsKeyedAndEased()
{
    openWindow(kScene, QStringLiteral("camera.keyswarm"));
    if (QTest::currentTestFailed())
        return;
    m_window->inspector()->showItem(doc::ItemKind::Settings, 0);
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();

    // Key the eye where it is at frame 0, then move it to x = 2 at frame 60: two keys.
    goTo(0);
    ui::KeyButton* key = m_window->inspector()->keyButton(QStringLiteral("camera.position"));
    QVERIFY(key);
    QCOMPARE(key->state(), ui::KeyState::Plain);
    QTest::mouseClick(key, Qt::LeftButton);
    QCOMPARE(undo->count(), start + 1);
    goTo(60);
    QCOMPARE(m_window->inspector()->keyButton(QStringLiteral("camera.position"))->state(),
             ui::KeyState::Animated);
    typeEyeX(2);
    QCOMPARE(undo->count(), start + 2);
    QCOMPARE(m_window->inspector()->keyButton(QStringLiteral("camera.position"))->state(),
             ui::KeyState::OnKey);
    QJsonArray keys = savedPosition().toObject()[QStringLiteral("keys")].toArray();
    QCOMPARE(keys.size(), 2);
    QCOMPARE(keys[0].toObject()[QStringLiteral("value")].toArray(), (QJsonArray{-2, 0, 6}));
    QCOMPARE(keys[1].toObject()[QStringLiteral("frame")].toDouble(), 60.0);
    QCOMPARE(keys[1].toObject()[QStringLiteral("value")].toArray(), (QJsonArray{2, 0, 6}));

    // Ease In-Out on the first key in the Graph Editor: one step, a Bézier with flat handles.
    QDockWidget* dock = m_window->graphDock();
    dock->show();
    dock->raise();
    ui::GraphEditor* graph = m_window->graphEditor();
    ui::GraphView* view = graph->view();
    QTRY_VERIFY(view->isVisible());
    QCOMPARE(graph->kind(), doc::ItemKind::Settings);
    QCOMPARE(view->channels().size(), 1);
    view->resize(std::max(view->width(), 600), std::max(view->height(), 300));
    view->setFocus();
    QTest::keyClick(view, Qt::Key_F); // frame all
    const ui::GraphKeyRef first{0, 0, 0};
    QTest::mouseClick(view, Qt::LeftButton, {}, view->keyPoint(first).toPoint());
    QCOMPARE(view->selection().size(), 1);
    QTest::mouseClick(graph->presetButton(ui::Easing::EaseInOut), Qt::LeftButton);
    QCOMPARE(undo->count(), start + 3);
    keys = savedPosition().toObject()[QStringLiteral("keys")].toArray();
    const QJsonObject k0 = keys[0].toObject();
    QCOMPARE(k0[QStringLiteral("interpolation")].toString(), QStringLiteral("bezier"));
    QCOMPARE(k0[QStringLiteral("out")].toArray()[0].toDouble(), 0.42 * 60);
    QCOMPARE(keys[1].toObject()[QStringLiteral("in")].toArray()[0].toDouble(), -0.42 * 60);

    // The saved document's camera at frame 15, as an export evaluates it: the eased curve, which
    // is slower off the first key than the straight line (x = -1 there).
    const QString file = m_tmp.filePath(QStringLiteral("saved.keyswarm"));
    QVERIFY(m_window->saveTo(file));
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const doc::Scene scene = doc::SceneReader::read(f.readAll());
    doc::ExportRequest request;
    request.outputDir = m_tmp.filePath(QStringLiteral("unused"));
    const render::Camera3D at15 = *doc::exportDefOf(scene, request).cameraAt(15).view3d;
    sim::Animation eased;
    eased.components = 3;
    eased.keys.resize(2);
    eased.keys[0].value = {-2, 0, 6};
    eased.keys[0].interpolation = sim::Interpolation::Bezier;
    eased.keys[0].out.time = 0.42 * 60;
    eased.keys[1].time = 60;
    eased.keys[1].value = {2, 0, 6};
    eased.keys[1].in.time = -0.42 * 60;
    QCOMPARE(at15.position.x(), eased.evaluate(15)[0]);
    QVERIFY2(at15.position.x() < -1.2, qPrintable(QString::number(at15.position.x())));
    QCOMPARE(at15.target, Eigen::Vector3d(0, 0, 0));

    // Undo each: the preset, the auto-key, the key; the file is what was opened.
    undo->undo();
    QVERIFY(!savedPosition().toObject()[QStringLiteral("keys")].toArray()[0].toObject().contains(
        QStringLiteral("interpolation")));
    undo->undo();
    QCOMPARE(savedPosition().toObject()[QStringLiteral("keys")].toArray().size(), 1);
    undo->undo();
    QCOMPARE(savedPosition().toArray(), (QJsonArray{-2, 0, 6}));
}

QTEST_MAIN(TestCameraAnimation)
#include "test_camera_animation.moc"
