// The editor's chrome at ordinary window sizes, as an artist (or a checker) first sees it:
// * the status bar: no two visible widgets overlap, and a long message is elided ("…") in the room
//   left of them, never drawn under them, at 1024x640 and 1280x720;
// * the toolbars: every toolbar action and widget is on screen at 1280x720 (nothing behind a
//   toolbar's extension arrow), and no two commands in the menus and toolbars share a name (the
//   canvas tool "Draw Ball Source" and Add > Source > "Add Ball Source" were both "Ball Source");
// * SVG import notes: File > Import SVG... of tests/data/svg_notes.svg (an embedded picture, a disc
//   past the viewBox) adds the shape and says what was left out, in the status bar and in a
//   non-modal notice (tests/cli/test_cli_svg_notes.cpp checks the command line says it too).
#include "document/document.h"
#include "file_dialogs.h"
#include "main_window.h"
#include "playback_controller.h"
#include "status_bar.h"

#include <QApplication>
#include <QFileDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSizeGrip>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QWidgetAction>
#include <QUndoStack>
#include <QtTest>


using namespace ks;

namespace {

QString sourcePath(const QString& relative)
{
    return QDir(qEnvironmentVariable("KEYSWARM_SOURCE_DIR")).filePath(relative);
}

/// The visible widgets laid out in the status bar (its size grip aside).
QList<QWidget*> visibleChildren(QStatusBar* bar)
{
    QList<QWidget*> out;
    for (QWidget* w : bar->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
        if (w->isVisible() && !w->isWindow() && !qobject_cast<QSizeGrip*>(w))
            out << w;
    return out;
}

QString plain(QString text)
{
    text.replace(QLatin1String("&&"), QStringLiteral("\x01"));
    text.remove(QLatin1Char('&'));
    text.replace(QStringLiteral("\x01"), QStringLiteral("&"));
    return text.trimmed();
}

/// Every menu reachable from the menu bar, submenus included.
void collectMenus(QMenu* menu, QList<QMenu*>& out)
{
    out << menu;
    for (QAction* a : menu->actions())
        if (a->menu())
            collectMenus(a->menu(), out);
}

} // namespace

class TestEditorChrome : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;

    void open(int width, int height)
    {
        m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
        m_window->resize(width, height);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        m_window->playback()->pause();
        QTRY_COMPARE(m_window->width(), width);
    }

    void checkStatusBar(int width, int height)
    {
        open(width, height);
        QStatusBar* bar = m_window->statusBar();
        auto* status = qobject_cast<ui::StatusBar*>(bar);
        QVERIFY(status);
        // Everything it can show at once: the frame latency, the cache, its two boxes, the
        // playback-behind label (shown while playing slower than the scene), and a long message.
        auto* behind = bar->findChild<QLabel*>(QStringLiteral("playbackLabel"));
        QVERIFY(behind);
        behind->setText(QStringLiteral("slower than real time: 12 of 30 fps"));
        behind->show();
        auto* latency = bar->findChild<QLabel*>(QStringLiteral("latencyLabel"));
        QVERIFY(latency);
        latency->setText(QStringLiteral("frame in 120 ms"));
        const QString message = QStringLiteral(
            "3D view: middle-drag or Ctrl+left-drag to orbit, drag or Shift+middle-drag to pan, wheel to zoom; "
            "Ctrl+wheel changes the field of view and F frames the particles");
        bar->showMessage(message);
        QTRY_VERIFY(bar->currentMessage() == message);
        QApplication::processEvents();
        QTest::qWait(50);

        const QList<QWidget*> shown = visibleChildren(bar);
        // The live playback figure keeps its place; the checkpoint settings give way first.
        QVERIFY(behind->isVisible());
        if (width <= 1024)
            QVERIFY(status->folded().contains(bar->findChild<QWidget*>(QStringLiteral("cacheInterval"))));
        for (QWidget* w : shown) {
            QVERIFY2(bar->rect().contains(w->geometry()),
                     qPrintable(QStringLiteral("%1 at %2..%3 of %4").arg(w->objectName()).arg(w->x()).arg(w->geometry().right()).arg(bar->width())));
            // Not squeezed under its own text either.
            QVERIFY2(w->width() >= w->minimumSizeHint().width(),
                     qPrintable(QStringLiteral("%1 is %2 px of %3").arg(w->objectName()).arg(w->width()).arg(w->minimumSizeHint().width())));
        }
        for (int i = 0; i < shown.size(); ++i)
            for (int j = i + 1; j < shown.size(); ++j)
                QVERIFY2(!shown[i]->geometry().intersects(shown[j]->geometry()),
                         qPrintable(shown[i]->objectName() + QStringLiteral(" overlaps ") + shown[j]->objectName()));

        // The message: elided in the room left of the widgets, with a gap, never under them.
        const QRect room = status->messageRect();
        QVERIFY2(room.width() >= width / 4, qPrintable(QString::number(room.width())));
        for (QWidget* w : shown)
            QVERIFY2(room.right() < w->x() - 4, qPrintable(w->objectName()));
        const QString drawn = status->shownMessage();
        QVERIFY(drawn != message);
        QVERIFY2(drawn.endsWith(QChar(0x2026)), qPrintable(drawn));
        QVERIFY(message.startsWith(drawn.chopped(1)));
        QVERIFY(status->fontMetrics().horizontalAdvance(drawn) <= room.width());
        QCOMPARE(bar->toolTip(), message); // the whole of it on hover

        // A short one is shown whole.
        bar->showMessage(QStringLiteral("Saved howdy.keyswarm"));
        QCOMPARE(status->shownMessage(), QStringLiteral("Saved howdy.keyswarm"));
        bar->clearMessage();
        QCOMPARE(status->shownMessage(), QString());
        // What gave way to the message is back; nothing was hidden that had not to be.
        QVERIFY(status->folded().isEmpty());
        for (const char* name : {"latencyLabel", "cacheLabel", "cacheInterval", "cacheBudget", "playbackLabel"})
            QVERIFY2(bar->findChild<QWidget*>(QString::fromLatin1(name))->isVisible(), name);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        QStandardPaths::setTestModeEnabled(true);
    }

