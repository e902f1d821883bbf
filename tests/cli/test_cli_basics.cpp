// The keyswarm command line without rendering: --help, --version, validate, and every class of bad
// input with its exit code (2) and a message naming the option, the file and the JSON path.

#include "cli_runner.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

class TestCliBasics : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_tmp;

    QStringList examples() const
    {
        const QDir dir(sourcePath(QStringLiteral("resources/examples")));
        QStringList files;
        for (const QString& name : dir.entryList({QStringLiteral("*.keyswarm")}, QDir::Files, QDir::Name))
            files << dir.filePath(name);
        return files;
    }

    QString howdy() const { return sourcePath(QStringLiteral("resources/examples/howdy.keyswarm")); }

    /// Writes `bytes` to a file in the temporary folder and returns its path.
    QString writeFile(const QString& name, const QByteArray& bytes)
    {
        const QString path = m_tmp.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

    QJsonObject howdyJson() const
    {
        QFile f(howdy());
        if (!f.open(QIODevice::ReadOnly))
            return {};
        return QJsonDocument::fromJson(f.readAll()).object();
    }

    /// A bad run: exit 2, one line on stderr that contains every one of `needles`, no crash.
    void expectBadInput(const QStringList& args, const QStringList& needles)
    {
        const CliResult r = runKeyswarm(args);
        KS_EXPECT_EXIT(r, 2);
        const QString line = r.err.trimmed();
        QVERIFY2(!line.isEmpty(), "no message on stderr");
        QVERIFY2(!line.contains(QLatin1Char('\n')), qPrintable(QStringLiteral("not one line: ") + r.err));
        for (const QString& needle : needles)
            QVERIFY2(line.contains(needle), qPrintable(QStringLiteral("'%1' not in: %2").arg(needle, line)));
    }

private slots:
    void initTestCase()
    {
        QVERIFY2(QFile::exists(keyswarmExe()), qPrintable(QStringLiteral("KEYSWARM_EXE: ") + keyswarmExe()));
        QVERIFY(m_tmp.isValid());
    }

    void version()
    {
        const CliResult r = runKeyswarm({QStringLiteral("--version")});
        KS_EXPECT_EXIT(r, 0);
        QVERIFY2(
            QRegularExpression(QStringLiteral("^keyswarm \\d+\\.\\d+\\.\\d+\\s*$")).match(r.out).hasMatch(),
            qPrintable(r.out));
    }

    void help()
    {
        const CliResult r = runKeyswarm({QStringLiteral("--help")});
        KS_EXPECT_EXIT(r, 0);
        for (const char* word : {"keyswarm render", "keyswarm quick", "keyswarm validate",
                                 "FILE.keyswarm",   "--frames",       "--size",
                                 "--ply",           "--csv",          "--video",
                                 "--threads",       "--text",         "--font",
                                 "--svg",           "--image",        "--particles",
                                 "--save",          "--version",      "--progress",
                                 "--from-cache",    "--stats"})
            QVERIFY2(r.out.contains(QLatin1String(word)), word);
    }

    void commandHelp_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addColumn<QString>("usage");
        QTest::newRow("render") << "render"
                                << "Usage: keyswarm render FILE -o DIR";
        QTest::newRow("quick") << "quick"
                               << "Usage: keyswarm quick";
        QTest::newRow("validate") << "validate"
                                  << "Usage: keyswarm validate FILE";
    }

    void commandHelp()
    {
        QFETCH(QString, command);
        QFETCH(QString, usage);
        const CliResult h = runKeyswarm({command, QStringLiteral("--help")});
        KS_EXPECT_EXIT(h, 0);
        QVERIFY2(h.out.startsWith(usage), qPrintable(h.out));
    }

    void validateExamples()
    {
        const QStringList files = examples();
        QVERIFY2(files.size() >= 3, qPrintable(files.join(QLatin1Char(' '))));
        for (const QString& file : files) {
            const CliResult r = runKeyswarm({QStringLiteral("validate"), file});
            KS_EXPECT_EXIT(r, 0);
            QVERIFY2(r.out.contains(file + QStringLiteral(": ok")), qPrintable(r.out));
        }
    }

    void validateBadFiles_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QStringList>("needles");
        QTest::newRow("not json") << QByteArray("{ this is not json") << QStringList{};
        QTest::newRow("empty") << QByteArray() << QStringList{};
        QTest::newRow("wrong format")
            << QByteArray(R"({"format": "blender", "version": 1})") << QStringList{QStringLiteral("format")};
        QTest::newRow("future version") << QByteArray(R"({"format": "keyswarm", "version": 999})")
                                        << QStringList{QStringLiteral("version")};

        QJsonObject base = howdyJson();
        QVERIFY(!base.isEmpty());
        {
            QJsonObject doc = base;
            QJsonArray keyframes = doc.value(QStringLiteral("keyframes")).toArray();
            QVERIFY(!keyframes.isEmpty());
            QJsonObject k = keyframes[0].toObject();
            k[QStringLiteral("arrival")] = k.value(QStringLiteral("activation")).toDouble() - 1.0;
            keyframes[0] = k;
            doc[QStringLiteral("keyframes")] = keyframes;
            QTest::newRow("arrival before activation")
                << QJsonDocument(doc).toJson() << QStringList{QStringLiteral("keyframes[0].arrival")};
        }
        {
            QJsonObject doc = base;
            QJsonArray sources = doc.value(QStringLiteral("sources")).toArray();
            QVERIFY(!sources.isEmpty());
            QJsonObject s = sources[0].toObject();
            s[QStringLiteral("count")] = 1.0e12;
            sources[0] = s;
            doc[QStringLiteral("sources")] = sources;
            QTest::newRow("1e12 particles")
                << QJsonDocument(doc).toJson() << QStringList{QStringLiteral("sources[0].count")};
        }
    }

    void validateBadFiles()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QStringList, needles);
        const QString name =
            QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_')) +
            QStringLiteral(".keyswarm");
        const QString path = writeFile(name, bytes);
        expectBadInput({QStringLiteral("validate"), path}, needles << path);
    }

    void editorWithoutDisplay()
    {
        // The editor cannot open a window here; it says so and points at the headless command.
        const CliResult r = runKeyswarm({howdy()});
        KS_EXPECT_EXIT(r, 1);
        QVERIFY2(r.err.contains(QLatin1String("no display")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("keyswarm render ") + howdy()), qPrintable(r.err));
    }

    void badOptions_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QStringList>("needles");
        const QString file = howdy();
        const QString out = m_tmp.filePath(QStringLiteral("never"));
        const QString r = QStringLiteral("render");
        const QString q = QStringLiteral("quick");
        const QString o = QStringLiteral("-o");
        QTest::newRow("unknown command") << QStringList{QStringLiteral("rendr")} << QStringList{"'rendr'"};
        QTest::newRow("unknown top option")
            << QStringList{QStringLiteral("--bogus")} << QStringList{"'--bogus'"};
        QTest::newRow("unknown flag") << QStringList{r, file, o, out, "--bogus"} << QStringList{"'--bogus'"};
        QTest::newRow("missing -o value") << QStringList{r, file, o} << QStringList{"-o: missing value"};
        QTest::newRow("option as value")
            << QStringList{r, file, o, "--ply"} << QStringList{"-o: missing value"};
        QTest::newRow("missing -o") << QStringList{r, file} << QStringList{"-o DIR"};
        QTest::newRow("missing file") << QStringList{r, o, out} << QStringList{"FILE"};
        QTest::newRow("two files") << QStringList{r, file, file, o, out}
                                   << QStringList{"unexpected argument"};
        QTest::newRow("frames reversed") << QStringList{r, file, o, out, "--frames", "10-5"}
                                         << QStringList{"--frames", "before the start"};
        QTest::newRow("frames malformed")
            << QStringList{r, file, o, out, "--frames", "a-b"} << QStringList{"--frames", "'a-b'"};
        QTest::newRow("frames negative")
            << QStringList{r, file, o, out, "--frames", "-3-5"} << QStringList{"--frames"};
        QTest::newRow("frames huge") << QStringList{r, file, o, out, "--frames", "0-999999999999"}
                                     << QStringList{"--frames", "too large"};
        QTest::newRow("frames beyond scene") << QStringList{r, file, o, out, "--frames", "0-50000"}
                                             << QStringList{"--frames", "beyond the scene", file};
        QTest::newRow("size zero") << QStringList{r, file, o, out, "--size", "0x0"} << QStringList{"--size"};
        QTest::newRow("size absurd") << QStringList{r, file, o, out, "--size", "100000x100000"}
                                     << QStringList{"--size", "too large"};
        QTest::newRow("size 16k square")
            << QStringList{r, file, o, out, "--size", "16384x16384"} << QStringList{"--size", "megapixels"};
        QTest::newRow("size malformed")
            << QStringList{r, file, o, out, "--size", "big"} << QStringList{"--size", "'big'"};
        QTest::newRow("threads zero")
            << QStringList{r, file, o, out, "--threads", "0"} << QStringList{"--threads", "at least 1"};
        QTest::newRow("threads word")
            << QStringList{r, file, o, out, "--threads=many"} << QStringList{"--threads", "'many'"};
        QTest::newRow("flag with value")
            << QStringList{r, file, o, out, "--ply=yes"} << QStringList{"--ply", "no value"};
        QTest::newRow("video extension")
            << QStringList{r, file, o, out, "--video", "x.avi"} << QStringList{"--video", ".mp4 or .gif"};
        QTest::newRow("progress style")
            << QStringList{r, file, o, out, "--progress", "xml"} << QStringList{"--progress", "'xml'"};
        QTest::newRow("progress missing")
            << QStringList{r, file, o, out, "--progress"} << QStringList{"--progress: missing value"};
        QTest::newRow("stats with value")
            << QStringList{r, file, o, out, "--stats=yes"} << QStringList{"--stats", "no value"};
        QTest::newRow("cache and file") << QStringList{r, file, "--from-cache", m_tmp.path(), o, out}
                                        << QStringList{"FILE or --from-cache"};
        QTest::newRow("cache with size")
            << QStringList{r, "--from-cache", m_tmp.path(), o, out, "--size", "64x64"}
            << QStringList{"--size", "--from-cache"};
        QTest::newRow("cache with stats") << QStringList{r, "--from-cache", m_tmp.path(), o, out, "--stats"}
                                          << QStringList{"--stats", "--from-cache"};
        QTest::newRow("cache without -o")
            << QStringList{r, "--from-cache", m_tmp.path()} << QStringList{"-o DIR"};
        QTest::newRow("cache no such folder")
            << QStringList{r, "--from-cache", m_tmp.filePath(QStringLiteral("nocache")), o, out}
            << QStringList{"--from-cache", "nocache", "no such folder"};
        QTest::newRow("cache without manifest") << QStringList{r, "--from-cache", m_tmp.path(), o, out}
                                                << QStringList{"manifest.json", "cannot read"};
        QTest::newRow("render no such file")
            << QStringList{r, m_tmp.filePath(QStringLiteral("nope.keyswarm")), o, out}
            << QStringList{"nope.keyswarm", "no such file"};
        QTest::newRow("particles negative") << QStringList{q, "--text", "Hi", o, out, "--particles", "-5"}
                                            << QStringList{"--particles", "'-5'"};
        QTest::newRow("particles 1e12")
            << QStringList{q, "--text", "Hi", o, out, "--particles", "1000000000000"}
            << QStringList{"--particles", "too large"};
        QTest::newRow("particles zero")
            << QStringList{q, "--text", "Hi", o, out, "--particles", "0"} << QStringList{"--particles"};
        QTest::newRow("text and svg")
            << QStringList{q, "--text", "Hi", "--svg", "x.svg", o, out} << QStringList{"--text", "--svg"};
        QTest::newRow("no target") << QStringList{q, o, out} << QStringList{"--text"};
        QTest::newRow("font without text")
            << QStringList{q, "--svg", "x.svg", "--font", "Serif", o, out} << QStringList{"--font"};
        QTest::newRow("svg missing") << QStringList{q, "--svg", m_tmp.filePath(QStringLiteral("none.svg")), o,
                                                    out}
                                     << QStringList{"--svg", "none.svg", "no such file"};
        QTest::newRow("image missing")
            << QStringList{q, "--image", m_tmp.filePath(QStringLiteral("none.png")), o, out}
            << QStringList{"--image", "none.png", "no such file"};
        QTest::newRow("broken svg") << QStringList{q, "--svg",
                                                   sourcePath(QStringLiteral("tests/data/broken.svg")), o,
                                                   out}
                                    << QStringList{"broken.svg"};
        QTest::newRow("fill without mesh")
            << QStringList{q, "--text", "Hi", "--fill", "volume", o, out} << QStringList{"--fill", "--mesh"};
        QTest::newRow("bad fill") << QStringList{q, "--mesh", "x.obj", "--fill", "solid", o, out}
                                  << QStringList{"--fill", "solid"};
        QTest::newRow("mesh missing")
            << QStringList{q, "--mesh", m_tmp.filePath(QStringLiteral("none.obj")), o, out}
            << QStringList{"--mesh", "none.obj", "no such file"};
        QTest::newRow("not a mesh") << QStringList{q, "--mesh", sourcePath(QStringLiteral("tests/data/broken.svg")),
                                                   o, out}
                                    << QStringList{"broken.svg", "unknown mesh format"};
        QTest::newRow("open mesh as volume")
            << QStringList{q, "--mesh", sourcePath(QStringLiteral("tests/data/open_triangle.off")), "--fill", "volume",
                           o, out}
            << QStringList{"open_triangle.off", "open"};
        QTest::newRow("editor no such file") << QStringList{m_tmp.filePath(QStringLiteral("gone.keyswarm"))}
                                             << QStringList{"gone.keyswarm", "no such file"};
        QTest::newRow("validate missing") << QStringList{QStringLiteral("validate")} << QStringList{"FILE"};
        QTest::newRow("validate no such file")
            << QStringList{QStringLiteral("validate"), m_tmp.filePath(QStringLiteral("gone.keyswarm"))}
            << QStringList{"gone.keyswarm", "no such file"};
    }

    void badOptions()
    {
        QFETCH(QStringList, args);
        QFETCH(QStringList, needles);
        expectBadInput(args, needles);
        // Refused before anything was attempted: no output folder appeared.
        QVERIFY(!QDir(m_tmp.filePath(QStringLiteral("never"))).exists());
    }
};

QTEST_GUILESS_MAIN(TestCliBasics)
#include "test_cli_basics.moc"
