#pragma once

#include <QMenu>
#include <QUrl>

class QMainWindow;

namespace ks::ui {

/// The Help menu: User Guide (F1) opens the installed guide with the desktop's viewer
/// (QDesktopServices), Keyboard Shortcuts (Ctrl+/) lists every action that has one
/// (ShortcutsDialog, made from the window's own actions), About Keyswarm (AboutDialog: version and
/// licences). Its actions are the window's, so their shortcuts work with the menu closed.
class HelpMenu : public QMenu
{
    Q_OBJECT
public:
    explicit HelpMenu(QMainWindow* window);

    /// The guide's first page: `<prefix>/share/doc/keyswarm/README.md` next to the program's
    /// `bin/` folder (where the .deb installs docs/), else the source tree's docs/README.md (a
    /// build run from its tree); empty when neither is there. `programDir` defaults to the
    /// running program's folder.
    static QUrl userGuideUrl(const QString& programDir = {});
    /// Opens userGuideUrl() with the desktop's handler; false (and a message box) when there is
    /// no guide or nothing opens it.
    bool openUserGuide();

private:
    QMainWindow* m_window;
};

} // namespace ks::ui
