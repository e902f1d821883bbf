#include "help_menu.h"

#include "about_dialog.h"
#include "shortcuts_dialog.h"

#include <QAction>
#include <QCoreApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFileInfo>
#include <QMainWindow>
#include <QMessageBox>

namespace ks::ui {

namespace {

/// Where the .deb puts the guide (packaging/CMakeLists.txt), relative to the program's folder.
constexpr const char* kInstalledGuide = "../share/doc/keyswarm/README.md";

} // namespace

HelpMenu::HelpMenu(QMainWindow* window) : QMenu(tr("&Help"), window), m_window(window)
{
    setObjectName(QStringLiteral("helpMenu"));
    const auto make = [this, window](const char* name, const QString& text, const QKeySequence& key) {
        auto* a = new QAction(text, window);
        a->setObjectName(QString::fromLatin1(name));
        if (!key.isEmpty())
            a->setShortcut(key);
        window->addAction(a); // the shortcut works with the menu closed
        addAction(a);
        return a;
    };
    QAction* guide = make("actionUserGuide", tr("&User Guide"), QKeySequence::HelpContents);
    guide->setStatusTip(tr("Opens the Keyswarm user guide (tutorials, the file format, the command line)"));
    connect(guide, &QAction::triggered, this, &HelpMenu::openUserGuide);
    QAction* keys =
        make("actionKeyboardShortcuts", tr("&Keyboard Shortcuts"), QKeySequence(Qt::CTRL | Qt::Key_Slash));
    keys->setStatusTip(tr("Lists every keyboard shortcut of the editor, grouped by menu"));
    connect(keys, &QAction::triggered, this, [this] {
        // One list at a time: a second Ctrl+/ brings the open one forward.
        auto* dialog = m_window->findChild<ShortcutsDialog*>();
        if (!dialog) {
            dialog = new ShortcutsDialog(m_window);
            dialog->setAttribute(Qt::WA_DeleteOnClose);
        }
        dialog->show();
        dialog->raise();
        dialog->activateWindow();
    });
    addSeparator();
    QAction* about = make("actionAbout", tr("&About Keyswarm"), {});
    about->setMenuRole(QAction::AboutRole);
    about->setStatusTip(tr("Shows the version of Keyswarm and the licences of it and the libraries it uses"));
    connect(about, &QAction::triggered, this, [this] {
        auto* dialog = new AboutDialog(m_window);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->show();
    });
}

QUrl HelpMenu::userGuideUrl(const QString& programDir)
{
    const QDir dir(programDir.isEmpty() ? QCoreApplication::applicationDirPath() : programDir);
    const QFileInfo installed(dir.filePath(QString::fromLatin1(kInstalledGuide)));
    if (installed.isFile())
        return QUrl::fromLocalFile(installed.canonicalFilePath());
#ifdef KEYSWARM_SOURCE_DOCS
    // A build run from its tree has no installed guide: the sources' own pages.
    const QFileInfo source(QStringLiteral(KEYSWARM_SOURCE_DOCS "/README.md"));
    if (source.isFile())
        return QUrl::fromLocalFile(source.canonicalFilePath());
#endif
    return {};
}

bool HelpMenu::openUserGuide()
{
    const QUrl url = userGuideUrl();
    if (url.isEmpty()) {
        QMessageBox::information(m_window, tr("User Guide"),
                                 tr("The user guide is not installed. It is in the docs folder of the "
                                    "Keyswarm sources, and in /usr/share/doc/keyswarm with the package."));
        return false;
    }
    if (!QDesktopServices::openUrl(url)) {
        QMessageBox::information(m_window, tr("User Guide"),
                                 tr("Nothing on this desktop opens %1.").arg(url.toLocalFile()));
        return false;
    }
    return true;
}

} // namespace ks::ui
