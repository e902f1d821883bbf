#include "shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSet>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace ks::ui {

namespace {

/// "&Save As..." -> "Save As": what the menu shows, without the mnemonic and the ellipsis.
QString plain(const QAction* a)
{
    QString text = a->text();
    text.remove(QRegularExpression(QStringLiteral("&(?!&)")));
    if (text.endsWith(QStringLiteral("...")))
        text.chop(3);
    return text;
}

QString keysOf(const QAction* a)
{
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts())
        keys << k.toString(QKeySequence::NativeText);
    return keys.join(QStringLiteral(", "));
}

/// The actions with a shortcut in `menu` and its submenus, as groups named by the menu path.
void collect(const QMenu* menu, const QString& path, QList<QPair<QString, QList<QAction*>>>& groups,
             QSet<const QAction*>& seen)
{
    QList<QAction*> here;
    for (QAction* a : menu->actions()) {
        if (a->isSeparator())
            continue;
        if (a->menu())
            continue; // submenus after this menu's own rows
        if (!a->shortcuts().isEmpty() && !seen.contains(a)) {
            here.append(a);
            seen.insert(a);
        }
    }
    if (!here.isEmpty())
        groups.append({path, here});
    for (QAction* a : menu->actions())
        if (const QMenu* sub = a->menu())
            collect(sub, path + QStringLiteral(" \u203a ") + plain(sub->menuAction()), groups, seen);
}

} // namespace

ShortcutsDialog::ShortcutsDialog(QMainWindow* window) : QDialog(window), m_tree(new QTreeWidget(this))
{
    setObjectName(QStringLiteral("shortcutsDialog"));
    setWindowTitle(tr("Keyboard Shortcuts"));
    m_tree->setObjectName(QStringLiteral("shortcutsTree"));
    m_tree->setColumnCount(2);
    m_tree->setHeaderLabels({tr("Action"), tr("Shortcut")});
    m_tree->setRootIsDecorated(false);
    m_tree->setSelectionMode(QAbstractItemView::NoSelection);

    QList<QPair<QString, QList<QAction*>>> groups;
    QSet<const QAction*> seen;
    for (QAction* top : window->menuBar()->actions())
        if (const QMenu* menu = top->menu())
            collect(menu, plain(top), groups, seen);
    QList<QAction*> elsewhere;
    for (QAction* a : window->findChildren<QAction*>())
        if (!a->shortcuts().isEmpty() && !seen.contains(a) && !a->text().isEmpty()) {
            elsewhere.append(a);
            seen.insert(a);
        }
    if (!elsewhere.isEmpty())
        groups.append({tr("Elsewhere"), elsewhere});

    for (const auto& [name, actions] : groups) {
        auto* heading = new QTreeWidgetItem(m_tree, {name});
        QFont bold = heading->font(0);
        bold.setBold(true);
        heading->setFont(0, bold);
        heading->setFirstColumnSpanned(true);
        for (const QAction* a : actions) {
            auto* row = new QTreeWidgetItem(m_tree, {plain(a), keysOf(a)});
            row->setToolTip(0, a->statusTip());
        }
    }
    m_tree->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_tree->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_tree);
    layout->addWidget(buttons);
    resize(520, 640);
}

} // namespace ks::ui