    void cleanup()
    {
        if (m_window) {
            m_window->playback()->pause();
            m_window->document()->undoStack()->setClean();
            delete m_window;
            m_window = nullptr;
        }
    }

    void statusBarAt1024() { checkStatusBar(1024, 640); }

    void aFullCacheStillFitsAt1024()
    {
        // Over budget the cache label and the interval box grow long ("thinned to every 10
        // frames: the budget is full"); with no message the widgets still fit side by side.
        open(1024, 640);
        QStatusBar* bar = m_window->statusBar();
        auto* status = qobject_cast<ui::StatusBar*>(bar);
        QVERIFY(status);
        bar->findChild<QLabel*>(QStringLiteral("playbackLabel"))->setText(QStringLiteral("slower than real time: 12 of 30 fps"));
        bar->findChild<QLabel*>(QStringLiteral("playbackLabel"))->show();
        bar->findChild<QLabel*>(QStringLiteral("cacheLabel"))
            ->setText(QStringLiteral("cache: 37 checkpoints, 511.2 MB of 512.0 MB (thinned to every 10 frames: the budget is full)"));
        bar->findChild<QSpinBox*>(QStringLiteral("cacheInterval"))->setSuffix(QStringLiteral(" frames (now 10: budget full)"));
        QTest::qWait(50);
        QApplication::processEvents();
        QCOMPARE(m_window->width(), 1024); // the window was not pushed wider by the bar's minimum
        QCOMPARE(bar->width(), 1024);
        const QList<QWidget*> shown = visibleChildren(bar);
        QVERIFY(!shown.isEmpty());
        for (QWidget* w : shown) {
            QVERIFY2(bar->rect().contains(w->geometry()), qPrintable(w->objectName()));
            QVERIFY2(w->width() >= w->minimumSizeHint().width(), qPrintable(w->objectName()));
        }
        for (int i = 0; i < shown.size(); ++i)
            for (int j = i + 1; j < shown.size(); ++j)
                QVERIFY2(!shown[i]->geometry().intersects(shown[j]->geometry()),
                         qPrintable(shown[i]->objectName() + QStringLiteral(" overlaps ") + shown[j]->objectName()));
        QVERIFY(bar->findChild<QLabel*>(QStringLiteral("cacheLabel"))->isVisible()); // the thinning is said
    }
    void statusBarAt1280() { checkStatusBar(1280, 720); }

    void everyToolbarActionFitsAt1280()
    {
        open(1280, 720);
        QApplication::processEvents();
        QTest::qWait(50);
        const QList<QToolBar*> bars = m_window->findChildren<QToolBar*>();
        for (QToolBar* bar : bars)
            qInfo("%s at %d,%d: %d px wide, wants %d", qPrintable(bar->objectName()), bar->x(), bar->y(), bar->width(),
                  bar->sizeHint().width());
        QVERIFY(bars.size() >= 4);
        for (QToolBar* bar : bars) {
            if (!bar->isVisible())
                continue;
            auto* extension = bar->findChild<QToolButton*>(QStringLiteral("qt_toolbar_ext_button"));
            QVERIFY2(!extension || !extension->isVisible(),
                     qPrintable(QStringLiteral("%1 overflows: %2 px wide, wants %3").arg(bar->objectName()).arg(bar->width()).arg(bar->sizeHint().width())));
            for (QAction* a : bar->actions()) {
                if (!a->isVisible() || a->isSeparator())
                    continue;
                QWidget* w = bar->widgetForAction(a);
                QVERIFY2(w && w->isVisible(), qPrintable(bar->objectName() + QStringLiteral(": ") + a->text()));
                QVERIFY2(bar->rect().contains(w->geometry()), qPrintable(bar->objectName() + QStringLiteral(": ") + a->text()));
                const QRect onWindow(w->mapTo(m_window, QPoint(0, 0)), w->size());
                QVERIFY2(m_window->rect().contains(onWindow), qPrintable(a->text()));
            }
        }
    }

