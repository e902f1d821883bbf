// Issue 29: the Blender add-on (packaging/blender/keyswarm_cache.py) refuses the caches of
// hostile_caches.h as `render --from-cache` does (test_cli_cache_paths): a link leading out of the
// folder (saying nothing of the file outside), a FIFO (without blocking), a directory, a device,
// a frame entry whose "ply" is "" or not a string, values of the wrong type or range. Each is one
// "Keyswarm cache: ..." error, and the file is as it was: no object, mesh, camera, material, node
// group or world added, the frame range, frame rate, resolution and camera unchanged. A cache whose
// PLYs are links inside its folder imports.

#include "cli_runner.h"
#include "hostile_caches.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

class TestCliBlenderRefusals : public QObject
{
    Q_OBJECT

    QTemporaryDir m_work;
    std::vector<HostileCache> m_cases;
    QString m_good;
    QJsonArray m_results;
    QString m_log;

private slots:
    void initTestCase()
    {
        const QString blender = QStandardPaths::findExecutable(QStringLiteral("blender"));
        if (blender.isEmpty())
            QSKIP("blender is not installed (apt-get install blender): the add-on is not tested");
        QVERIFY(m_work.isValid());
        const QString cache = m_work.filePath(QStringLiteral("cache"));
        const CliResult rendered = runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                                QStringLiteral("-o"), cache, QStringLiteral("--size"),
                                                QStringLiteral("64x36"), QStringLiteral("--frames"),
                                                QStringLiteral("30-31"), QStringLiteral("--ply"),
                                                QStringLiteral("--progress"), QStringLiteral("none")});
        KS_EXPECT_EXIT(rendered, 0);
        const QString hostile = m_work.filePath(QStringLiteral("hostile"));
        QVERIFY(QDir().mkpath(hostile));
        HostileCacheMaker maker(cache, hostile);
        m_cases = maker.all();
        QVERIFY(m_cases.size() >= 20);
        const QString ply = maker.firstPly();
        m_good = maker.copy(QStringLiteral("linked-inside"), {}, [ply](const QString& d) {
            return QDir(d).mkpath(QStringLiteral("store")) &&
                   QFile::rename(QDir(d).filePath(ply), QDir(d).filePath(QStringLiteral("store/a.bin"))) &&
                   QFile::link(QStringLiteral("store/a.bin"), QDir(d).filePath(ply));
        });
        QVERIFY(!m_good.isEmpty());

        const QString out = m_work.filePath(QStringLiteral("blender"));
        const QString home = m_work.filePath(QStringLiteral("home"));
        QVERIFY(QDir().mkpath(out) && QDir().mkpath(home));
        QProcessEnvironment env = headlessEnvironment();
        env.insert(QStringLiteral("HOME"), home);
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), QDir(home).filePath(QStringLiteral(".config")));
        for (const char* variable : {"BLENDER_USER_CONFIG", "BLENDER_USER_SCRIPTS", "BLENDER_USER_DATAFILES",
                                     "BLENDER_SYSTEM_SCRIPTS"})
            env.remove(QLatin1String(variable));
        QStringList args{QStringLiteral("-b"),
                         QStringLiteral("--factory-startup"),
                         QStringLiteral("--python-exit-code"),
                         QStringLiteral("1"),
                         QStringLiteral("--python"),
                         sourcePath(QStringLiteral("tests/cli/blender_refusal_check.py")),
                         QStringLiteral("--"),
                         sourcePath(QStringLiteral("packaging/blender/keyswarm_cache.py")),
                         out};
        for (const HostileCache& c : m_cases)
            args << c.dir;
        args << m_good;
        QProcess process;
        process.setProcessEnvironment(env);
        process.start(blender, args);
        QVERIFY2(process.waitForStarted(30000), "could not start blender");
        // A FIFO would hold the import for ever: Blender must be done long before this.
        const bool finished = process.waitForFinished(180000);
        m_log = QString::fromLocal8Bit(process.readAllStandardOutput() + process.readAllStandardError());
        if (!finished)
            process.kill();
        QVERIFY2(finished, qPrintable(QStringLiteral("blender timed out (blocked on a FIFO?):\n") + m_log));
        QVERIFY2(process.exitStatus() == QProcess::NormalExit && process.exitCode() == 0, qPrintable(m_log));
        m_results = QJsonDocument::fromJson(readAll(QDir(out).filePath(QStringLiteral("refusals.json")))).array();
        QCOMPARE(m_results.size(), static_cast<qsizetype>(m_cases.size() + 1));
    }

    void hostileCachesAreRefusedAndChangeNothing_data()
    {
        QTest::addColumn<int>("index");
        for (std::size_t i = 0; i < m_cases.size(); ++i)
            QTest::newRow(qPrintable(m_cases[i].tag)) << static_cast<int>(i);
    }

    void hostileCachesAreRefusedAndChangeNothing()
    {
        QFETCH(int, index);
        const HostileCache& c = m_cases[static_cast<std::size_t>(index)];
        const QJsonObject result = m_results.at(index).toObject();
        QCOMPARE(result.value("cache").toString(), c.dir);
        const QString message = result.value("message").toString();
        QVERIFY2(message.contains(QLatin1String("Keyswarm cache: ")), qPrintable(message));
        for (const QString& needle : c.needles)
            QVERIFY2(message.contains(needle), qPrintable(QStringLiteral("'%1' not in: %2").arg(needle, message)));
        // One clear error, not a Python traceback.
        QVERIFY2(!message.contains(QLatin1String("Traceback")), qPrintable(message));
        QVERIFY2(!message.contains(outsideSecretName()) && !message.contains(QLatin1String("outside-manifest")),
                 qPrintable(message));
        QVERIFY2(!m_log.contains(outsideSecretName()), "nothing of the outside file on the console");
        QCOMPARE(result.value("after").toObject(), result.value("before").toObject());
    }

    void aCacheLinkedInsideItsFolderImports()
    {
        const QJsonObject result = m_results.last().toObject();
        QVERIFY2(result.value("message").toString().isEmpty(), qPrintable(result.value("message").toString()));
        const QJsonObject before = result.value("before").toObject();
        const QJsonObject after = result.value("after").toObject();
        QCOMPARE(after.value("frame_start").toInt(), 30);
        QCOMPARE(after.value("frame_end").toInt(), 31);
        QCOMPARE(after.value("resolution").toArray(), (QJsonArray{64, 36}));
        // What the record shows of a real import: it would have shown a half-made one.
        QVERIFY(after.value("blocks").toObject().value("objects").toArray().size() >
                before.value("blocks").toObject().value("objects").toArray().size());
        QVERIFY(after.value("blocks").toObject().value("node_groups").toArray().size() >
                before.value("blocks").toObject().value("node_groups").toArray().size());
    }
};

QTEST_GUILESS_MAIN(TestCliBlenderRefusals)
#include "test_cli_blender_refusals.moc"
