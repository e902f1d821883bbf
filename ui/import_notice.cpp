#include "import_notice.h"

#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

namespace ks::ui {

void showImportNotes(QMainWindow* window, const QString& file, const QStringList& notes)
{
    if (notes.isEmpty())
        return;
    const QString count = notes.size() == 1 ? QMainWindow::tr("1 note") : QMainWindow::tr("%1 notes").arg(notes.size());
    window->statusBar()->showMessage(
        QMainWindow::tr("Imported %1 with %2: %3").arg(file, count, notes.join(QStringLiteral("; "))), 15000);
    auto* box = window->findChild<QMessageBox*>(QStringLiteral("importNotice"));
    if (!box) {
        box = new QMessageBox(window);
        box->setObjectName(QStringLiteral("importNotice"));
        box->setIcon(QMessageBox::Information);
        box->setWindowTitle(QMainWindow::tr("Import notes"));
        box->setStandardButtons(QMessageBox::Close);
        box->setWindowModality(Qt::NonModal);
        box->setModal(false);
    }
    box->setText(QMainWindow::tr("%1 was imported; some of it is not in the shape:").arg(file));
    QString list;
    for (const QString& note : notes)
        list += QStringLiteral("\u2022 ") + note + QLatin1Char('\n');
    box->setInformativeText(list.trimmed());
    box->show(); // show(), not exec(): the editor stays usable
    box->raise();
}

} // namespace ks::ui
