// Help and words (issue 23): the Help menu (the user guide it opens, the shortcut list made from
// the actions, About), every menu and toolbar action saying what it does, the inspector wide enough
// for its rows, and the names the editor gives: drawn shapes by kind and number, copies numbered,
// keyframes following their shape's rename. Real keys and clicks on the real window; the document
// is what is checked.

#include "about_dialog.h"
#include "authoring_fixture.h"
#include "canvas.h"
#include "document/document.h"
#include "document/fields/item_fields.h"
#include "help_menu.h"
#include "inspector.h"
#include "item_selection.h"
#include "main_window.h"
#include "shortcuts_dialog.h"
#include "version.h"

#include <QDesktopServices>
#include <QDockWidget>
#include <QFormLayout>
#include <QLineEdit>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QWidgetAction>
#include <QtTest>

using namespace ks;

/// Stands in for the desktop's browser: QDesktopServices hands it the URLs it would open.
class UrlCatcher : public QObject
{
    Q_OBJECT
public:
    QList<QUrl> urls;
public slots:
    void open(const QUrl& url) { urls.append(url); }
};

class TestWords : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void userGuideOpensTheInstalledDocs();
    void shortcutListIsMadeFromTheActions();
    void aboutShowsTheVersionAndTheLicences();
    void everyMenuActionSaysWhatItDoes();
    void inspectorRowsFitBesideTheScrollBar();
    void drawnShapesAreNamedByKindAndNumber();
    void aKeyframeFollowsItsShapesRename();

private:
    const doc::Scene& scene() const { return m_window->document()->scene(); }
    QUndoStack* undo() const { return m_window->document()->undoStack(); }
    /// Every action of the menu bar's menus, submenus included (not separators, not submenus).
    QList<QAction*> menuActions() const;

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
};

namespace {

QString plain(const QAction* a)
{
    QString text = a->text();
    text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
    if (text.endsWith(QStringLiteral("...")))
        text.chop(3);
    return text;
}

void collect(const QMenu* menu, QList<QAction*>& out)
{
    for (QAction* a : menu->actions()) {
        if (a->isSeparator())
            continue;
        if (a->menu())
            collect(a->menu(), out);
        else
            out.append(a);
    }
}

} // namespace

void TestWords::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
}

void TestWords::init()
{
    m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
    m_window->resize(1400, 900); // the editor's default size (editor_app.cpp)
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    m_window->document()->resetScene(testing::authoringScene());
}

void TestWords::cleanup()
{
    undo()->setClean();
    delete m_window;
    m_window = nullptr;
}

QList<QAction*> TestWords::menuActions() const
{
    QList<QAction*> out;
    for (QAction* top : m_window->menuBar()->actions())
        if (top->menu())
            collect(top->menu(), out);
    return out;
}

