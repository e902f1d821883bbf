// Crash recovery with real kills: a child editor is edited, killed with SIGKILL, relaunched,
// restored, killed again at once, relaunched, restored, edited, killed again, and the recovery copy
// holds the restored and the new work. Autosave writes within a few seconds of an edit on its own.
#include "autosave.h"
#include "document/commands/item_commands.h"
#include "document/document.h"
#include "document/scene_reader.h"
#include "editor_app.h"
#include "main_window.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <cstdio>
#include <cstring>

using namespace ks;

namespace {

doc::Scene smallScene()
{
    doc::Scene scene;
    scene.settings.durationFrames = 60;
    doc::Source s;
    s.def.id = 1;
    s.def.name = "ball";
    s.def.count = 200;
    s.def.radius = 0.3;
    s.def.size = 0.01;
    scene.sources.push_back(s);
    return scene;
}

void addForce(doc::Document* document, const char* name)
{
    doc::Force f;
    f.def.id = document->scene().nextId();
    f.def.name = name;
    f.def.kind = sim::ForceKind::Drag;
    document->undoStack()->push(new doc::AddForce(document, f));
}

bool hasForce(const doc::Scene& scene, const char* name)
{
    return std::any_of(scene.forces.begin(), scene.forces.end(),
                       [name](const doc::Force& f) { return f.def.name == name; });
}

void say(const char* line)
{
    std::fputs(line, stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

/// Answers the recovery question with Restore from inside its event loop.
void restoreWhenAsked()
{
    auto* timer = new QTimer;
    timer->setInterval(10);
    QObject::connect(timer, &QTimer::timeout, [timer] {
        QWidget* modal = QApplication::activeModalWidget();
        if (!modal || modal->objectName() != QLatin1String(ui::MainWindow::kRecoveryDialog))
            return;
        timer->stop();
        timer->deleteLater();
        QTest::mouseClick(modal->findChild<QPushButton*>(QStringLiteral("restoreButton")), Qt::LeftButton);
    });
    timer->start();
}

/// The child editor: `edit` (a new document, one edit), `restore` (restore only) or
/// `restore-edit` (restore, then one more edit). It says "ready" once the work is on disk by
/// autosave's own doing (no saveNow), then waits to be killed.
int child(int argc, char** argv)
{
    const QString folder = QString::fromLocal8Bit(argv[2]);
    const QString mode = QString::fromLatin1(argv[3]);
    ui::prepareEditorEnvironment();
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    ui::MainWindow window(folder);
    window.show();
    ui::Autosave* autosave = window.autosave();
    if (mode == QLatin1String("edit")) {
        window.document()->resetScene(smallScene());
    } else {
        restoreWhenAsked();
        window.offerRecovery();
        if (!hasForce(window.document()->scene(), "first"))
            return 3;
        if (mode == QLatin1String("restore")) {
            say("ready"); // killed right after restoring, before any autosave of its own
            return app.exec();
        }
    }
    QObject::connect(autosave, &ui::Autosave::saved, &app, [] { say("ready"); });
    addForce(window.document(), mode == QLatin1String("edit") ? "first" : "second");
    return app.exec();
}

} // namespace

class TestRecovery : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void autosaveFollowsAnEditWithinSeconds();
    void twoKillsInARowLoseNothing();
    void aRecoveryCopyValidatesOnItsOwn_data();
    void aRecoveryCopyValidatesOnItsOwn();

private:
    /// Runs a child editor until it says "ready", then SIGKILLs it.
    bool runAndKill(const QString& folder, const QString& mode);
    QTemporaryDir m_tmp;
};

void TestRecovery::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
}

void TestRecovery::autosaveFollowsAnEditWithinSeconds()
{
    ui::MainWindow window(m_tmp.filePath(QStringLiteral("quick")));
    ui::Autosave* autosave = window.autosave();
    QVERIFY(autosave->debounceMs() <= 2000);
    QVERIFY(autosave->maxDelayMs() <= 5000);
    window.document()->resetScene(smallScene());
    QSignalSpy saved(autosave, &ui::Autosave::saved);
    addForce(window.document(), "quick");
    QTRY_VERIFY_WITH_TIMEOUT(saved.count() == 1, 30000);
    const doc::Scene onDisk = doc::SceneReader::readFile(autosave->recoveryPath());
    QVERIFY(hasForce(onDisk, "quick"));
    // Back at the saved state: nothing to recover, the copy goes.
    window.document()->undoStack()->undo();
    QTRY_VERIFY_WITH_TIMEOUT(!QFileInfo::exists(autosave->recoveryPath()), 30000);
}

bool TestRecovery::runAndKill(const QString& folder, const QString& mode)
{
    QProcess process;
    process.setProgram(QCoreApplication::applicationFilePath());
    process.setArguments({QStringLiteral("--child"), folder, mode});
    process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process.start();
    if (!process.waitForStarted())
        return false;
    QByteArray line;
    while (line.isEmpty() && process.state() == QProcess::Running)
        if (process.waitForReadyRead(60000))
            line = process.readLine().trimmed();
        else
            break;
    process.kill(); // SIGKILL: no clean exit, no chance to tidy up
    process.waitForFinished();
    if (line != "ready")
        qWarning("child %s said '%s', exit code %d", qPrintable(mode), line.constData(), process.exitCode());
    return line == "ready";
}