    void commandNamesAreUnique()
    {
        open(1280, 720);
        // Every command of the menus and toolbars (submenus' titles aside) by its plain text.
        QList<QMenu*> menus;
        for (QAction* a : m_window->menuBar()->actions())
            if (a->menu())
                collectMenus(a->menu(), menus);
        QHash<QString, QAction*> byText;
        QStringList clashes;
        const auto visit = [&](const QString& context, const QList<QAction*>& actions, bool iconText) {
            QSet<QString> here;
            for (QAction* a : actions) {
                if (a->isSeparator() || a->menu() || !a->isVisible() || qobject_cast<QWidgetAction*>(a))
                    continue;
                const QString text = plain(iconText ? a->iconText() : a->text());
                if (text.isEmpty())
                    continue;
                if (here.contains(text))
                    clashes << context + QStringLiteral(": \"") + text + QStringLiteral("\" twice");
                here.insert(text);
                const QString name = plain(a->text());
                if (QAction* other = byText.value(name); other && other != a)
                    clashes << QStringLiteral("\"%1\": %2 and %3").arg(name, other->objectName(), a->objectName());
                byText.insert(name, a);
            }
        };
        for (QMenu* menu : menus)
            visit(plain(menu->title()), menu->actions(), false);
        // The toolbars of one row read as one strip: their buttons' texts must differ too.
        QList<QAction*> strip;
        for (QToolBar* bar : m_window->findChildren<QToolBar*>()) {
            visit(bar->objectName(), bar->actions(), true);
            strip += bar->actions();
        }
        visit(QStringLiteral("toolbars"), strip, true);
        QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join(QLatin1Char('\n'))));
        // The two ball sources are told apart, and keep their object names and shortcut.
        auto* tool = m_window->findChild<QAction*>(QStringLiteral("actionToolSourceBall"));
        auto* add = m_window->findChild<QAction*>(QStringLiteral("actionAddSourceBall"));
        QVERIFY(tool && add);
        QCOMPARE(plain(tool->text()), QStringLiteral("Draw Ball Source"));
        QCOMPARE(plain(add->text()), QStringLiteral("Add Ball Source"));
        QCOMPARE(tool->shortcut(), QKeySequence(Qt::Key_B));
    }

    void importSvgSaysWhatWasLeftOut()
    {
        open(1280, 720);
        const int shapesBefore = int(m_window->document()->scene().shapes.size());
        const QString file = sourcePath(QStringLiteral("tests/data/svg_notes.svg"));
        testing::answerNextFileDialog([file](QFileDialog* dialog) { testing::chooseInFileDialog(dialog, file); });
        auto* import = m_window->findChild<QAction*>(QStringLiteral("actionImportSvg"));
        QVERIFY(import);
        import->trigger();
        // The document got the shape.
        QTRY_COMPARE(int(m_window->document()->scene().shapes.size()), shapesBefore + 1);
        QCOMPARE(QString::fromStdString(m_window->document()->scene().shapes.back().name), QStringLiteral("svg_notes"));
        // The status bar says so, and a notice that does not block lists each note.
        const QString said = m_window->statusBar()->currentMessage();
        QVERIFY2(said.contains(QStringLiteral("svg_notes.svg")) && said.contains(QStringLiteral("2 notes")), qPrintable(said));
        auto* notice = m_window->findChild<QMessageBox*>(QStringLiteral("importNotice"));
        QVERIFY(notice);
        QTRY_VERIFY(notice->isVisible());
        QVERIFY(!notice->isModal());
        QCOMPARE(notice->windowModality(), Qt::NonModal);
        QVERIFY(QApplication::activeModalWidget() == nullptr);
        const QString text = notice->text() + QLatin1Char('\n') + notice->informativeText();
        QVERIFY2(text.contains(QStringLiteral("1 embedded image(s) ignored")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("area outside the viewBox cut off")), qPrintable(text));
        // The editor still takes input while it is up: undo removes the shape.
        m_window->document()->undoStack()->undo();
        QCOMPARE(int(m_window->document()->scene().shapes.size()), shapesBefore);
    }

    void aCleanSvgHasNoNotice()
    {
        open(1280, 720);
        const QString file = sourcePath(QStringLiteral("tests/data/overlapping_blobs.svg"));
        const int shapesBefore = int(m_window->document()->scene().shapes.size());
        testing::answerNextFileDialog([file](QFileDialog* dialog) { testing::chooseInFileDialog(dialog, file); });
        m_window->findChild<QAction*>(QStringLiteral("actionImportSvg"))->trigger();
        QTRY_COMPARE(int(m_window->document()->scene().shapes.size()), shapesBefore + 1);
        auto* notice = m_window->findChild<QMessageBox*>(QStringLiteral("importNotice"));
        QVERIFY(!notice || !notice->isVisible());
    }
};

QTEST_MAIN(TestEditorChrome)
#include "test_editor_chrome.moc"