void TestWords::userGuideOpensTheInstalledDocs()
{
    // The Help menu sits last, with its three entries.
    const QList<QAction*> tops = m_window->menuBar()->actions();
    QVERIFY(!tops.isEmpty() && tops.back()->menu());
    QCOMPARE(plain(tops.back()), QStringLiteral("Help"));
    QStringList entries;
    for (QAction* a : tops.back()->menu()->actions())
        if (!a->isSeparator())
            entries << plain(a);
    QCOMPARE(entries, (QStringList{"User Guide", "Keyboard Shortcuts", "About Keyswarm"}));

    // F1, with no browser launched: the handler gets the URL the desktop would open. A build run
    // from its tree has no installed guide, so it is the sources' docs/README.md.
    UrlCatcher catcher;
    QDesktopServices::setUrlHandler(QStringLiteral("file"), &catcher, "open");
    QTest::keyClick(m_window, Qt::Key_F1);
    QDesktopServices::unsetUrlHandler(QStringLiteral("file"));
    QCOMPARE(catcher.urls.size(), 1);
    const QString source = QFileInfo(qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/docs/README.md"))
                               .canonicalFilePath();
    QVERIFY(!source.isEmpty());
    QCOMPARE(catcher.urls.front(), QUrl::fromLocalFile(source));

    // Installed: <prefix>/bin/keyswarm opens <prefix>/share/doc/keyswarm/README.md (packaging/).
    QTemporaryDir prefix;
    QVERIFY(QDir(prefix.path()).mkpath(QStringLiteral("bin")));
    QVERIFY(QDir(prefix.path()).mkpath(QStringLiteral("share/doc/keyswarm")));
    QFile page(prefix.filePath(QStringLiteral("share/doc/keyswarm/README.md")));
    QVERIFY(page.open(QIODevice::WriteOnly));
    page.write("# Keyswarm user guide\n");
    page.close();
    QCOMPARE(ui::HelpMenu::userGuideUrl(prefix.filePath(QStringLiteral("bin"))),
             QUrl::fromLocalFile(QFileInfo(page.fileName()).canonicalFilePath()));
}

void TestWords::shortcutListIsMadeFromTheActions()
{
    // An action nobody listed by hand: the list is made from the actions, so it is there too.
    auto* extra = new QAction(QStringLiteral("Spin the &Wheel"), m_window);
    extra->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_J));
    m_window->addAction(extra);

    QTest::keyClick(m_window, Qt::Key_Slash, Qt::ControlModifier);
    ui::ShortcutsDialog* dialog = nullptr;
    QTRY_VERIFY((dialog = m_window->findChild<ui::ShortcutsDialog*>()) && dialog->isVisible());
    QTreeWidget* tree = dialog->tree();
    QHash<QString, QString> listed; // action -> shortcuts
    QStringList groups;
    for (int i = 0; i < tree->topLevelItemCount(); ++i) {
        const QTreeWidgetItem* row = tree->topLevelItem(i);
        if (row->text(1).isEmpty())
            groups << row->text(0);
        else
            listed.insert(row->text(0), row->text(1));
    }
    int withKeys = 0;
    for (QAction* a : m_window->findChildren<QAction*>()) {
        if (a->shortcuts().isEmpty() || a->text().isEmpty())
            continue;
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        QVERIFY2(listed.value(plain(a)) == keys.join(QStringLiteral(", ")),
                 qPrintable(QStringLiteral("%1 (%2) is not listed as such: \"%3\"")
                                .arg(plain(a), keys.join(QStringLiteral(", ")), listed.value(plain(a)))));
        ++withKeys;
    }
    QVERIFY(withKeys > 30);
    // Grouped by menu, in the menu bar's order; what no menu holds comes last.
    QVERIFY2(groups.indexOf(QStringLiteral("File")) == 0, qPrintable(groups.join(QStringLiteral(", "))));
    QVERIFY(groups.indexOf(QStringLiteral("Edit")) > 0);
    QVERIFY(groups.indexOf(QStringLiteral("Help")) > groups.indexOf(QStringLiteral("Playback")));
    QCOMPARE(groups.back(), QStringLiteral("Elsewhere"));
    QCOMPARE(listed.value(QStringLiteral("Spin the Wheel")),
             QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_J).toString(QKeySequence::NativeText));
    QCOMPARE(listed.value(QStringLiteral("Keyboard Shortcuts")),
             QKeySequence(Qt::CTRL | Qt::Key_Slash).toString(QKeySequence::NativeText));
    dialog->close();
}

