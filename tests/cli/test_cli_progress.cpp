// The progress display of the command line: a bar with an ETA redrawn in place on a terminal,
// short plain lines otherwise.

#include "progress_reporter.h"

#include <QtTest>
#include <cstdio>

namespace {

QString readBack(std::FILE* f)
{
    std::fflush(f);
    std::rewind(f);
    QByteArray bytes;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
        bytes.append(buffer, static_cast<qsizetype>(n));
    return QString::fromLocal8Bit(bytes);
}

} // namespace

class TestCliProgress : public QObject
{
    Q_OBJECT

private slots:
    void plainLinesAtMostEveryTenPercent()
    {
        std::FILE* f = std::tmpfile();
        QVERIFY(f);
        ks::app::ProgressReporter progress(QStringLiteral("render"), f, false);
        QVERIFY(!progress.interactive());
        for (int i = 1; i <= 240; ++i)
            progress.update(i, 240, 240.0 - i);
        progress.finish(QStringLiteral("240 frames written"));
        const QString text = readBack(f);
        std::fclose(f);
        QVERIFY(!text.contains(QLatin1Char('\r')));
        const QStringList lines = text.trimmed().split(QLatin1Char('\n'));
        QCOMPARE(lines.size(), 12); // the first frame, 10 %, 20 %, ... 100 %, then the summary
        QCOMPARE(lines.front(), QStringLiteral("render: 1/240 frames (0%), ETA 3:59"));
        QCOMPARE(lines[1], QStringLiteral("render: 24/240 frames (10%), ETA 3:36"));
        QCOMPARE(lines[10], QStringLiteral("render: 240/240 frames (100%), ETA 0s"));
        QVERIFY(lines.back().startsWith(QLatin1String("render: 240 frames written (")));
    }

    void barOnATerminal()
    {
        std::FILE* f = std::tmpfile();
        QVERIFY(f);
        ks::app::ProgressReporter progress(QStringLiteral("render"), f, true);
        progress.update(5, 10, 65.0);
        progress.update(10, 10, 0.0);
        progress.finish(QStringLiteral("done"));
        const QString text = readBack(f);
        std::fclose(f);
        // The first update draws (nothing was drawn before), the last always draws.
        QVERIFY2(
            text.startsWith(QLatin1String("\rrender [###############---------------] 5/10  50% ETA 1:05")),
            qPrintable(text));
        QVERIFY(text.contains(QLatin1String("[##############################] 10/10 100% ETA 0s")));
        QVERIFY(text.contains(QLatin1String("\nrender: done (")));
    }

    void durations()
    {
        QCOMPARE(ks::app::ProgressReporter::formatDuration(0.4), QStringLiteral("0s"));
        QCOMPARE(ks::app::ProgressReporter::formatDuration(59.0), QStringLiteral("59s"));
        QCOMPARE(ks::app::ProgressReporter::formatDuration(65.0), QStringLiteral("1:05"));
        QCOMPARE(ks::app::ProgressReporter::formatDuration(3725.0), QStringLiteral("1:02:05"));
        QCOMPARE(ks::app::ProgressReporter::formatDuration(-1.0), QStringLiteral("?"));
    }
};

QTEST_GUILESS_MAIN(TestCliProgress)
#include "test_cli_progress.moc"