void TestRecovery::twoKillsInARowLoseNothing()
{
    const QString folder = m_tmp.filePath(QStringLiteral("crashes"));
    QVERIFY(runAndKill(folder, QStringLiteral("edit")));
    QCOMPARE(ui::Autosave::orphans(folder).size(), 1);

    // Restored, then killed before doing anything: the work is still there.
    QVERIFY(runAndKill(folder, QStringLiteral("restore")));
    QList<ui::RecoveryFile> orphans = ui::Autosave::orphans(folder);
    QCOMPARE(orphans.size(), 1);
    QVERIFY(hasForce(doc::SceneReader::readFile(orphans[0].path), "first"));

    // Restored, edited, killed: both the restored and the new work are there.
    QVERIFY(runAndKill(folder, QStringLiteral("restore-edit")));
    orphans = ui::Autosave::orphans(folder);
    QCOMPARE(orphans.size(), 1);
    ui::MainWindow next(m_tmp.filePath(QStringLiteral("next")));
    QVERIFY(next.restoreRecovery(orphans[0].path, orphans[0].originalPath));
    QVERIFY(hasForce(next.document()->scene(), "first"));
    QVERIFY(hasForce(next.document()->scene(), "second"));
    QCOMPARE(next.document()->scene().sources[0].def.count, std::uint64_t(200));
    next.document()->undoStack()->setClean();
}

void TestRecovery::aRecoveryCopyValidatesOnItsOwn_data()
{
    QTest::addColumn<QString>("document");
    QTest::addColumn<QString>("asset");
    // Issue 29: the copy lives in the recovery folder, where a relative asset name finds nothing.
    const QString project = m_tmp.filePath(QStringLiteral("project"));
    QVERIFY(QDir().mkpath(project));
    const QString source = QString::fromLocal8Bit(qgetenv("KEYSWARM_SOURCE_DIR"));
    QVERIFY(QFile::copy(source + QStringLiteral("/tests/data/groups_evenodd.svg"), project + QStringLiteral("/logo.svg")));
    QVERIFY(QFile::copy(source + QStringLiteral("/resources/examples/torus.ply"), project + QStringLiteral("/torus.ply")));
    QVERIFY(QFile::copy(source + QStringLiteral("/resources/examples/torus.keyswarm"),
                        project + QStringLiteral("/torus.keyswarm")));
    // letter-s with its "S" an SVG shape beside the document.
    QFile letter(source + QStringLiteral("/resources/examples/letter-s.keyswarm"));
    QVERIFY(letter.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(letter.readAll()).object();
    QJsonArray shapes = root.value(QStringLiteral("shapes")).toArray();
    QJsonObject logo = shapes[0].toObject(); // its placement fits it into the view
    logo.remove(QStringLiteral("text"));
    logo[QStringLiteral("origin")] = QStringLiteral("svg");
    logo[QStringLiteral("svg")] = QJsonObject{{"file", "logo.svg"}};
    shapes[0] = logo;
    root[QStringLiteral("shapes")] = shapes;
    QFile svgDoc(project + QStringLiteral("/logo.keyswarm"));
    QVERIFY(svgDoc.open(QIODevice::WriteOnly) && svgDoc.write(QJsonDocument(root).toJson()) > 0);
    QTest::newRow("svg") << project + QStringLiteral("/logo.keyswarm") << QStringLiteral("logo.svg");
    QTest::newRow("mesh") << project + QStringLiteral("/torus.keyswarm") << QStringLiteral("torus.ply");
}

void TestRecovery::aRecoveryCopyValidatesOnItsOwn()
{
    QFETCH(QString, document);
    QFETCH(QString, asset);
    const QString keyswarm = QString::fromLocal8Bit(qgetenv("KEYSWARM_EXE"));
    QVERIFY2(QFileInfo(keyswarm).isExecutable(), "KEYSWARM_EXE is not set (run through ctest)");
    const QString folder = m_tmp.filePath(QStringLiteral("recovery-") + QString::fromLatin1(QTest::currentDataTag()));
    ui::MainWindow window(folder);
    QVERIFY(window.openFile(document));
    addForce(window.document(), "edited");
    ui::Autosave* autosave = window.autosave();
    QVERIFY(autosave->saveNow());
    autosave->flush();
    QVERIFY(QFileInfo::exists(autosave->recoveryPath()));

    // `keyswarm validate` of the copy alone, from another folder than the document's.
    QProcess validate;
    validate.setWorkingDirectory(QDir::rootPath());
    validate.start(keyswarm, {QStringLiteral("validate"), autosave->recoveryPath()});
    QVERIFY(validate.waitForFinished(120000));
    const QString err = QString::fromLocal8Bit(validate.readAllStandardError());
    QVERIFY2(validate.exitStatus() == QProcess::NormalExit && validate.exitCode() == 0, qPrintable(err));

    // Restored, the open document names the same file (absolutely, as an opened document does),
    // and saved beside the original it names it as it did, relative to its own folder.
    ui::MainWindow next(m_tmp.filePath(QStringLiteral("next-") + QString::fromLatin1(QTest::currentDataTag())));
    QVERIFY(next.restoreRecovery(autosave->recoveryPath(), document));
    const QString folderOfDocument = QFileInfo(document).absolutePath();
    QCOMPARE(next.document()->scene().shapes.at(0).asset.file, QDir(folderOfDocument).filePath(asset));
    QVERIFY(hasForce(next.document()->scene(), "edited"));
    const QString saved = QDir(folderOfDocument).filePath(QStringLiteral("restored.keyswarm"));
    QVERIFY(next.saveTo(saved));
    QCOMPARE(doc::SceneReader::readFile(saved).shapes.at(0).asset.file, asset);
    next.document()->undoStack()->setClean();
    window.document()->undoStack()->setClean();
}

int main(int argc, char** argv)
{
    if (argc >= 4 && std::strcmp(argv[1], "--child") == 0)
        return child(argc, argv);
    QApplication app(argc, argv);
    TestRecovery test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "test_recovery.moc"