void TestWords::aboutShowsTheVersionAndTheLicences()
{
    m_window->action(QStringLiteral("actionAbout"))->trigger();
    ui::AboutDialog* about = nullptr;
    QTRY_VERIFY((about = m_window->findChild<ui::AboutDialog*>()) && about->isVisible());
    QVERIFY2(about->summary().contains(QStringLiteral("Keyswarm ") + versionString()), qPrintable(about->summary()));
    const QString text = about->licences();
    // Keyswarm's own licence is LICENSE, word for word.
    QFile license(qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/LICENSE"));
    QVERIFY(license.open(QIODevice::ReadOnly));
    const QString mit = QString::fromUtf8(license.readAll()).simplified();
    QVERIFY2(text.simplified().contains(mit), "the About box does not hold LICENSE");
    QVERIFY(mit.startsWith(QStringLiteral("MIT License")));
    for (const char* library : {"Qt ", "CGAL", "Eigen", "OpenEXR", "OpenVDB", "oneTBB", "zlib"})
        QVERIFY2(text.contains(QLatin1String(library)), library);
    QVERIFY(text.contains(QStringLiteral("GNU GPL v3")) && text.contains(QStringLiteral("Mozilla Public License 2.0")));
    about->close();
}

void TestWords::everyMenuActionSaysWhatItDoes()
{
    // The status bar says what an action does while the pointer is on it; a toolbar button's
    // tooltip says it with the shortcut. Never the action's text again.
    QStringList wrong;
    QList<QAction*> all = menuActions();
    for (QToolBar* bar : m_window->findChildren<QToolBar*>())
        for (QAction* a : bar->actions())
            if (!a->isSeparator() && !qobject_cast<QWidgetAction*>(a))
                all.append(a);
    for (QAction* a : all) {
        const QString tip = a->statusTip();
        if (tip.isEmpty() || tip.compare(plain(a), Qt::CaseInsensitive) == 0)
            wrong << plain(a) + QStringLiteral(" (") + a->objectName() + QLatin1Char(')');
        else if (!a->toolTip().startsWith(tip))
            wrong << plain(a) + QStringLiteral(": tooltip \"") + a->toolTip() + QLatin1Char('"');
    }
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join(QStringLiteral("; "))));
    QVERIFY(all.size() > 60);
    QAction* save = m_window->action(QStringLiteral("actionSave"));
    QVERIFY(save->toolTip().endsWith(QStringLiteral("(%1)").arg(save->shortcut().toString(QKeySequence::NativeText))));
}

void TestWords::inspectorRowsFitBesideTheScrollBar()
{
    // At the default window size, every row's editor lies fully inside the scroll area's viewport
    // (nothing under the vertical scroll bar or past the dock's edge), for every kind of item with
    // every section open.
    doc::Scene s = testing::authoringScene();
    s.keyframes.front().kind = sim::KeyframeKind::Position;
    s.keyframes.front().target.shape = 3;
    s.keyframes.front().plausibility.enabled = true;
    m_window->document()->resetScene(s);
    ui::Inspector* inspector = m_window->inspector();
    auto* scroll = inspector->findChild<QScrollArea*>();
    QVERIFY(scroll);
    int checked = 0;
    const std::pair<doc::ItemKind, std::uint32_t> items[] = {
        {doc::ItemKind::Settings, 0}, {doc::ItemKind::Source, 1}, {doc::ItemKind::Force, 2},
        {doc::ItemKind::Shape, 3},    {doc::ItemKind::Keyframe, 4}, {doc::ItemKind::Keyframe, 5},
        {doc::ItemKind::Obstacle, 6}, {doc::ItemKind::Source, 7}};
    for (const auto& [kind, id] : items) {
        m_window->selection()->select(ui::ItemRef{kind, id});
        if (kind == doc::ItemKind::Settings)
            inspector->showItem(kind, id);
        QApplication::processEvents();
        for (QToolButton* heading : inspector->sectionHeadings())
            if (!heading->isChecked())
                QTest::mouseClick(heading, Qt::LeftButton);
        QApplication::processEvents();
        QWidget* viewport = scroll->viewport();
        QVERIFY(scroll->verticalScrollBar()->isVisible() || scroll->widget()->height() <= viewport->height());
        for (QWidget* row : scroll->widget()->findChildren<QWidget*>()) {
            if (!row->objectName().startsWith(QStringLiteral("field:")) || !row->isVisibleTo(scroll->widget()))
                continue;
            const QRect r(row->mapTo(viewport, QPoint(0, 0)), row->size());
            QVERIFY2(r.left() >= 0 && r.right() < viewport->width(),
                     qPrintable(QStringLiteral("%1 of %2: x %3-%4, viewport %5 wide")
                                    .arg(row->objectName(), doc::itemPath(scene(), kind, id))
                                    .arg(r.left()).arg(r.right()).arg(viewport->width())));
            // Its own widgets too (the third box of a vector row).
            for (QWidget* part : row->findChildren<QWidget*>())
                if (part->isVisibleTo(row)) {
                    const QRect p(part->mapTo(viewport, QPoint(0, 0)), part->size());
                    QVERIFY2(p.right() < viewport->width(),
                             qPrintable(row->objectName() + QStringLiteral(" part ") + part->objectName()));
                }
            ++checked;
        }
    }
    QVERIFY(checked > 60);
}

