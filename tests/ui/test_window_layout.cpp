// A saved window layout never stops the editor starting. The real `keyswarm` binary runs as a
// child under Xvfb with a real window manager (openbox, started by with_window_manager.sh), driven
// by real X input (wmctrl maximizes through the window manager, xdotool types Ctrl+Q through XTEST),
// from a home folder of its own:
// * maximize, quit, relaunch three times: every start shows the window, maximized, and lives;
// * starts from layout files kept as test data (an older build's maximized layout, damaged and odd
//   ones, one left by a start that died while restoring): each starts, and quitting saves a layout
//   of the current version;
// * a start killed with SIGKILL leaves no lock file behind once the editor has started again.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

namespace {

QString sourcePath(const QString& relative)
{
    return QDir(qEnvironmentVariable("KEYSWARM_SOURCE_DIR")).filePath(relative);
}

/// Runs an X tool; its standard output (empty when it failed).
QString x11(const QString& program, const QStringList& args)
{
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(20000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput()).trimmed();
}

bool waitFor(const std::function<bool()>& condition, int timeoutMs)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs) {
        if (condition())
            return true;
        QTest::qWait(100);
    }
    return condition();
}

} // namespace

class TestWindowLayout : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void maximizedQuitAndRelaunchThreeTimes();
    void oddLayoutFilesNeverStopAStart_data();
    void oddLayoutFilesNeverStopAStart();
    void aKilledStartLeavesNoStaleLock();

private:
    /// Starts the editor; the id of its window once it is shown (0: it never showed).
    QString launch();
    bool maximized(const QString& window) const;
    /// Maximizes through the window manager and waits until it has.
    void maximize(const QString& window);
    /// Ctrl+Q typed into the window; the editor must exit with 0.
    void quit(const QString& window);
    /// The editor is still running `ms` after it showed its window (a crash in the layout code
    /// happens while the window is being shown and laid out).
    void staysUp(int ms);
    QString configFile() const { return m_home.filePath(QStringLiteral(".config/Keyswarm/keyswarm.conf")); }
    QString recoveryFolder() const { return m_home.filePath(QStringLiteral(".local/share/Keyswarm/keyswarm/recovery")); }
    QStringList lockFiles() const;

    QTemporaryDir m_home;
    std::unique_ptr<QProcess> m_editor;
};

void TestWindowLayout::initTestCase()
{
    if (qEnvironmentVariable("QT_QPA_PLATFORM") != QLatin1String("xcb") || qEnvironmentVariableIsEmpty("DISPLAY"))
        QSKIP("needs an X server (run under xvfb-run and with_window_manager.sh)");
    // with_window_manager.sh has started openbox; it may still be settling in.
    QVERIFY2(waitFor([] { return !x11(QStringLiteral("wmctrl"), {QStringLiteral("-m")}).isEmpty(); }, 15000),
             "no window manager answers wmctrl (with_window_manager.sh starts openbox)");
    QVERIFY(!x11(QStringLiteral("xdotool"), {QStringLiteral("version")}).isEmpty());
}

void TestWindowLayout::init()
{
    QVERIFY(m_home.isValid());
    QDir(m_home.path()).removeRecursively();
    QVERIFY(QDir().mkpath(m_home.filePath(QStringLiteral(".config/Keyswarm"))));
}

void TestWindowLayout::cleanup()
{
    if (m_editor && m_editor->state() != QProcess::NotRunning) {
        m_editor->kill();
        m_editor->waitForFinished(10000);
    }
    m_editor.reset();
}

QString TestWindowLayout::launch()
{
    m_editor = std::make_unique<QProcess>();
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("HOME"), m_home.path());
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), m_home.filePath(QStringLiteral(".config")));
    env.insert(QStringLiteral("XDG_DATA_HOME"), m_home.filePath(QStringLiteral(".local/share")));
    env.insert(QStringLiteral("XDG_CACHE_HOME"), m_home.filePath(QStringLiteral(".cache")));
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("xcb"));
    env.insert(QStringLiteral("LIBGL_ALWAYS_SOFTWARE"), QStringLiteral("1"));
    m_editor->setProcessEnvironment(env);
    m_editor->setProcessChannelMode(QProcess::ForwardedErrorChannel);
    m_editor->start(qEnvironmentVariable("KEYSWARM_EXE"), {});
    if (!m_editor->waitForStarted(20000))
        return {};
    const QString pid = QString::number(m_editor->processId());
    QString window;
    waitFor([&] {
        if (m_editor->state() == QProcess::NotRunning)
            return true;
        const QStringList found = x11(QStringLiteral("xdotool"), {QStringLiteral("search"), QStringLiteral("--onlyvisible"),
                                                                   QStringLiteral("--pid"), pid, QStringLiteral("--name"),
                                                                   QStringLiteral("Keyswarm")})
                                      .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        if (!found.isEmpty())
            window = found.last();
        return !window.isEmpty();
    }, 60000);
    return window;
}

bool TestWindowLayout::maximized(const QString& window) const
{
    const QString state = x11(QStringLiteral("xprop"), {QStringLiteral("-id"), window, QStringLiteral("_NET_WM_STATE")});
    return state.contains(QLatin1String("_NET_WM_STATE_MAXIMIZED_HORZ")) &&
           state.contains(QLatin1String("_NET_WM_STATE_MAXIMIZED_VERT"));
}

