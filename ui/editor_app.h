#pragma once

#include <QString>

namespace ks::ui {

/// Runs the editor: creates the QApplication (with the GL 3.3 default surface format, which must
/// be set before it exists), shows the main window on `file` (when empty: the last document, or
/// on a fresh machine the default "howdy" scene, already playing), offers crash recovery, and returns the
/// exit code. The caller must not have created a Q*Application.
int runEditor(int argc, char** argv, const QString& file = {});

/// Sets the process-wide defaults the editor needs before any Q*Application exists.
void prepareEditorEnvironment();

} // namespace ks::ui
