// The .deb end to end: builds it with CPack from this build tree, unpacks it into a scratch root
// with `dpkg-deb -x` and checks what a user's machine would get: the control fields, the file
// layout, the desktop entry, AppStream metadata and MIME type (with the desktop tools' own
// validators), and the installed binary running from outside the source tree.
//
// A scratch root rather than `dpkg -i`: installing would need root, change the machine every
// developer and CI job shares, and replace any Keyswarm the user installed. The payload is the same
// bytes dpkg would unpack; the Depends line is checked against what is installed here instead.

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QImageReader>
#include <QMimeDatabase>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

namespace {

constexpr char kAppId[] = "org.keyswarm.Keyswarm";
constexpr int kIconSizes[] = {16, 22, 24, 32, 48, 64, 128, 256, 512};

struct RunResult
{
    bool started = false;
    bool finished = false;
    int exitCode = -1;
    QString out;
    QString err;

    bool ok() const { return started && finished && exitCode == 0; }
    QString describe(const QString& what) const
    {
        if (!started)
            return what + QStringLiteral(": could not start");
        if (!finished)
            return what + QStringLiteral(": timed out or crashed");
        return QStringLiteral("%1: exit %2\nstdout: %3\nstderr: %4").arg(what).arg(exitCode).arg(out, err);
    }
};

/// Runs `program` in `workDir` with `env` and waits up to `timeoutMs`.
RunResult run(const QString& program, const QStringList& args, const QString& workDir,
              const QProcessEnvironment& env, int timeoutMs)
{
    QProcess process;
    process.setProcessEnvironment(env);
    process.setWorkingDirectory(workDir);
    process.start(program, args);
    RunResult result;
    result.started = process.waitForStarted(30000);
    if (!result.started)
        return result;
    result.finished = process.waitForFinished(timeoutMs) && process.exitStatus() == QProcess::NormalExit;
    if (!result.finished) {
        process.kill();
        process.waitForFinished();
    }
    result.exitCode = process.exitCode();
    result.out = QString::fromLocal8Bit(process.readAllStandardOutput());
    result.err = QString::fromLocal8Bit(process.readAllStandardError());
    return result;
}

/// The package names of a Depends/Recommends value ("a (>= 1), b | c" -> {a, b, c}).
QStringList packageNames(const QString& field)
{
    QStringList names;
    for (const QString& alternative :
         field.split(QRegularExpression(QStringLiteral("[,|]")), Qt::SkipEmptyParts)) {
        const QString name =
            alternative.trimmed().section(QLatin1Char(' '), 0, 0).section(QLatin1Char(':'), 0, 0);
        if (!name.isEmpty())
            names << name;
    }
    return names;
}

} // namespace

class TestPackage : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_work;
    QString m_deb;
    QString m_root;
    QMap<QString, QString> m_control;

    static QString binaryDir() { return qEnvironmentVariable("KEYSWARM_BINARY_DIR"); }
    static QString sourceDir() { return qEnvironmentVariable("KEYSWARM_SOURCE_DIR"); }

    /// The environment of every tool run here; the installed binary must not find the source or
    /// build tree through the test's own variables.
    static QProcessEnvironment toolEnvironment()
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("KEYSWARM_SOURCE_DIR"));
        env.remove(QStringLiteral("KEYSWARM_BINARY_DIR"));
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));
        return env;
    }

    QString installed(const QString& relative) const { return QDir(m_root).filePath(relative); }
    QString examplesDir() const { return installed(QStringLiteral("usr/share/keyswarm/examples")); }

    /// A fresh folder outside the source and build trees, to run the installed binary in.
    QString scratchDir(const QString& name) const
    {
        const QString path = m_work.filePath(QStringLiteral("run/") + name);
        QDir().mkpath(path);
        return path;
    }