void TestWindowLayout::maximize(const QString& window)
{
    x11(QStringLiteral("wmctrl"), {QStringLiteral("-i"), QStringLiteral("-r"), window, QStringLiteral("-b"),
                                   QStringLiteral("add,maximized_vert,maximized_horz")});
    QVERIFY2(waitFor([&] { return maximized(window); }, 10000), "the window manager did not maximize the window");
    QTest::qWait(500); // let the editor lay its docks out at the new size
}

void TestWindowLayout::quit(const QString& window)
{
    x11(QStringLiteral("xdotool"), {QStringLiteral("windowactivate"), QStringLiteral("--sync"), window});
    QTest::qWait(300);
    x11(QStringLiteral("xdotool"), {QStringLiteral("key"), QStringLiteral("--clearmodifiers"), QStringLiteral("ctrl+q")});
    QVERIFY2(m_editor->waitForFinished(30000), "Ctrl+Q did not quit the editor");
    QCOMPARE(m_editor->exitStatus(), QProcess::NormalExit);
    QCOMPARE(m_editor->exitCode(), 0);
}

void TestWindowLayout::staysUp(int ms)
{
    QTest::qWait(ms);
    QVERIFY2(m_editor->state() == QProcess::Running,
             qPrintable(QStringLiteral("the editor stopped: exit %1, %2")
                            .arg(m_editor->exitCode())
                            .arg(m_editor->exitStatus() == QProcess::CrashExit ? QStringLiteral("crashed")
                                                                                : QStringLiteral("normal"))));
}

QStringList TestWindowLayout::lockFiles() const
{
    return QDir(recoveryFolder()).entryList({QStringLiteral("*.lock")}, QDir::Files);
}

void TestWindowLayout::maximizedQuitAndRelaunchThreeTimes()
{
    QString window = launch();
    QVERIFY2(!window.isEmpty(), "the first start showed no window");
    staysUp(1500);
    maximize(window);
    quit(window);
    for (int start = 1; start <= 3; ++start) {
        window = launch();
        QVERIFY2(!window.isEmpty(), qPrintable(QStringLiteral("start %1 after quitting maximized showed no window").arg(start)));
        staysUp(2500);
        QVERIFY2(maximized(window), qPrintable(QStringLiteral("start %1 is not maximized").arg(start)));
        quit(window);
        QVERIFY2(lockFiles().isEmpty(), qPrintable(lockFiles().join(QLatin1Char(' '))));
    }
}

void TestWindowLayout::oddLayoutFilesNeverStopAStart_data()
{
    QTest::addColumn<QString>("file");
    // Written by the build before the layout version (main at 1cc72d4), quitting maximized.
    QTest::newRow("older build, maximized") << QStringLiteral("older-build-maximized.conf");
    QTest::newRow("older build, normal") << QStringLiteral("older-build-normal.conf");
    QTest::newRow("state bytes garbage") << QStringLiteral("garbage-state.conf");
    QTest::newRow("state cut short") << QStringLiteral("truncated-state.conf");
    QTest::newRow("off every screen") << QStringLiteral("off-screen.conf");
    QTest::newRow("larger than any screen") << QStringLiteral("huge.conf");
    QTest::newRow("another dock layout") << QStringLiteral("other-dock-version.conf");
    QTest::newRow("wrong value types") << QStringLiteral("wrong-types.conf");
    QTest::newRow("a start died restoring it") << QStringLiteral("died-restoring.conf");
}

void TestWindowLayout::oddLayoutFilesNeverStopAStart()
{
    QFETCH(QString, file);
    QVERIFY(QFile::copy(sourcePath(QStringLiteral("tests/data/layouts/") + file), configFile()));
    QFile::setPermissions(configFile(), QFile::ReadOwner | QFile::WriteOwner);
    const QString window = launch();
    QVERIFY2(!window.isEmpty(), "no window");
    staysUp(2500);
    quit(window);
    QSettings saved(configFile(), QSettings::IniFormat);
    QCOMPARE(saved.value(QStringLiteral("window/layoutVersion")).toInt(), 2);
    QVERIFY(!saved.contains(QStringLiteral("window/restoring")));
    // And the layout it saved starts again.
    const QString again = launch();
    QVERIFY2(!again.isEmpty(), "no window on the start after");
    staysUp(1500);
    quit(again);
}

void TestWindowLayout::aKilledStartLeavesNoStaleLock()
{
    QString window = launch();
    QVERIFY(!window.isEmpty());
    ::kill(static_cast<pid_t>(m_editor->processId()), SIGKILL);
    QVERIFY(m_editor->waitForFinished(10000));
    QCOMPARE(lockFiles().size(), 1); // what the killed session held
    window = launch();
    QVERIFY(!window.isEmpty());
    staysUp(1500);
    QCOMPARE(lockFiles().size(), 1); // this session's own, not the dead one's
    quit(window);
    QVERIFY2(lockFiles().isEmpty(), qPrintable(lockFiles().join(QLatin1Char(' '))));
}

QTEST_GUILESS_MAIN(TestWindowLayout)
#include "test_window_layout.moc"
