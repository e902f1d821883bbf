// The user guide against the program: the --help blocks in docs/command-line.md are the binary's
// own output, the documents under docs/examples load, and every picture or page the guide links
// to exists.

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

namespace {

QString sourcePath(const QString& relative)
{
    return QDir(qEnvironmentVariable("KEYSWARM_SOURCE_DIR")).filePath(relative);
}

QString readText(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return QString();
    return QString::fromUtf8(file.readAll());
}

struct Output
{
    int exitCode = -1;
    QString out;
    QString err;
};

Output runKeyswarm(const QStringList& args)
{
    QProcess process;
    process.start(qEnvironmentVariable("KEYSWARM_EXE"), args);
    Output result;
    if (!process.waitForStarted(30000) || !process.waitForFinished(120000) ||
        process.exitStatus() != QProcess::NormalExit)
        return result;
    result.exitCode = process.exitCode();
    result.out = QString::fromLocal8Bit(process.readAllStandardOutput());
    result.err = QString::fromLocal8Bit(process.readAllStandardError());
    return result;
}

/// The ```text block right after the heading `heading` in `markdown`; empty when there is none.
QString fencedBlockAfter(const QString& markdown, const QString& heading)
{
    const qsizetype at = markdown.indexOf(QLatin1Char('\n') + heading + QLatin1Char('\n'));
    if (at < 0)
        return QString();
    static const QRegularExpression block(QStringLiteral("\\A\\s*```text\\n(.*?)```"),
                                          QRegularExpression::DotMatchesEverythingOption);
    const QRegularExpressionMatch m = block.match(markdown.mid(at + heading.size() + 2));
    return m.hasMatch() ? m.captured(1) : QString();
}

QStringList guidePages()
{
    QStringList pages{sourcePath(QStringLiteral("README.md"))};
    const QDir docs(sourcePath(QStringLiteral("docs")));
    for (const QString& name : docs.entryList({QStringLiteral("*.md")}, QDir::Files, QDir::Name))
        pages << docs.filePath(name);
    return pages;
}

} // namespace

class TestUserGuide : public QObject
{
    Q_OBJECT

private slots:
    void helpBlocksAreTheProgramsOwnOutput_data()
    {
        QTest::addColumn<QString>("command");
        QTest::newRow("keyswarm") << QString();
        QTest::newRow("render") << QStringLiteral("render");
        QTest::newRow("quick") << QStringLiteral("quick");
        QTest::newRow("validate") << QStringLiteral("validate");
        QTest::newRow("farm") << QStringLiteral("farm");
        QTest::newRow("wedge") << QStringLiteral("wedge");
        QTest::newRow("audio") << QStringLiteral("audio");
    }

    void helpBlocksAreTheProgramsOwnOutput()
    {
        QFETCH(QString, command);
        const QString guide = readText(sourcePath(QStringLiteral("docs/command-line.md")));
        QVERIFY2(!guide.isEmpty(), "docs/command-line.md is missing");
        const QString spelled =
            command.isEmpty() ? QStringLiteral("keyswarm") : QStringLiteral("keyswarm ") + command;
        const QString documented = fencedBlockAfter(guide, QStringLiteral("## `%1 --help`").arg(spelled));
        QVERIFY2(!documented.isEmpty(),
                 qPrintable(QStringLiteral("no ```text block under '## `%1 --help`'").arg(spelled)));

        QStringList args;
        if (!command.isEmpty())
            args << command;
        args << QStringLiteral("--help");
        const Output help = runKeyswarm(args);
        QCOMPARE(help.exitCode, 0);
        // Compared line by line so a failure shows the first line that differs.
        const QStringList expected = help.out.trimmed().split(QLatin1Char('\n'));
        const QStringList actual = documented.trimmed().split(QLatin1Char('\n'));
        for (qsizetype i = 0; i < std::min(expected.size(), actual.size()); ++i)
            QCOMPARE(actual[i], expected[i]);
        QCOMPARE(actual.size(), expected.size());
    }

    void guideExamplesLoad()
    {
        const QDir examples(sourcePath(QStringLiteral("docs/examples")));
        const QStringList documents = examples.entryList({QStringLiteral("*.keyswarm")}, QDir::Files);
        QVERIFY(!documents.isEmpty());
        for (const QString& name : documents) {
            const Output validated = runKeyswarm({QStringLiteral("validate"), examples.filePath(name)});
            QVERIFY2(validated.exitCode == 0,
                     qPrintable(name + QStringLiteral(": ") + validated.out + validated.err));
        }
    }

    void linkedFilesExist()
    {
        // Relative links and images: [text](path) and ![alt](path), without a scheme or an anchor-only
        // target.
        static const QRegularExpression link(QStringLiteral("\\]\\(([^)\\s#]+)(#[^)]*)?\\)"));
        int checked = 0;
        for (const QString& page : guidePages()) {
            const QString text = readText(page);
            QRegularExpressionMatchIterator it = link.globalMatch(text);
            while (it.hasNext()) {
                const QString target = it.next().captured(1);
                if (target.contains(QLatin1String("://")) || target.startsWith(QLatin1String("mailto:")))
                    continue;
                const QString resolved = QFileInfo(page).absoluteDir().filePath(target);
                QVERIFY2(QFileInfo::exists(resolved),
                         qPrintable(QStringLiteral("%1 links to %2, which does not exist")
                                        .arg(QFileInfo(page).fileName(), target)));
                ++checked;
            }
        }
        QVERIFY(checked > 0);
    }
};

QTEST_GUILESS_MAIN(TestUserGuide)
#include "test_user_guide.moc"