void TestWords::drawnShapesAreNamedByKindAndNumber()
{
    ui::Canvas* canvas = m_window->canvas();
    QWidget* view = canvas->viewport();
    const auto tool = [&](const char* name) { m_window->action(QString::fromLatin1(name))->trigger(); };
    const auto dragOn = [&](QPointF a, QPointF b) { testing::drag(view, canvas->toWidget(a), canvas->toWidget(b)); };
    tool("actionToolRectangle");
    dragOn({-0.9, 0.5}, {-0.7, 0.7});
    tool("actionToolRectangle");
    dragOn({-0.6, 0.5}, {-0.4, 0.7});
    tool("actionToolEllipse");
    dragOn({-0.3, 0.5}, {-0.1, 0.7});
    tool("actionToolPolygon");
    for (const QPointF& p : {QPointF(0.0, 0.5), QPointF(0.2, 0.5), QPointF(0.1, 0.7)})
        QTest::mouseClick(view, Qt::LeftButton, {}, canvas->toWidget(p));
    QTest::keyClick(canvas, Qt::Key_Return);
    tool("actionToolText");
    QTest::mouseClick(view, Qt::LeftButton, {}, canvas->toWidget(QPointF(0.5, -0.6)));
    tool("actionToolText");
    QTest::mouseClick(view, Qt::LeftButton, {}, canvas->toWidget(QPointF(0.5, -0.8)));
    QStringList names;
    for (const doc::Shape& s : scene().shapes)
        names << QString::fromStdString(s.name);
    QCOMPARE(names, (QStringList{"square", "rectangle 1", "rectangle 2", "ellipse 1", "polygon 1", "text 1",
                                 "text 2"}));
    // A number freed by a deletion is given again, so names stay short.
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Shape, scene().shapes[1].id});
    m_window->action(QStringLiteral("actionDelete"))->trigger();
    tool("actionToolRectangle");
    dragOn({-0.9, -0.5}, {-0.7, -0.3});
    QCOMPARE(scene().shapes.back().name, std::string("rectangle 1"));
}

void TestWords::aKeyframeFollowsItsShapesRename()
{
    // K on the selected square makes "form square"; renaming the square in the inspector renames
    // it, in the same undo step.
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Shape, 3});
    m_window->action(QStringLiteral("actionAddKeyframe"))->trigger();
    const doc::Keyframe& made = scene().keyframes.back();
    QCOMPARE(made.name, std::string("form square"));
    const std::uint32_t keyframe = made.id;
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Shape, 3});
    QApplication::processEvents();
    ui::Inspector* inspector = m_window->inspector();
    QCOMPARE(inspector->itemId(), 3u);
    auto* name = inspector->findChild<QWidget*>(QStringLiteral("field:name"))->findChild<QLineEdit*>();
    QVERIFY(name);
    const int steps = undo()->count();
    name->setFocus();
    name->selectAll();
    QTest::keyClicks(name, QStringLiteral("logo"));
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(undo()->count(), steps + 1);
    QCOMPARE(scene().findShape(3)->name, std::string("logo"));
    QCOMPARE(scene().findKeyframe(keyframe)->name, std::string("form logo"));
    QCOMPARE(scene().sources[1].def.name, std::string("fill")); // named by hand: kept
    undo()->undo();
    QCOMPARE(scene().findShape(3)->name, std::string("square"));
    QCOMPARE(scene().findKeyframe(keyframe)->name, std::string("form square"));
}

QTEST_MAIN(TestWords)
#include "test_words.moc"
