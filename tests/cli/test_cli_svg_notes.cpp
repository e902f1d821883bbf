// What the SVG importer leaves out is said, not swallowed: `keyswarm quick --svg`, `validate` and
// `render` print each importer note as one line "note: <file>: ..." on stderr, and the exit code
// stays what it was (0). tests/data/svg_notes.svg has an embedded picture (ignored) and a disc
// running past its viewBox (cut off); tests/ui/test_editor_chrome.cpp checks the editor shows them.
#include "cli_runner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

class TestCliSvgNotes : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_tmp;

    static QStringList noteLines(const QString& err)
    {
        QStringList notes;
        for (const QString& line : err.split(QLatin1Char('\n')))
            if (line.startsWith(QLatin1String("note:")))
                notes << line;
        return notes;
    }

    static void checkNotes(const QString& err)
    {
        const QStringList notes = noteLines(err);
        QVERIFY2(notes.size() == 2, qPrintable(err));
        QVERIFY2(notes.contains(QStringLiteral("note: svg_notes.svg: 1 embedded image(s) ignored")), qPrintable(err));
        QVERIFY2(notes.contains(QStringLiteral("note: svg_notes.svg: area outside the viewBox cut off")), qPrintable(err));
    }

private slots:
    void initTestCase() { QVERIFY(m_tmp.isValid()); }

    void quickPrintsTheNotes()
    {
        const CliResult r = runKeyswarm({QStringLiteral("quick"), QStringLiteral("--svg"),
                                         sourcePath(QStringLiteral("tests/data/svg_notes.svg")), QStringLiteral("--particles"),
                                         QStringLiteral("500"), QStringLiteral("--frames"), QStringLiteral("0-0"),
                                         QStringLiteral("--size"), QStringLiteral("64x36"), QStringLiteral("-o"),
                                         m_tmp.filePath(QStringLiteral("quick"))});
        QVERIFY(!r.crashed);
        QCOMPARE(r.exitCode, 0);
        checkNotes(r.err);
        QVERIFY(QFile::exists(m_tmp.filePath(QStringLiteral("quick/frame_0000.png"))));
    }

    void validateAndRenderPrintTheNotes()
    {
        // A document whose only shape is the SVG, formed by a keyframe (so it is imported).
        const QString doc = m_tmp.filePath(QStringLiteral("notes.keyswarm"));
        const CliResult saved = runKeyswarm({QStringLiteral("quick"), QStringLiteral("--svg"),
                                             sourcePath(QStringLiteral("tests/data/svg_notes.svg")), QStringLiteral("--particles"),
                                             QStringLiteral("300"), QStringLiteral("--frames"), QStringLiteral("0-0"),
                                             QStringLiteral("--size"), QStringLiteral("32x18"), QStringLiteral("--save"), doc,
                                             QStringLiteral("-o"), m_tmp.filePath(QStringLiteral("saved"))});
        QCOMPARE(saved.exitCode, 0);
        const CliResult valid = runKeyswarm({QStringLiteral("validate"), doc});
        QCOMPARE(valid.exitCode, 0);
        QVERIFY2(valid.out.contains(QStringLiteral(": ok")), qPrintable(valid.out));
        checkNotes(valid.err);
        const CliResult render = runKeyswarm({QStringLiteral("render"), doc, QStringLiteral("--frames"), QStringLiteral("0-0"),
                                              QStringLiteral("--size"), QStringLiteral("32x18"), QStringLiteral("-o"),
                                              m_tmp.filePath(QStringLiteral("render"))});
        QCOMPARE(render.exitCode, 0);
        checkNotes(render.err);
    }

    void aCleanSvgHasNoNotes()
    {
        const CliResult r = runKeyswarm({QStringLiteral("quick"), QStringLiteral("--svg"),
                                         sourcePath(QStringLiteral("tests/data/overlapping_blobs.svg")), QStringLiteral("--particles"),
                                         QStringLiteral("300"), QStringLiteral("--frames"), QStringLiteral("0-0"),
                                         QStringLiteral("--size"), QStringLiteral("32x18"), QStringLiteral("-o"),
                                         m_tmp.filePath(QStringLiteral("clean"))});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(noteLines(r.err).isEmpty(), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliSvgNotes)
#include "test_cli_svg_notes.moc"
