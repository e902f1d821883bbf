// The viewport previews the look at the playhead (issue 25), under Xvfb + Mesa: the exposure and
// size multiplier keyed from the inspector with real input show their value at the frame the
// playhead is on, as the export evaluates them, and a plain look edit shows at once.
#include "document/document.h"
#include "inspector.h"
#include "key_button.h"
#include "main_window.h"
#include "playback_controller.h"
#include "timeline.h"
#include "viewport.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 3,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 120 },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ]
})";

} // namespace

class TestAnimatedLook : public QObject
{
    Q_OBJECT

private slots:
    void theViewportShowsTheLookAtThePlayhead();

private:
    void goTo(int frame);
    void type(const QString& key, double value);
    ui::KeyButton* keyButton(const QString& key);

    ui::MainWindow* m_window = nullptr;
};

void TestAnimatedLook::goTo(int frame)
{
    QSpinBox* box = m_window->timeline()->frameBox();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(frame));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(m_window->timeline()->currentFrame(), frame);
    QTRY_COMPARE(m_window->playback()->currentFrame(), frame);
    QTRY_COMPARE(m_window->inspector()->currentFrame(), frame);
}

void TestAnimatedLook::type(const QString& key, double value)
{
    auto* editor = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:") + key);
    QVERIFY2(editor, qPrintable(key));
    auto* box = editor->findChild<QDoubleSpinBox*>();
    QVERIFY(box);
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(value));
    QTest::keyClick(box, Qt::Key_Return);
}

ui::KeyButton* TestAnimatedLook::keyButton(const QString& key)
{
    return m_window->inspector()->keyButton(key);
}

void TestAnimatedLook::theViewportShowsTheLookAtThePlayhead()
{
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("look.keyswarm"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(kScene);
    f.close();
    ui::MainWindow window(tmp.filePath(QStringLiteral("recovery")));
    m_window = &window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(path));
    window.playback()->pause();
    ui::Viewport* viewport = window.viewport();
    QVERIFY(viewport);
    window.inspector()->showItem(doc::ItemKind::Settings, 0);
    QUndoStack* undo = window.document()->undoStack();
    const int start = undo->count();

    // A plain look edit shows at once (it does not rebuild the simulation).
    goTo(0);
    type(QStringLiteral("look.exposure"), 2);
    QCOMPARE(viewport->renderSettings().exposure, 2.0f);

    // Key the exposure 2 at frame 0 and 0.5 at frame 60, the size multiplier 1 at 0 and 3 at 60.
    QVERIFY(keyButton(QStringLiteral("look.exposure")));
    QTest::mouseClick(keyButton(QStringLiteral("look.exposure")), Qt::LeftButton);
    QTest::mouseClick(keyButton(QStringLiteral("look.sizeMultiplier")), Qt::LeftButton);
    goTo(60);
    type(QStringLiteral("look.exposure"), 0.5);
    type(QStringLiteral("look.sizeMultiplier"), 3);
    QCOMPARE(undo->count(), start + 5);
    QCOMPARE(keyButton(QStringLiteral("look.exposure"))->state(), ui::KeyState::OnKey);
    // On the key at the playhead: the viewport shows the key's value.
    QCOMPARE(viewport->renderSettings().exposure, 0.5f);
    QCOMPARE(viewport->renderSettings().sizeMultiplier, 3.0f);

    // Moving the playhead evaluates the curves there: frame 30 is halfway.
    goTo(30);
    QCOMPARE(viewport->renderSettings().exposure, 1.25f);
    QCOMPARE(viewport->renderSettings().sizeMultiplier, 2.0f);
    goTo(0);
    QCOMPARE(viewport->renderSettings().exposure, 2.0f);
    QCOMPARE(viewport->renderSettings().sizeMultiplier, 1.0f);
    // Past the last key: its value. The arrow keys on the timeline move the playhead too.
    goTo(100);
    QCOMPARE(viewport->renderSettings().exposure, 0.5f);
    goTo(15);
    window.timeline()->setFocus();
    QTest::keyClick(window.timeline(), Qt::Key_Right);
    QTRY_COMPARE(window.playback()->currentFrame(), 16);
    QCOMPARE(viewport->renderSettings().exposure, static_cast<float>(2.0 - 1.5 * 16.0 / 60.0));

    // Undoing the keys brings back the plain look, shown at once.
    undo->setIndex(start + 1);
    QCOMPARE(viewport->renderSettings().exposure, 2.0f);
    QCOMPARE(viewport->renderSettings().sizeMultiplier, 1.0f);
    undo->setIndex(start);
    QCOMPARE(viewport->renderSettings().exposure, 1.0f);
    undo->setClean();
    m_window = nullptr;
}

QTEST_MAIN(TestAnimatedLook)
#include "test_animated_look.moc"
