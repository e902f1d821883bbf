#pragma once

#include <QString>
#include <QStringList>

class QMainWindow;

namespace ks::ui {

/// Says what an import left out or changed (importers::SvgImport::notes: embedded pictures
/// ignored, area cut off at the viewBox, ...): one status-bar message naming the file and how many
/// notes, and a non-modal notice (a QMessageBox named "importNotice", reused by the next import)
/// listing each. Never blocks: the artist goes on editing with it open.
void showImportNotes(QMainWindow* window, const QString& file, const QStringList& notes);

} // namespace ks::ui
