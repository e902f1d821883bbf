#include "audio_command.h"
#include "command_line.h"
#include "commands.h"
#include "wedge_command.h"
#include "version.h"

#include <QGuiApplication>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>

namespace {

void printLine(std::FILE* stream, const QString& text)
{
    std::fputs(text.toLocal8Bit().constData(), stream);
    if (!text.endsWith(QLatin1Char('\n')))
        std::fputc('\n', stream);
    std::fflush(stream);
}

/// Forwards Qt's messages to stderr, except the offscreen platform's note that XDG_RUNTIME_DIR is
/// unset: it is harmless for headless commands and would bury their one-line error messages.
void messageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))
        return;
    std::fputs(qFormatLogMessage(type, context, message).toLocal8Bit().constData(), stderr);
    std::fputc('\n', stderr);
    if (type == QtFatalMsg)
        std::abort();
}

/// The headless commands' handler: their stderr is progress and at most one error line, so the
/// chatter of Qt and the libraries under it (libpng's "iCCP: known incorrect sRGB profile", QtSvg's
/// "Could not resolve property") is dropped; a critical or fatal message is still shown.
void commandMessageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (type == QtDebugMsg || type == QtInfoMsg || type == QtWarningMsg)
        return;
    messageHandler(type, context, message);
}

} // namespace

int main(int argc, char** argv)
{
    if (argc == 2 && std::strcmp(argv[1], ks::app::kProbeDisplayArgument) == 0) {
        // Aborts inside Qt when the platform cannot start; returning means the display works.
        QGuiApplication probe(argc, argv);
        return 0;
    }

    // `keyswarm wedge` parses its own options (app/wedge_command.cpp).
    if (argc >= 2 && std::strcmp(argv[1], "wedge") == 0) {
        qInstallMessageHandler(commandMessageHandler);
        return ks::app::runWedgeCommand(argc, argv);
    }

    // `keyswarm audio` too (app/audio_command.cpp).
    if (argc >= 2 && std::strcmp(argv[1], "audio") == 0) {
        qInstallMessageHandler(commandMessageHandler);
        return ks::app::runAudioCommand(argc, argv);
    }

    QStringList arguments;
    for (int i = 1; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);

    // Parse before any QGuiApplication exists: it would eat Qt's own options (-platform, ...) and
    // --help/--version must work without a display.
    ks::app::CommandLine commandLine;
    try {
        commandLine = ks::app::parseCommandLine(arguments);
    } catch (const ks::app::UsageError& e) {
        printLine(stderr, QStringLiteral("keyswarm: ") + QString::fromStdString(e.what()));
        return ks::app::kExitBadInput;
    }

    switch (commandLine.command) {
    case ks::app::Command::Help:
        printLine(stdout, ks::app::helpText(commandLine.helpTopic));
        return ks::app::kExitOk;
    case ks::app::Command::Version:
        printLine(stdout, QStringLiteral("keyswarm ") + ks::versionString());
        return ks::app::kExitOk;
    default:
        break;
    }

    qInstallMessageHandler(commandLine.command == ks::app::Command::Editor ? messageHandler
                                                                          : commandMessageHandler);
    // Headless commands never need a display: fonts and QImage only need a QGuiApplication, which
    // the offscreen platform provides everywhere. (The editor command decides for itself.)
    if (commandLine.command != ks::app::Command::Editor && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");

    try {
        return ks::app::run(commandLine, argc, argv);
    } catch (const std::exception& e) {
        printLine(stderr, QStringLiteral("keyswarm: internal error: ") + QString::fromLocal8Bit(e.what()));
        return ks::app::kExitFailure;
    }
}