private slots:
    void initTestCase()
    {
        QVERIFY2(m_work.isValid(), "cannot create a temporary folder");
        QVERIFY2(!binaryDir().isEmpty(), "KEYSWARM_BINARY_DIR is not set (run through ctest)");
        const QString cpack = qEnvironmentVariable("KEYSWARM_CPACK");
        QVERIFY2(!cpack.isEmpty(), "KEYSWARM_CPACK is not set (run through ctest)");

        // cpack brings the build tree up to date first (a no-op after the build ctest runs on).
        const QString outDir = m_work.filePath(QStringLiteral("package"));
        const RunResult packed = run(cpack,
                                     {QStringLiteral("-G"), QStringLiteral("DEB"), QStringLiteral("--config"),
                                      QDir(binaryDir()).filePath(QStringLiteral("CPackConfig.cmake")),
                                      QStringLiteral("-B"), outDir},
                                     binaryDir(), toolEnvironment(), 600000);
        QVERIFY2(packed.ok(), qPrintable(packed.describe(QStringLiteral("cpack -G DEB"))));
        const QStringList debs = QDir(outDir).entryList({QStringLiteral("keyswarm_*.deb")}, QDir::Files);
        QVERIFY2(debs.size() == 1, qPrintable(QStringLiteral("expected one keyswarm_*.deb in %1, found: %2")
                                                  .arg(outDir, debs.join(QLatin1Char(' ')))));
        m_deb = QDir(outDir).filePath(debs.first());

        m_root = m_work.filePath(QStringLiteral("root"));
        const RunResult unpacked = run(QStringLiteral("dpkg-deb"), {QStringLiteral("-x"), m_deb, m_root},
                                       m_work.path(), toolEnvironment(), 120000);
        QVERIFY2(unpacked.ok(), qPrintable(unpacked.describe(QStringLiteral("dpkg-deb -x"))));

        const RunResult fields = run(QStringLiteral("dpkg-deb"), {QStringLiteral("-f"), m_deb}, m_work.path(),
                                     toolEnvironment(), 60000);
        QVERIFY2(fields.ok(), qPrintable(fields.describe(QStringLiteral("dpkg-deb -f"))));
        QString key;
        for (const QString& line : fields.out.split(QLatin1Char('\n'))) {
            if (line.startsWith(QLatin1Char(' ')) && !key.isEmpty()) {
                m_control[key] += QLatin1Char('\n') + line.trimmed();
            } else if (const qsizetype colon = line.indexOf(QLatin1Char(':')); colon > 0) {
                key = line.left(colon);
                m_control[key] = line.mid(colon + 1).trimmed();
            }
        }
    }

    void controlFieldsDescribeTheApplication()
    {
        QCOMPARE(m_control.value(QStringLiteral("Package")), QStringLiteral("keyswarm"));
        QCOMPARE(m_control.value(QStringLiteral("Version")), qEnvironmentVariable("KEYSWARM_VERSION"));
        QCOMPARE(m_control.value(QStringLiteral("Section")), QStringLiteral("graphics"));
        QVERIFY2(m_control.value(QStringLiteral("Maintainer"))
                     .contains(QRegularExpression(QStringLiteral(".+ <.+@.+>"))),
                 qPrintable(m_control.value(QStringLiteral("Maintainer"))));
        const QString description = m_control.value(QStringLiteral("Description"));
        QVERIFY2(description.contains(QLatin1Char('\n')),
                 "Description needs a summary and a long description");
        QVERIFY(m_control.contains(QStringLiteral("Homepage")));
        QVERIFY(m_control.value(QStringLiteral("Installed-Size")).toInt() > 0);
    }

    void dependsCoversRuntimeNeedsAndIsInstallableHere()
    {
        const QStringList depends = packageNames(m_control.value(QStringLiteral("Depends")));
        // From dpkg-shlibdeps (the linked libraries) and from the hand-written runtime needs.
        for (const char* needed :
             {"libc6", "libstdc++6", "libqt6core6", "libqt6gui6", "libqt6svg6", "fonts-dejavu-core", "python3-numpy"})
            QVERIFY2(depends.contains(QLatin1String(needed)),
                     qPrintable(QStringLiteral("Depends lacks %1: %2")
                                    .arg(QLatin1String(needed), m_control.value(QStringLiteral("Depends")))));
        QVERIFY2(!depends.contains(QStringLiteral("libcgal-dev")) &&
                     !depends.contains(QStringLiteral("libeigen3-dev")),
                 "header-only libraries must not be runtime dependencies");
        QVERIFY2(
            packageNames(m_control.value(QStringLiteral("Recommends"))).contains(QStringLiteral("ffmpeg")),
            qPrintable(m_control.value(QStringLiteral("Recommends"))));

        // Every dependency is installed on this machine, so `dpkg -i` of this .deb would succeed: each
        // comma-separated group is satisfied by one of its alternatives.
        for (const QString& group : m_control.value(QStringLiteral("Depends")).split(QLatin1Char(','))) {
            bool satisfied = false;
            for (const QString& name : packageNames(group)) {
                const RunResult query = run(QStringLiteral("dpkg-query"),
                                            {QStringLiteral("-W"), QStringLiteral("-f=${Status}"), name},
                                            m_work.path(), toolEnvironment(), 60000);
                satisfied |= query.ok() && query.out.contains(QStringLiteral("install ok installed"));
            }
            QVERIFY2(satisfied, qPrintable(QStringLiteral("dependency not installed: ") + group.trimmed()));
        }
    }

    void payloadHasTheUsualLayout()
    {
        const QFileInfo binary(installed(QStringLiteral("usr/bin/keyswarm")));
        QVERIFY2(binary.isFile() && binary.isExecutable(), qPrintable(binary.filePath()));
        for (const QString& relative : {QStringLiteral("usr/share/applications/%1.desktop"),
                                        QStringLiteral("usr/share/metainfo/%1.metainfo.xml"),
                                        QStringLiteral("usr/share/mime/packages/%1.xml"),
                                        QStringLiteral("usr/share/icons/hicolor/scalable/apps/%1.svg")})
            QVERIFY2(QFileInfo(installed(relative.arg(QLatin1String(kAppId)))).isFile(),
                     qPrintable(relative.arg(QLatin1String(kAppId))));

        for (int size : kIconSizes) {
            const QString path = installed(QStringLiteral("usr/share/icons/hicolor/%1x%1/apps/%2.png")
                                               .arg(size)
                                               .arg(QLatin1String(kAppId)));
            QImageReader reader(path);
            QVERIFY2(reader.canRead(), qPrintable(path + QStringLiteral(": ") + reader.errorString()));
            QCOMPARE(reader.size(), QSize(size, size));
        }

        // Every bundled example and the assets beside it are installed, byte for byte; the scripts
        // that generated assets are not.
        const QDir sourceExamples(QDir(sourceDir()).filePath(QStringLiteral("resources/examples")));
        const QStringList names = sourceExamples.entryList(QDir::Files | QDir::NoDotAndDotDot);
        QVERIFY2(names.contains(QStringLiteral("howdy.keyswarm")),
                 "resources/examples/howdy.keyswarm is missing");
        for (const QString& name : names) {
            if (name.startsWith(QLatin1Char('.')) || name.endsWith(QLatin1String(".py"))) {
                QVERIFY2(!QFileInfo::exists(QDir(examplesDir()).filePath(name)),
                         qPrintable(QStringLiteral("installed but not an example: ") + name));
                continue;
            }
            QFile original(sourceExamples.filePath(name));
            QFile copy(QDir(examplesDir()).filePath(name));
            QVERIFY2(original.open(QIODevice::ReadOnly) && copy.open(QIODevice::ReadOnly),
                     qPrintable(QStringLiteral("example not installed: ") + name));
            QVERIFY2(original.readAll() == copy.readAll(),
                     qPrintable(QStringLiteral("example differs: ") + name));
        }

        // Nothing outside /usr, and nothing the build tree left behind.
        QDirIterator all(m_root, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
        while (all.hasNext()) {
            const QString relative = QDir(m_root).relativeFilePath(all.next());
            QVERIFY2(relative.startsWith(QLatin1String("usr/")), qPrintable(relative));
            QVERIFY2(!relative.endsWith(QLatin1String(".gitkeep")) &&
                         !relative.contains(QLatin1String("CMake")),
                     qPrintable(relative));
        }
    }

    void blenderAddonIsInstalled()
    {
        // docs/blender.md tells users to install it from here; it is the source file as is.
        QFile original(QDir(sourceDir()).filePath(QStringLiteral("packaging/blender/keyswarm_cache.py")));
        QFile copy(installed(QStringLiteral("usr/share/keyswarm/blender/keyswarm_cache.py")));
        QVERIFY2(original.open(QIODevice::ReadOnly) && copy.open(QIODevice::ReadOnly),
                 "usr/share/keyswarm/blender/keyswarm_cache.py is not installed");
        QVERIFY2(original.readAll() == copy.readAll(),
                 "the installed Blender add-on differs from the source");
        QVERIFY2(
            packageNames(m_control.value(QStringLiteral("Suggests"))).contains(QStringLiteral("blender")),
            qPrintable(m_control.value(QStringLiteral("Suggests"))));
    }

    void userGuideIsInstalledWhereHelpOpensIt()
    {
        // Help > User Guide opens <bin>/../share/doc/keyswarm/README.md (ui/help_menu.cpp): the
        // guide's pages and pictures are there, byte for byte, without the scripts that made them.
        const QDir docs(QDir(sourceDir()).filePath(QStringLiteral("docs")));
        QDirIterator it(docs.path(), QDir::Files, QDirIterator::Subdirectories);
        int pages = 0;
        while (it.hasNext()) {
            const QString relative = docs.relativeFilePath(it.next());
            const QString copy = installed(QStringLiteral("usr/share/doc/keyswarm/") + relative);
            if (relative.endsWith(QLatin1String(".sh"))) {
                QVERIFY2(!QFileInfo::exists(copy), qPrintable(QStringLiteral("installed: ") + relative));
                continue;
            }
            QFile a(docs.filePath(relative)), b(copy);
            QVERIFY2(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly),
                     qPrintable(QStringLiteral("not installed: ") + relative));
            QVERIFY2(a.readAll() == b.readAll(), qPrintable(QStringLiteral("differs: ") + relative));
            pages += relative.endsWith(QLatin1String(".md"));
        }
        QVERIFY(pages >= 5);
        QVERIFY(QFileInfo(installed(QStringLiteral("usr/bin/../share/doc/keyswarm/README.md"))).isFile());
    }

    void desktopEntryValidatesAndPointsAtInstalledFiles()
    {
        const QString desktop =
            installed(QStringLiteral("usr/share/applications/%1.desktop").arg(QLatin1String(kAppId)));
        const RunResult validated =
            run(QStringLiteral("desktop-file-validate"), {desktop}, m_work.path(), toolEnvironment(), 60000);
        QVERIFY2(validated.ok() && validated.out.trimmed().isEmpty(),
                 qPrintable(validated.describe(QStringLiteral("desktop-file-validate"))));

        QSettings entry(desktop, QSettings::IniFormat);
        entry.beginGroup(QStringLiteral("Desktop Entry"));
        const QString exec = entry.value(QStringLiteral("Exec")).toString();
        QVERIFY2(exec.startsWith(QLatin1String("keyswarm ")), qPrintable(exec));
        QCOMPARE(entry.value(QStringLiteral("Icon")).toString(), QLatin1String(kAppId));
        QVERIFY2(entry.value(QStringLiteral("MimeType"))
                     .toString()
                     .contains(QLatin1String("application/x-keyswarm")),
                 "the desktop entry must open .keyswarm documents");
    }

    void metainfoValidates()
    {
        const QString metainfo =
            installed(QStringLiteral("usr/share/metainfo/%1.metainfo.xml").arg(QLatin1String(kAppId)));
        const RunResult validated = run(QStringLiteral("appstreamcli"),
                                        {QStringLiteral("validate"), QStringLiteral("--no-net"), metainfo},
                                        m_work.path(), toolEnvironment(), 120000);
        QVERIFY2(validated.ok(), qPrintable(validated.describe(QStringLiteral("appstreamcli validate"))));
        QFile file(metainfo);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray xml = file.readAll();
        QVERIFY2(
            xml.contains(QByteArray("<launchable type=\"desktop-id\">") + kAppId + ".desktop</launchable>"),
            "the metainfo launchable must name the installed desktop entry");
        QVERIFY2(xml.contains(QByteArray("<release version=\"") + qgetenv("KEYSWARM_VERSION") + '"'),
                 "the metainfo needs a release entry for the project version");
    }

    void licenceIsInstalledAndDeclared()
    {
        // Debian policy: /usr/share/doc/PACKAGE/copyright, in the machine-readable format, with
        // the licence of the top-level LICENSE (MIT, which that format calls Expat).
        QFile copyright(installed(QStringLiteral("usr/share/doc/keyswarm/copyright")));
        QVERIFY2(copyright.open(QIODevice::ReadOnly), qPrintable(copyright.fileName()));
        const QByteArray text = copyright.readAll();
        QVERIFY(
            text.startsWith("Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"));
        QVERIFY(text.contains("\nFiles: *\nCopyright: 2026 The Keyswarm developers\nLicense: Expat\n"));
        QVERIFY(text.contains("\nLicense: Expat\n Permission is hereby granted, free of charge"));
        // The binaries compile in CGAL's GPL-3+ packages: the copyright file says so, with that
        // licence as a stand-alone paragraph.
        QVERIFY(text.contains("GNU General Public License, version 3 or later"));
        QVERIFY(text.contains("\n\nLicense: GPL-3+\n"));
        // The licence text itself is LICENSE's, line for line (indented by one space, "." for
        // blank lines).
        QFile license(QDir(sourceDir()).filePath(QStringLiteral("LICENSE")));
        QVERIFY(license.open(QIODevice::ReadOnly));
        const QList<QByteArray> licenseLines = license.readAll().split('\n');
        const qsizetype permission =
            licenseLines.indexOf("Permission is hereby granted, free of charge, to any "
                                 "person obtaining a copy");
        QVERIFY(permission > 0);
        QByteArray indented;
        for (qsizetype i = permission; i < licenseLines.size(); ++i)
            if (i + 1 < licenseLines.size() || !licenseLines[i].isEmpty())
                indented += licenseLines[i].isEmpty() ? QByteArray(" .\n") : " " + licenseLines[i] + "\n";
        QVERIFY2(text.endsWith(indented), "the copyright file's licence text differs from LICENSE");
        QVERIFY(licenseLines.contains("Copyright 2026 The Keyswarm developers"));

        QFile metainfo(
            installed(QStringLiteral("usr/share/metainfo/%1.metainfo.xml").arg(QLatin1String(kAppId))));
        QVERIFY(metainfo.open(QIODevice::ReadOnly));
        QVERIFY2(metainfo.readAll().contains("<project_license>MIT</project_license>"),
                 "the metainfo must declare the project licence");
    }

    void mimeTypeRecognisesDocumentsByNameAndContent()
    {
        const QString mimeDir = installed(QStringLiteral("usr/share/mime"));
        const RunResult updated =
            run(QStringLiteral("update-mime-database"), {mimeDir}, m_work.path(), toolEnvironment(), 120000);
        QVERIFY2(updated.ok() && !updated.err.contains(QLatin1String("rror")),
                 qPrintable(updated.describe(QStringLiteral("update-mime-database"))));

        // QMimeDatabase reads XDG_DATA_DIRS when first used, which is here: it then sees the
        // installed type beside the system's.
        const QString home = m_work.filePath(QStringLiteral("xdg-home"));
        QDir().mkpath(home);
        qputenv("XDG_DATA_HOME", home.toLocal8Bit());
        qputenv("XDG_DATA_DIRS",
                (installed(QStringLiteral("usr/share")) + QStringLiteral(":/usr/share")).toLocal8Bit());
        const QMimeDatabase db;
        const QMimeType type = db.mimeTypeForName(QStringLiteral("application/x-keyswarm"));
        QVERIFY2(type.isValid(), "application/x-keyswarm is not known after installing the package");
        QVERIFY(type.inherits(QStringLiteral("application/json")));

        // The hand-written examples, and a document as the writer saves it (keys sorted, so
        // "format" is not first).
        const QString saveDir = scratchDir(QStringLiteral("save"));
        const RunResult saved = run(
            installed(QStringLiteral("usr/bin/keyswarm")),
            {QStringLiteral("quick"), QStringLiteral("--text"), QStringLiteral("Hi"),
             QStringLiteral("--particles"), QStringLiteral("200"), QStringLiteral("--frames"),
             QStringLiteral("0-0"), QStringLiteral("--size"), QStringLiteral("32x18"), QStringLiteral("-o"),
             QStringLiteral("out"), QStringLiteral("--save"), QStringLiteral("saved.keyswarm")},
            saveDir, toolEnvironment(), 120000);
        QVERIFY2(saved.ok(), qPrintable(saved.describe(QStringLiteral("keyswarm quick --save"))));
        QStringList documents{QDir(saveDir).filePath(QStringLiteral("saved.keyswarm"))};
        const QStringList examples =
            QDir(examplesDir()).entryList({QStringLiteral("*.keyswarm")}, QDir::Files);
        QVERIFY(!examples.isEmpty());
        for (const QString& name : examples)
            documents << QDir(examplesDir()).filePath(name);
        for (const QString& path : documents) {
            const QString name = QFileInfo(path).fileName();
            QCOMPARE(db.mimeTypeForFile(path).name(), type.name());
            // Renamed without the extension, the "format": "keyswarm" magic still finds it.
            const QString bare =
                m_work.filePath(QStringLiteral("bare-") + QFileInfo(name).completeBaseName());
            QVERIFY(QFile::copy(path, bare));
            QVERIFY2(
                db.mimeTypeForFile(bare, QMimeDatabase::MatchContent).name() == type.name(),
                qPrintable(name + QStringLiteral(" is not recognised by content (is \"format\" within the "
                                                 "first 16 KiB?)")));
        }
        // Other JSON is not taken for a scene.
        QVERIFY(
            db.mimeTypeForData(QByteArray("{\n    \"format\": \"other\",\n    \"version\": 1\n}\n")).name() !=
            type.name());
    }

    void installedBinaryRunsOutsideTheSourceTree()
    {
        const QString keyswarm = installed(QStringLiteral("usr/bin/keyswarm"));
        const RunResult version = run(keyswarm, {QStringLiteral("--version")},
                                      scratchDir(QStringLiteral("version")), toolEnvironment(), 60000);
        QVERIFY2(version.ok(), qPrintable(version.describe(QStringLiteral("keyswarm --version"))));
        QCOMPARE(version.out.trimmed(),
                 QStringLiteral("keyswarm ") + qEnvironmentVariable("KEYSWARM_VERSION"));
    }

    void installedPythonModuleImports()
    {
        // Issue 27: the module lands where Debian's python3 looks (/usr/lib/python3/dist-packages);
        // here that folder of the scratch root is put on its path instead.
        const QString packages = installed(QStringLiteral("usr/lib/python3/dist-packages"));
        QVERIFY2(QFileInfo(QDir(packages).filePath(QStringLiteral("keyswarm.pyi"))).isFile(), qPrintable(packages));
        QProcessEnvironment env = toolEnvironment();
        env.insert(QStringLiteral("PYTHONPATH"), packages);
        env.insert(QStringLiteral("PYTHONNOUSERSITE"), QStringLiteral("1"));
        const RunResult imported =
            run(QStringLiteral("/usr/bin/python3"),
                {QStringLiteral("-c"), QStringLiteral("import keyswarm; d = keyswarm.example('howdy'); "
                                                      "print(keyswarm.__file__, len(d.forces))")},
                scratchDir(QStringLiteral("python")), env, 120000);
        QVERIFY2(imported.ok(), qPrintable(imported.describe(QStringLiteral("python3 -c 'import keyswarm'"))));
        QVERIFY2(imported.out.trimmed().startsWith(packages) && imported.out.trimmed().endsWith(QStringLiteral(" 3")),
                 qPrintable(imported.out));
    }

    void installedExamplesValidateAndRender()
    {
        const QString keyswarm = installed(QStringLiteral("usr/bin/keyswarm"));
        const QStringList examples =
            QDir(examplesDir()).entryList({QStringLiteral("*.keyswarm")}, QDir::Files);
        QVERIFY(!examples.isEmpty());
        for (const QString& name : examples) {
            // Assets (image-morph.png) resolve beside the installed document.
            const QString path = QDir(examplesDir()).filePath(name);
            const RunResult validated =
                run(keyswarm, {QStringLiteral("validate"), path}, scratchDir(QStringLiteral("validate")),
                    toolEnvironment(), 120000);
            QVERIFY2(validated.ok(),
                     qPrintable(validated.describe(QStringLiteral("keyswarm validate ") + name)));

            const QString workDir =
                scratchDir(QStringLiteral("render-") + QFileInfo(name).completeBaseName());
            const RunResult rendered =
                run(keyswarm,
                    {QStringLiteral("render"), path, QStringLiteral("-o"), QStringLiteral("frames"),
                     QStringLiteral("--frames"), QStringLiteral("1-2"), QStringLiteral("--size"),
                     QStringLiteral("160x90")},
                    workDir, toolEnvironment(), 300000);
            QVERIFY2(rendered.ok(), qPrintable(rendered.describe(QStringLiteral("keyswarm render ") + name)));
            const QDir frames(QDir(workDir).filePath(QStringLiteral("frames")));
            QVERIFY2(frames.exists(QStringLiteral("manifest.json")), qPrintable(frames.path()));
            const QStringList pngs = frames.entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
            QCOMPARE(pngs.size(), 2);
            for (const QString& png : pngs) {
                QImageReader reader(frames.filePath(png));
                QCOMPARE(reader.size(), QSize(160, 90));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestPackage)
#include "test_package.moc"
