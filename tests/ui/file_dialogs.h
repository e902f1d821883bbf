#pragma once

// Answering the editor's file dialogs in real-input tests (QFileDialog's own widget dialog, as
// offscreen and Xvfb runs show it). A test arms an answer, then clicks what opens the dialog.

#include <QApplication>
#include <QFileDialog>
#include <QLineEdit>
#include <QTimer>

#include <functional>

namespace ks::testing {

/// Gives the next file dialog to `answer` once it shows, and again every 20 ms while it stays
/// open: a dialog still loading its folder can ignore a first answer, and one answer only would
/// leave it up for good.
inline void answerNextFileDialog(std::function<void(QFileDialog*)> answer)
{
    QTimer::singleShot(20, [answer] {
        if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
            answer(dialog);
            if (!dialog->isVisible())
                return;
        }
        answerNextFileDialog(answer);
    });
}

/// Chooses `path` as a user does: typed into the file name box (selectFile() alone selects nothing
/// while the dialog's folder model is still loading the folder it shows), then Open.
inline void chooseInFileDialog(QFileDialog* dialog, const QString& path)
{
    dialog->selectFile(path);
    if (auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit")))
        name->setText(path);
    static_cast<QDialog*>(dialog)->accept();
}

} // namespace ks::testing
