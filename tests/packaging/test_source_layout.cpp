// The libraries' boundaries, read from the sources: a header that says "Private to keyswarm_X" is
// included only by X's own files and X's white-box tests (tests/unit/<module>/, the sim bench), and each library
// includes only what lies below it (base <- geometry <- sim <- core <- ui), with no Qt under core and
// no widgets or OpenGL in core. All four core libraries share core/ as their include root, so this
// test is what keeps a private header from being included by accident.

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QHash>
#include <QRegularExpression>
#include <QTest>

namespace {

/// The library a source file belongs to, by folder ("" for files no rule covers).
QString libraryOf(const QString& rel)
{
    static const QList<std::pair<QString, QString>> prefixes = {
        {QStringLiteral("core/base/"), QStringLiteral("keyswarm_base")},
        {QStringLiteral("core/geometry/"), QStringLiteral("keyswarm_geometry")},
        {QStringLiteral("core/sim/"), QStringLiteral("keyswarm_sim")},
        {QStringLiteral("core/"), QStringLiteral("keyswarm_core")},
        {QStringLiteral("ui/"), QStringLiteral("keyswarm_ui")},
        {QStringLiteral("app/"), QStringLiteral("app")},
        {QStringLiteral("tests/unit/geometry/"), QStringLiteral("tests:keyswarm_geometry")},
        {QStringLiteral("tests/unit/sim/"), QStringLiteral("tests:keyswarm_sim")},
        // The step bench gives its reference loop the engine's own SIMD clones (same ISA dispatch).
        {QStringLiteral("tests/bench/"), QStringLiteral("tests:keyswarm_sim")},
        {QStringLiteral("tests/unit/"), QStringLiteral("tests:keyswarm_core")},
        {QStringLiteral("tests/"), QStringLiteral("tests")},
    };
    for (const auto& [prefix, lib] : prefixes)
        if (rel.startsWith(prefix))
            return lib;
    return {};
}

/// The core module folders a library may include from.
QStringList allowedModules(const QString& lib)
{
    const QStringList base{QStringLiteral("base")};
    const QStringList geometry = base + QStringList{QStringLiteral("geometry")};
    const QStringList sim = geometry + QStringList{QStringLiteral("sim")};
    if (lib == QLatin1String("keyswarm_base"))
        return base;
    if (lib == QLatin1String("keyswarm_geometry"))
        return geometry;
    if (lib == QLatin1String("keyswarm_sim"))
        return sim;
    return sim + QStringList{QStringLiteral("document"), QStringLiteral("importers"), QStringLiteral("render")};
}

struct Source
{
    QString rel;
    QString text;
};

QList<Source> sources(const QDir& root)
{
    QList<Source> out;
    for (const QString& dir : {QStringLiteral("core"), QStringLiteral("ui"), QStringLiteral("app"), QStringLiteral("tests")}) {
        QDirIterator it(root.filePath(dir), {QStringLiteral("*.h"), QStringLiteral("*.cpp")}, QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext()) {
            QFile f(it.next());
            if (f.open(QIODevice::ReadOnly))
                out.append({root.relativeFilePath(f.fileName()), QString::fromUtf8(f.readAll())});
        }
    }
    return out;
}

} // namespace

class TestSourceLayout : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        m_root = QDir(qEnvironmentVariable("KEYSWARM_SOURCE_DIR"));
        QVERIFY2(m_root.exists(QStringLiteral("core/sim")), "KEYSWARM_SOURCE_DIR is not the source tree");
        m_sources = sources(m_root);
        QVERIFY(m_sources.size() > 200);
    }

    void privateHeadersStayInTheirLibrary()
    {
        static const QRegularExpression marker(QStringLiteral("^// Private to (keyswarm_\\w+)"),
                                               QRegularExpression::MultilineOption);
        QHash<QString, QString> owner; // "sim/world_impl.h" -> keyswarm_sim
        for (const Source& s : m_sources)
            if (s.rel.startsWith(QStringLiteral("core/")) && s.rel.endsWith(QStringLiteral(".h")))
                if (const auto m = marker.match(s.text); m.hasMatch()) {
                    QCOMPARE(m.captured(1), libraryOf(s.rel)); // the marker names the right library
                    owner.insert(s.rel.mid(5), m.captured(1));
                }
        QVERIFY2(owner.size() >= 8, qPrintable(QStringLiteral("only %1 private headers found").arg(owner.size())));

        static const QRegularExpression include(QStringLiteral("^#include \"([^\"]+)\""), QRegularExpression::MultilineOption);
        QStringList wrong;
        for (const Source& s : m_sources) {
            const QString lib = libraryOf(s.rel);
            for (auto it = include.globalMatch(s.text); it.hasNext();) {
                const QString header = it.next().captured(1);
                const auto o = owner.constFind(header);
                if (o != owner.constEnd() && lib != *o && lib != QStringLiteral("tests:") + *o)
                    wrong.append(QStringLiteral("%1 includes %2 (private to %3)").arg(s.rel, header, *o));
            }
        }
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join(QStringLiteral("; "))));
    }

    void librariesIncludeOnlyWhatLiesBelow()
    {
        static const QRegularExpression include(QStringLiteral("^#include [\"<]([^\">]+)[\">]"),
                                                QRegularExpression::MultilineOption);
        const QStringList modules{QStringLiteral("base"), QStringLiteral("geometry"), QStringLiteral("sim"),
                                  QStringLiteral("document"), QStringLiteral("importers"), QStringLiteral("render")};
        QStringList wrong;
        for (const Source& s : m_sources) {
            const QString lib = libraryOf(s.rel);
            if (!lib.startsWith(QStringLiteral("keyswarm_")) || lib == QLatin1String("keyswarm_ui"))
                continue;
            const bool engine = lib != QLatin1String("keyswarm_core"); // base, geometry, sim: no Qt at all
            for (auto it = include.globalMatch(s.text); it.hasNext();) {
                const QString header = it.next().captured(1);
                const QString module = header.section(QLatin1Char('/'), 0, 0);
                if (header.contains(QLatin1Char('/')) && modules.contains(module) && !allowedModules(lib).contains(module))
                    wrong.append(QStringLiteral("%1 (%2) includes %3").arg(s.rel, lib, header));
                const bool qt = header.startsWith(QLatin1Char('Q')) || header.startsWith(QStringLiteral("Qt"));
                if (engine && qt)
                    wrong.append(QStringLiteral("%1 (%2) includes Qt's %3").arg(s.rel, lib, header));
                if (!engine && (header.startsWith(QStringLiteral("QtWidgets")) || header.startsWith(QStringLiteral("QOpenGL"))
                                || header == QLatin1String("QWidget") || header == QLatin1String("QApplication")))
                    wrong.append(QStringLiteral("%1 (%2) includes %3: core has no widgets or OpenGL").arg(s.rel, lib, header));
            }
        }
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join(QStringLiteral("; "))));
    }

private:
    QDir m_root;
    QList<Source> m_sources;
};

QTEST_GUILESS_MAIN(TestSourceLayout)
#include "test_source_layout.moc"
