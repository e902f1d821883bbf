#pragma once

#include <QByteArray>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTest>

#include <csignal>

/// What one run of the keyswarm binary gave back.
struct CliResult
{
    int exitCode = -1;
    bool crashed = false;
    QString out;
    QString err;
};

/// The keyswarm executable under test: tests/cli/CMakeLists.txt passes it as KEYSWARM_EXE.
inline QString keyswarmExe()
{
    return qEnvironmentVariable("KEYSWARM_EXE");
}

inline QString sourcePath(const QString& relative)
{
    return QDir(qEnvironmentVariable("KEYSWARM_SOURCE_DIR")).filePath(relative);
}

/// A bundled example document: resources/examples/<name>.keyswarm in the source tree.
inline QString example(const QString& name)
{
    return sourcePath(QStringLiteral("resources/examples/%1.keyswarm").arg(name));
}

/// Writes `bytes` as the whole file; false when it cannot.
inline bool writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

/// Copies the files of `from` (no subfolders) into a new folder `to`.
inline bool copyFolder(const QString& from, const QString& to)
{
    if (!QDir().mkpath(to))
        return false;
    for (const QString& name : QDir(from).entryList(QDir::Files))
        if (!QFile::copy(QDir(from).filePath(name), QDir(to).filePath(name)))
            return false;
    return true;
}

/// The whole file, or empty when it cannot be read.
inline QByteArray readAll(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

/// The environment keyswarm runs in: the test's, without a display or a chosen Qt platform.
inline QProcessEnvironment headlessEnvironment()
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    return env;
}

/// Runs keyswarm with `args` in `workDir` (the current folder when empty), without a display.
inline CliResult runKeyswarm(const QStringList& args, const QString& workDir = QString(),
                             int timeoutMs = 240000, const QProcessEnvironment& env = headlessEnvironment())
{
    QProcess process;
    process.setProcessEnvironment(env);
    if (!workDir.isEmpty())
        process.setWorkingDirectory(workDir);
    process.start(keyswarmExe(), args);
    CliResult result;
    if (!process.waitForStarted(30000)) {
        result.err = QStringLiteral("could not start ") + keyswarmExe();
        return result;
    }
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        result.err = QStringLiteral("timed out");
        result.crashed = true;
        return result;
    }
    result.crashed = process.exitStatus() != QProcess::NormalExit;
    result.exitCode = process.exitCode();
    result.out = QString::fromLocal8Bit(process.readAllStandardOutput());
    result.err = QString::fromLocal8Bit(process.readAllStandardError());
    return result;
}

/// Waits until the running `process` catches SIGINT (Linux: its SigCgt mask in /proc/PID/status):
/// from then on a Ctrl-C reaches keyswarm's own handler. Before that the default action would kill
/// it, and how long start-up takes (the dynamic loader resolving OpenVDB's symbols alone is tens of
/// milliseconds) depends on the machine's load, so a fixed wait races. False when the process
/// ended first or `timeoutMs` passed.
inline bool waitForInterruptHandler(const QProcess& process, int timeoutMs = 30000)
{
    QElapsedTimer timer;
    timer.start();
    const QString status = QStringLiteral("/proc/%1/status").arg(process.processId());
    while (process.state() == QProcess::Running && timer.elapsed() < timeoutMs) {
        QFile file(status);
        if (file.open(QIODevice::ReadOnly))
            for (const QByteArray& line : file.readAll().split('\n'))
                if (line.startsWith("SigCgt:")) {
                    bool ok = false;
                    const qulonglong caught = line.mid(7).trimmed().toULongLong(&ok, 16);
                    if (ok && ((caught >> (SIGINT - 1)) & 1))
                        return true;
                }
        QTest::qWait(2);
    }
    return false;
}

/// Fails the test with keyswarm's stderr when the run did not end with `code`.
#define KS_EXPECT_EXIT(result, code)                                                                         \
    do {                                                                                                     \
        if ((result).crashed || (result).exitCode != (code))                                                 \
            QFAIL(qPrintable(QStringLiteral("exit %1 (crashed: %2), expected %3; stderr: %4")                \
                                 .arg((result).exitCode)                                                     \
                                 .arg((result).crashed)                                                      \
                                 .arg(code)                                                                  \
                                 .arg((result).err)));                                                       \
    } while (false)
