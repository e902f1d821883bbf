// Ctrl+Z in an inspector field undoes the document with one keystroke: right after Enter the
// value's step is undone (the spin box's own text undo used to take the key and the step stayed),
// and a value typed without Enter is committed first, then undone, so redo brings it back.
#include "document/document.h"
#include "inspector.h"
#include "main_window.h"

#include <QDoubleSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

class TestUndoKeys : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        QStandardPaths::setTestModeEnabled(true);
    }

    void init()
    {
        m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window));
        QVERIFY(m_window->openExample(QStringLiteral("howdy")));
        m_window->inspector()->showItem(doc::ItemKind::Keyframe, 6);
        m_box = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:hold.stiffness"))->findChild<QDoubleSpinBox*>();
        QVERIFY(m_box);
        m_before = m_window->document()->scene().findKeyframe(6)->hold.stiffness;
    }

    void cleanup()
    {
        m_window->document()->undoStack()->setClean();
        delete m_window;
        m_window = nullptr;
    }

    void ctrlZRightAfterEnterUndoesTheStep()
    {
        type(QStringLiteral("150"));
        QTest::keyClick(m_box, Qt::Key_Return);
        QUndoStack* undo = m_window->document()->undoStack();
        QCOMPARE(undo->index(), 1);
        QCOMPARE(m_window->document()->scene().findKeyframe(6)->hold.stiffness, 150.0);
        QVERIFY(m_box->hasFocus());
        QTest::keyClick(m_box, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(undo->index(), 0);
        QCOMPARE(m_window->document()->scene().findKeyframe(6)->hold.stiffness, m_before);
        QCOMPARE(m_box->value(), m_before); // the field shows the document again
        QTest::keyClick(m_box, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(m_window->document()->scene().findKeyframe(6)->hold.stiffness, 150.0);
    }

    void ctrlZWhileTypingCommitsThenUndoes()
    {
        type(QStringLiteral("175"));
        QUndoStack* undo = m_window->document()->undoStack();
        QCOMPARE(undo->count(), 0); // not committed yet
        QTest::keyClick(m_box, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(undo->count(), 1);
        QCOMPARE(undo->index(), 0);
        QCOMPARE(m_window->document()->scene().findKeyframe(6)->hold.stiffness, m_before);
        undo->redo();
        QCOMPARE(m_window->document()->scene().findKeyframe(6)->hold.stiffness, 175.0);
    }

private:
    void type(const QString& value)
    {
        m_box->setFocus();
        m_box->selectAll();
        QTest::keyClicks(m_box, value);
    }

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
    QDoubleSpinBox* m_box = nullptr;
    double m_before = 0.0;
};

QTEST_MAIN(TestUndoKeys)
#include "test_undo_keys.moc"
