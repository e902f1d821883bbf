#include "editor_app.h"

#include "main_window.h"
#include "viewport.h"

#include <QApplication>
#include <QSurfaceFormat>
#include <QTimer>

namespace ks::ui {

void prepareEditorEnvironment()
{
    QSurfaceFormat::setDefaultFormat(Viewport::requestedFormat());
    // Share contexts between top-level windows so a re-docked viewport keeps its GL resources.
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
}

int runEditor(int argc, char** argv, const QString& file)
{
    prepareEditorEnvironment();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("keyswarm"));
    QApplication::setOrganizationName(QStringLiteral("Keyswarm"));
    QApplication::setApplicationDisplayName(QStringLiteral("Keyswarm"));
    QApplication::setDesktopFileName(QStringLiteral("org.keyswarm.Keyswarm"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/keyswarm.svg")));

    MainWindow window;
    window.showWithLayout();
    if (file.isEmpty())
        window.openStartupDocument();
    else if (!window.openFile(file))
        window.openDefaultScene();
    // After the window is up, so the question has a parent to sit on.
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    return app.exec();
}

} // namespace ks::ui
