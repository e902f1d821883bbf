// A keyframe's force weight as a curve (the paper's r_i schedule, issue 25), with real input:
// choosing "Curve" in the inspector starts from the weight the keyframe had (9 samples, not refused
// for having none), a point dragged on the plot changes the saved samples, the + button adds a point
// keeping the shape, and each is one undo step.
#include "curve_editor.h"
#include "document/document.h"
#include "inspector.h"
#include "item_selection.h"
#include "main_window.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 2,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 120 },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ],
    "shapes": [
        { "id": 5, "name": "square", "origin": "drawn",
          "polygons": [ { "outer": [[-0.3, -0.3], [0.3, -0.3], [0.3, 0.3], [-0.3, 0.3]] } ] }
    ],
    "keyframes": [
        { "id": 6, "name": "form", "kind": "position", "activation": 10, "arrival": 50,
          "target": { "kind": "shape", "shape": 5 } }
    ]
})";

} // namespace

class TestWeightCurve : public QObject
{
    Q_OBJECT

private slots:
    void curveIsShapedOnThePlot();

private:
    QJsonObject savedWeight(ui::MainWindow* window);
    QTemporaryDir m_tmp;
};

QJsonObject TestWeightCurve::savedWeight(ui::MainWindow* window)
{
    const QString path = m_tmp.filePath(QStringLiteral("saved.keyswarm"));
    [&] { QVERIFY(window->saveTo(path)); }();
    QFile f(path);
    [&] { QVERIFY(f.open(QIODevice::ReadOnly)); }();
    return QJsonDocument::fromJson(f.readAll()).object()[QStringLiteral("keyframes")].toArray()[0].toObject()[QStringLiteral("weight")].toObject();
}

void TestWeightCurve::curveIsShapedOnThePlot()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
    const QString path = m_tmp.filePath(QStringLiteral("weight.keyswarm"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(kScene);
    f.close();
    ui::MainWindow window(m_tmp.filePath(QStringLiteral("recovery")));
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(path));
    window.selection()->select(ui::ItemRef{doc::ItemKind::Keyframe, 6});
    QUndoStack* undo = window.document()->undoStack();

    // Choose Curve in the combo box's list with the mouse.
    auto* combo = window.inspector()->findChild<QWidget*>(QStringLiteral("field:weight.function"))->findChild<QComboBox*>();
    QVERIFY(combo);
    combo->setFocus();
    const int curveIndex = combo->findText(QStringLiteral("Curve"));
    QVERIFY(curveIndex >= 0);
    combo->showPopup();
    QAbstractItemView* list = combo->view();
    QTRY_VERIFY(list->isVisible());
    const QRect item = list->visualRect(list->model()->index(curveIndex, 0));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, item.center());
    QTRY_VERIFY(!list->isVisible());
    QCOMPARE(undo->count(), 1);
    QVERIFY2(window.inspector()->lastError().isEmpty(), qPrintable(window.inspector()->lastError()));
    QJsonObject w = savedWeight(&window);
    QCOMPARE(w[QStringLiteral("function")].toString(), QStringLiteral("curve"));
    QJsonArray samples = w[QStringLiteral("curve")].toArray();
    QCOMPARE(samples.size(), 9); // the linear weight it had: 1 -> 0
    QCOMPARE(samples[0].toDouble(), 1.0);
    QCOMPARE(samples[4].toDouble(), 0.5);
    QCOMPARE(samples[8].toDouble(), 0.0);
    const int afterChoice = undo->count();

    // Drag the middle point up on the plot.
    auto* editor = window.inspector()->findChild<ui::CurveEditor*>(QStringLiteral("field:weight.curve"));
    QVERIFY(editor);
    ui::CurvePlot* plot = editor->plot();
    QTRY_VERIFY(plot->isVisible()); // the rows were rebuilt for the curve: shown on the next events
    const QPoint from = plot->pointOf(4).toPoint();
    const QPoint to = from - QPoint(0, 20);
    QTest::mousePress(plot, Qt::LeftButton, {}, from);
    for (int i = 1; i <= 4; ++i) {
        const QPoint at = from + (to - from) * i / 4;
        QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(plot->mapToGlobal(at)), Qt::NoButton, Qt::LeftButton, {});
        QApplication::sendEvent(plot, &move);
    }
    QTest::mouseRelease(plot, Qt::LeftButton, {}, to);
    QCOMPARE(undo->count(), afterChoice + 1);
    samples = savedWeight(&window)[QStringLiteral("curve")].toArray();
    QVERIFY2(samples[4].toDouble() > 0.6, qPrintable(QString::number(samples[4].toDouble())));
    QCOMPARE(samples[3].toDouble(), 0.625);

    // One point more keeps the shape's ends.
    editor = window.inspector()->findChild<ui::CurveEditor*>(QStringLiteral("field:weight.curve"));
    QTest::mouseClick(editor->findChild<QToolButton*>(QStringLiteral("curveMore")), Qt::LeftButton);
    samples = savedWeight(&window)[QStringLiteral("curve")].toArray();
    QCOMPARE(samples.size(), 10);
    QCOMPARE(samples[0].toDouble(), 1.0);
    QCOMPARE(samples[9].toDouble(), 0.0);

    // Undo: 9 points, then the straight line, then the linear weight.
    undo->undo();
    QCOMPARE(savedWeight(&window)[QStringLiteral("curve")].toArray().size(), 9);
    undo->undo();
    QCOMPARE(savedWeight(&window)[QStringLiteral("curve")].toArray()[4].toDouble(), 0.5);
    undo->undo();
    QVERIFY(savedWeight(&window)[QStringLiteral("function")].toString() != QStringLiteral("curve"));
    undo->setClean();
}

QTEST_MAIN(TestWeightCurve)
#include "test_weight_curve.moc"
