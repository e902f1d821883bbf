// An attribute keyframe's easing and animated targets from the inspector, with real input (issue
// 25): "Ease in" picked in the Easing combo box's list, the custom curve's handle typed in its spin
// box, the colour keyed with its key button; each checked in the saved document and undone.
#include "document/document.h"
#include "inspector.h"
#include "item_selection.h"
#include "key_button.h"
#include "main_window.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 3,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 120 },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ],
    "keyframes": [
        { "id": 6, "name": "tint", "kind": "attribute", "activation": 10, "arrival": 50,
          "attributes": { "color": [1, 0.5, 0.2, 1] } }
    ]
})";

} // namespace

class TestAttributeEasingUi : public QObject
{
    Q_OBJECT

private slots:
    void easingIsPickedTypedAndUndone();

private:
    QJsonObject savedAttributes(ui::MainWindow* window);
    void choose(ui::MainWindow* window, const QString& text);
    QTemporaryDir m_tmp;
};

QJsonObject TestAttributeEasingUi::savedAttributes(ui::MainWindow* window)
{
    const QString path = m_tmp.filePath(QStringLiteral("saved.keyswarm"));
    [&] { QVERIFY(window->saveTo(path)); }();
    QFile f(path);
    [&] { QVERIFY(f.open(QIODevice::ReadOnly)); }();
    return QJsonDocument::fromJson(f.readAll()).object()[QStringLiteral("keyframes")].toArray()[0].toObject()[QStringLiteral("attributes")].toObject();
}

// Picks `text` in the Easing combo box's list with the mouse.
void TestAttributeEasingUi::choose(ui::MainWindow* window, const QString& text)
{
    auto* field = window->inspector()->findChild<QWidget*>(QStringLiteral("field:attributes.easing.curve"));
    QVERIFY(field);
    auto* combo = field->findChild<QComboBox*>();
    QVERIFY(combo);
    const int index = combo->findText(text);
    QVERIFY2(index >= 0, qPrintable(text));
    combo->setFocus();
    combo->showPopup();
    QAbstractItemView* list = combo->view();
    QTRY_VERIFY(list->isVisible());
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(list->model()->index(index, 0)).center());
    QTRY_VERIFY(!list->isVisible());
}

void TestAttributeEasingUi::easingIsPickedTypedAndUndone()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
    const QString path = m_tmp.filePath(QStringLiteral("easing.keyswarm"));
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
    QVERIFY(!savedAttributes(&window).contains(QStringLiteral("easing")));
    // The custom curve's handles show only for the custom curve.
    QVERIFY(!window.inspector()->findChild<QWidget*>(QStringLiteral("field:attributes.easing.out")));

    choose(&window, QStringLiteral("Ease in"));
    QVERIFY2(window.inspector()->lastError().isEmpty(), qPrintable(window.inspector()->lastError()));
    QCOMPARE(undo->count(), 1);
    QCOMPARE(savedAttributes(&window)[QStringLiteral("easing")].toObject()[QStringLiteral("curve")].toString(),
             QStringLiteral("easeIn"));

    // The custom curve: its start handle's progress typed in (time, progress boxes).
    choose(&window, QStringLiteral("Bezier"));
    QCOMPARE(undo->count(), 2);
    QWidget* out = nullptr;
    QTRY_VERIFY((out = window.inspector()->findChild<QWidget*>(QStringLiteral("field:attributes.easing.out"))) && out->isVisible());
    auto* progress = out->findChild<QDoubleSpinBox*>(QStringLiteral("y"));
    QVERIFY(progress);
    progress->setFocus();
    progress->selectAll();
    QTest::keyClicks(progress, QStringLiteral("0.8"));
    QTest::keyClick(progress, Qt::Key_Return);
    QCOMPARE(undo->count(), 3);
    QJsonObject easing = savedAttributes(&window)[QStringLiteral("easing")].toObject();
    QCOMPARE(easing[QStringLiteral("curve")].toString(), QStringLiteral("bezier"));
    QCOMPARE(easing[QStringLiteral("out")].toArray()[0].toDouble(), 0.42);
    QCOMPARE(easing[QStringLiteral("out")].toArray()[1].toDouble(), 0.8);

    // The target colour has a key button (an animatable field): keying it writes an animation.
    ui::KeyButton* key = window.inspector()->keyButton(QStringLiteral("attributes.color"));
    QVERIFY(key);
    QTest::mouseClick(key, Qt::LeftButton);
    QCOMPARE(undo->count(), 4);
    const QJsonArray keys = savedAttributes(&window)[QStringLiteral("color")].toObject()[QStringLiteral("keys")].toArray();
    QCOMPARE(keys.size(), 1);
    QCOMPARE(keys[0].toObject()[QStringLiteral("value")].toArray()[1].toDouble(), 0.5);

    // Undo, one gesture at a time, back to the file's document.
    undo->undo();
    QVERIFY(savedAttributes(&window)[QStringLiteral("color")].isArray());
    undo->undo();
    QVERIFY(!savedAttributes(&window)[QStringLiteral("easing")].toObject().contains(QStringLiteral("out")));
    undo->undo();
    QCOMPARE(savedAttributes(&window)[QStringLiteral("easing")].toObject()[QStringLiteral("curve")].toString(),
             QStringLiteral("easeIn"));
    undo->undo();
    QVERIFY(!savedAttributes(&window).contains(QStringLiteral("easing")));
    undo->setClean();
}

QTEST_MAIN(TestAttributeEasingUi)
#include "test_attribute_easing.moc"
