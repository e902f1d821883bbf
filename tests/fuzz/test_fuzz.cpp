// A bounded fuzz stage (issue 13): structure-aware mutations of every bundled example, with fixed
// seeds so every run tries the same inputs.
// * 2,500 mutated documents go through exactly what `keyswarm validate` does (SceneReader::read,
//   then toSceneDef), in-process because starting the binary costs more than validating: only the
//   bad-input exceptions may come out, each case within its time limit.
// * 150 of them go through `keyswarm validate` itself and 200 through a 1-3 frame `keyswarm render`
//   (in parallel pairs): no crash, no run over its limit, exit 0 or 2, and with 2 exactly one line
//   on stderr and no output folder.
// * 60 mutated copies of a real cache go through `render --from-cache` (issue 29): entries that
//   are links leading out, FIFOs or directories, cut or changed PLYs, bad frame entries; the same
//   contract, and a FIFO must not hold a run past its limit.
// * 1,500 mutated mesh files (OBJ, ASCII and binary PLY and STL, OFF) through readMesh in-process,
//   each within its time limit: hostile counts, list lengths, binary headers (issue 29).
// * Fixed cases for the classes a mutation cannot reach: a self-crossing SVG, a cut PNG, a cache
//   naming a file outside its folder, Ctrl-C while reading.

#include "cli_runner.h"
#include "document/document_error.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "geometry/mesh.h"
#include "geometry/mesh_sampling.h"
#include "geometry/shape_error.h"
#include "importers/import_error.h"
#include "sim/validation_error.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <csignal>
#include <random>
#include <sys/stat.h>

namespace {

constexpr int kInProcessCases = 2500;
constexpr int kValidateRuns = 150;
constexpr int kRenderRuns = 200;
constexpr int kCacheRuns = 60;
constexpr qint64 kCaseLimitMs = 10000;   ///< one in-process validation
constexpr int kProcessLimitMs = 30000;   ///< one keyswarm run
constexpr qint64 kStageBudgetMs = 200000; ///< the whole stage

const QStringList kExamples{QStringLiteral("howdy"), QStringLiteral("letter-s"), QStringLiteral("image-morph"),
                            QStringLiteral("morph-square-triangle"), QStringLiteral("obstacles")};

/// Every value of a JSON tree, as a path of keys (strings) and indexes (numbers).
void collectPaths(const QJsonValue& v, QVariantList path, QList<QVariantList>& out)
{
    out.append(path);
    if (v.isObject()) {
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            QVariantList p = path;
            p.append(it.key());
            collectPaths(it.value(), p, out);
        }
    } else if (v.isArray()) {
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            QVariantList p = path;
            p.append(static_cast<qlonglong>(i));
            collectPaths(a[i], p, out);
        }
    }
}

/// `root` with the value at `path` replaced by what `edit` makes of it (an undefined result
/// removes it).
QJsonValue edited(const QJsonValue& root, const QVariantList& path, qsizetype depth,
                  const std::function<QJsonValue(const QJsonValue&)>& edit)
{
    if (depth == path.size())
        return edit(root);
    const QVariant step = path[depth];
    if (root.isObject()) {
        QJsonObject o = root.toObject();
        const QString key = step.toString();
        const QJsonValue v = edited(o.value(key), path, depth + 1, edit);
        if (v.isUndefined())
            o.remove(key);
        else
            o[key] = v;
        return o;
    }
    QJsonArray a = root.toArray();
    const qsizetype i = step.toLongLong();
    const QJsonValue v = edited(a[i], path, depth + 1, edit);
    if (v.isUndefined())
        a.removeAt(i);
    else
        a[i] = v;
    return a;
}

class Mutator
{
public:
    explicit Mutator(std::uint32_t seed) : m_rng(seed) {}

    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(m_rng); }

    /// One to three structure-aware mutations of `doc`, or (one case in ten) a raw byte mutation.
    /// `mild` keeps to number changes that leave most documents valid (for renders).
    QByteArray mutate(const QJsonObject& doc, bool mild)
    {
        QJsonValue root = doc;
        const int count = 1 + pick(3);
        for (int m = 0; m < count; ++m) {
            QList<QVariantList> paths;
            collectPaths(root, {}, paths);
            const QVariantList path = paths[pick(static_cast<int>(paths.size()))];
            if (path.isEmpty())
                continue;
            root = edited(root, path, 0, [&](const QJsonValue& v) { return mild ? mildly(v) : wildly(v); });
        }
        QByteArray text = QJsonDocument(root.toObject()).toJson(QJsonDocument::Compact);
        if (!mild && pick(10) == 0)
            text = rawMutation(text);
        return text;
    }

private:
    QJsonValue mildly(const QJsonValue& v)
    {
        if (!v.isDouble())
            return v;
        static const double factors[] = {0.0, 0.5, 0.9, 1.1, 2.0, -1.0};
        return v.toDouble() * factors[pick(6)];
    }

    QJsonValue wildly(const QJsonValue& v)
    {
        static const double numbers[] = {0.0, -1.0, 1.0, 0.5, 1e308, -1e308, 1.0e6 + 1, 9007199254740993.0,
                                         4294967296.0, 1e-300, 255, 20000001};
        switch (pick(9)) {
        case 0:
            return numbers[pick(12)];
        case 1:
            return QJsonValue(QJsonValue::Undefined); // remove it
        case 2:
            return QJsonValue(QJsonValue::Null);
        case 3:
            return QStringLiteral("bogus");
        case 4:
            return QJsonArray{1, 2};
        case 5:
            return QJsonObject{{QStringLiteral("unknownKey"), 1}};
        case 6:
            if (v.isArray() && !v.toArray().isEmpty()) {
                QJsonArray a = v.toArray();
                a.append(a[pick(static_cast<int>(a.size()))]);
                return a;
            }
            return v;
        case 7:
            if (v.isObject()) {
                QJsonObject o = v.toObject();
                o[QStringLiteral("typo")] = true;
                return o;
            }
            return !v.toBool();
        default:
            return v.isDouble() ? QJsonValue(v.toDouble() * (pick(2) ? 1000.0 : -3.0)) : QJsonValue(true);
        }
    }

    QByteArray rawMutation(QByteArray text)
    {
        if (text.isEmpty())
            return text;
        const int at = pick(static_cast<int>(text.size()));
        switch (pick(4)) {
        case 0:
            return text.left(at); // truncated
        case 1:
            text[at] = static_cast<char>(pick(256));
            return text;
        case 2: {
            // The first key of an object written twice.
            const qsizetype brace = text.indexOf("{\"", at);
            const qsizetype colon = brace < 0 ? -1 : text.indexOf(':', brace);
            if (colon < 0)
                return text;
            return text.left(brace + 1) + text.mid(brace + 1, colon - brace) + "0," + text.mid(brace + 1);
        }
        default:
            return text.left(at) + "\"\\u0000\\n\"" + text.mid(at);
        }
    }

    std::mt19937 m_rng;
};

/// Issue 29: mutations of a cache folder for `render --from-cache` (the folder is a copy; its
/// manifest names two or more frames). Entries become links leading out of the folder, FIFOs,
/// directories; PLYs are cut or get a byte changed; frame entries get a "ply" that is empty or not
/// a string, frame numbers and counts of the wrong type or range, or are duplicated.
class CacheMutator
{
public:
    explicit CacheMutator(std::uint32_t seed) : m_rng(seed) {}

    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(m_rng); }

    /// Mutates `dir` once or twice; false when a mutation could not be made (then `dir` holds those
    /// made before it). `outside` is a file
    /// outside the folder for links to point to. *mayWrite: the mutation may be found only while
    /// drawing (a damaged PLY header), after frames were written.
    bool mutate(const QString& dir, const QString& outside, bool* mayWrite)
    {
        const QString manifestPath = QDir(dir).filePath(QStringLiteral("manifest.json"));
        const int count = 1 + pick(2);
        for (int m = 0; m < count; ++m) {
            QJsonObject manifest = QJsonDocument::fromJson(readAll(manifestPath)).object();
            QJsonArray frames = manifest.value(QStringLiteral("frames")).toArray();
            if (frames.isEmpty())
                return true;
            const int index = pick(static_cast<int>(frames.size()));
            QJsonObject frame = frames[index].toObject();
            const QString ply = QDir(dir).filePath(frame.value(QStringLiteral("ply")).toString());
            const QByteArray plyName = QFile::encodeName(ply);
            bool editManifest = false;
            switch (pick(12)) {
            case 0: // a PLY that leads out of the folder
                if (!QFile::remove(ply) || !QFile::link(outside, ply))
                    return false;
                break;
            case 1: // the manifest leads out of the folder
                if (!QFile::remove(manifestPath) || !QFile::link(outside, manifestPath))
                    return false;
                return true;
            case 2: // a PLY that is a FIFO
                if (!QFile::remove(ply) || ::mkfifo(plyName.constData(), 0644) != 0)
                    return false;
                break;
            case 3: // the manifest is a FIFO
                if (!QFile::remove(manifestPath) || ::mkfifo(QFile::encodeName(manifestPath).constData(), 0644) != 0)
                    return false;
                return true;
            case 4: // a PLY that is a directory
                if (!QFile::remove(ply) || !QDir().mkpath(ply))
                    return false;
                break;
            case 5: { // a PLY cut short
                QFile f(ply);
                if (!f.open(QIODevice::ReadWrite) || !f.resize(pick(static_cast<int>(std::max<qint64>(1, f.size())))))
                    return false;
                break;
            }
            case 6: { // a byte of a PLY changed (in its header: found while drawing)
                QByteArray bytes = readAll(ply);
                if (bytes.isEmpty())
                    return false;
                const int header = static_cast<int>(std::max<qsizetype>(1, bytes.indexOf("end_header\n") + 11));
                const int at = pick(2) == 0 ? pick(header) : pick(static_cast<int>(bytes.size()));
                bytes[at] = static_cast<char>(bytes[at] ^ (1 + pick(255)));
                *mayWrite = true;
                QFile f(ply);
                if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size())
                    return false;
                break;
            }
            case 7: { // a "ply" that is not a file name
                const QJsonValue values[] = {QString(), 7, QJsonValue::Null, QJsonArray{}, QJsonObject{},
                                             QStringLiteral("../cache/x.ply"), QStringLiteral("a/b.ply"), true};
                frame[QStringLiteral("ply")] = values[pick(8)];
                editManifest = true;
                break;
            }
            case 8: { // a frame number of the wrong type or range
                const QJsonValue values[] = {-1, 1e7, 1.5, QStringLiteral("3"), 1e300, QJsonValue::Null};
                frame[QStringLiteral("frame")] = values[pick(6)];
                editManifest = true;
                break;
            }
            case 9: { // a particle count of the wrong type or range
                const QJsonValue values[] = {-1, 1e12, 0, QStringLiteral("x"), 1e300, 3.5};
                frame[QStringLiteral("particleCount")] = values[pick(6)];
                editManifest = true;
                break;
            }
            case 10: // a PLY gone
                if (!QFile::remove(ply))
                    return false;
                break;
            default: // a frame listed twice
                frames.append(frame);
                editManifest = true;
                break;
            }
            if (editManifest) {
                frames[index] = frame;
                manifest[QStringLiteral("frames")] = frames;
                if (!QFile::remove(manifestPath) || !writeAll(manifestPath, QJsonDocument(manifest).toJson()))
                    return false;
            }
        }
        return true;
    }

private:
    std::mt19937 m_rng;
};

bool isOneLine(const QString& err)
{
    return err.endsWith(QLatin1Char('\n')) && err.count(QLatin1Char('\n')) == 1;
}

} // namespace

class TestFuzz : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    QElapsedTimer m_stage;
    std::vector<QJsonObject> m_examples;

    QString writeCase(const QString& name, const QByteArray& bytes)
    {
        const QString path = m_tmp.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            return {};
        return path;
    }

    /// Runs keyswarm with each argument list, two at a time, and checks the contract of each.
    void runPairs(const QList<QStringList>& runs, const QStringList& outDirs)
    {
        for (qsizetype i = 0; i < runs.size(); i += 2) {
            QProcess procs[2];
            QElapsedTimer timers[2];
            const qsizetype n = std::min<qsizetype>(2, runs.size() - i);
            for (qsizetype k = 0; k < n; ++k) {
                procs[k].setProcessEnvironment(headlessEnvironment());
                procs[k].setWorkingDirectory(m_tmp.path());
                timers[k].start();
                procs[k].start(keyswarmExe(), runs[i + k]);
            }
            for (qsizetype k = 0; k < n; ++k) {
                const QString what = runs[i + k].join(QLatin1Char(' '));
                if (!procs[k].waitForFinished(kProcessLimitMs)) {
                    procs[k].kill();
                    procs[k].waitForFinished();
                    QFAIL(qPrintable(QStringLiteral("over its time limit: ") + what));
                }
                const QString err = QString::fromLocal8Bit(procs[k].readAllStandardError());
                QVERIFY2(procs[k].exitStatus() == QProcess::NormalExit, qPrintable(QStringLiteral("crashed: ") + what));
                const int code = procs[k].exitCode();
                QVERIFY2(code == 0 || code == 2, qPrintable(QStringLiteral("exit %1: %2: %3").arg(code).arg(what, err)));
                if (code == 2) {
                    QVERIFY2(isOneLine(err), qPrintable(QStringLiteral("not one line: %1: %2").arg(what, err)));
                    if (!outDirs[i + k].isEmpty())
                        QVERIFY2(!QFileInfo::exists(outDirs[i + k]), qPrintable(QStringLiteral("wrote output: ") + what));
                } else {
                    QVERIFY2(err.isEmpty(), qPrintable(QStringLiteral("stderr on success: %1: %2").arg(what, err)));
                }
            }
        }
    }

private slots:
    void initTestCase()
    {
        QVERIFY(QFile::exists(keyswarmExe()));
        QVERIFY(m_tmp.isValid());
        m_stage.start();
        for (const QString& name : kExamples)
            m_examples.push_back(QJsonDocument::fromJson(readAll(example(name))).object());
        // image-morph's image is referenced beside the document.
        QVERIFY(QFile::copy(sourcePath(QStringLiteral("resources/examples/image-morph.png")),
                            m_tmp.filePath(QStringLiteral("image-morph.png"))));
    }

    void mutatedDocumentsInProcess()
    {
        Mutator mutator(13);
        const QDir base(m_tmp.path());
        int accepted = 0;
        for (int c = 0; c < kInProcessCases; ++c) {
            const QByteArray doc = mutator.mutate(m_examples[static_cast<std::size_t>(c) % m_examples.size()], false);
            QElapsedTimer timer;
            timer.start();
            QString failure;
            try {
                const ks::doc::Scene scene = ks::doc::SceneReader::read(doc);
                ks::doc::toSceneDef(scene, base);
                ++accepted;
            } catch (const ks::doc::DocumentError& e) {
                if (e.message().isEmpty())
                    failure = QStringLiteral("empty message");
            } catch (const ks::sim::ValidationError&) {
            } catch (const ks::importers::ImportError&) {
            } catch (const ks::geometry::ShapeError&) {
            } catch (const std::exception& e) {
                failure = QStringLiteral("not a bad-input error: ") + QString::fromLocal8Bit(e.what());
            }
            if (!failure.isEmpty() || timer.elapsed() > kCaseLimitMs) {
                writeCase(QStringLiteral("failing-%1.keyswarm").arg(c), doc);
                QFAIL(qPrintable(QStringLiteral("case %1 (%2 ms): %3; kept in %4")
                                     .arg(c)
                                     .arg(timer.elapsed())
                                     .arg(failure, m_tmp.path())));
            }
        }
        qInfo("%d mutated documents, %d accepted", kInProcessCases, accepted);
    }

    // Issue 29: mesh files mutated where readers trust them (counts, list lengths, binary
    // headers, indices), read in-process: only ShapeError may come out, each case within its
    // limit, whatever a count claims (the bytes bound the work).
    void mutatedMeshes()
    {
        std::vector<std::pair<QByteArray, std::string>> seeds;
        seeds.emplace_back(readAll(sourcePath(QStringLiteral("resources/examples/torus.ply"))), "ply");
        seeds.emplace_back("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n", "obj");
        seeds.emplace_back("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", "off");
        seeds.emplace_back("solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                           "endloop\nendfacet\nendsolid t\n", "stl");
        QByteArray binaryPly("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                             "end_header\n");
        const float corners[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
        binaryPly.append(reinterpret_cast<const char*>(corners), sizeof corners);
        const std::int32_t faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
        for (const auto& f : faces) {
            binaryPly.append('\x03');
            binaryPly.append(reinterpret_cast<const char*>(f), sizeof f);
        }
        seeds.emplace_back(binaryPly, "ply");
        QByteArray binaryStl(80, 's');
        const std::uint32_t one = 1;
        binaryStl.append(reinterpret_cast<const char*>(&one), 4);
        const float facet[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
        binaryStl.append(reinterpret_cast<const char*>(facet), sizeof facet);
        binaryStl.append("\0\0", 2);
        seeds.emplace_back(binaryStl, "stl");

        const QList<QByteArray> hostile{"-1", "0", "-2147483649", "4294967295", "1000000000", "18446744073709551615",
                                        "1e308", "nan", "3.5", "", "99999999999999999999999"};
        std::mt19937_64 rng(29);
        constexpr int kMeshCases = 1500;
        int accepted = 0;
        for (int c = 0; c < kMeshCases; ++c) {
            const auto& [seed, format] = seeds[static_cast<std::size_t>(c) % seeds.size()];
            QByteArray bytes = seed;
            const int edits = 1 + static_cast<int>(rng() % 3);
            for (int e = 0; e < edits && !bytes.isEmpty(); ++e) {
                const auto at = static_cast<qsizetype>(rng() % static_cast<std::uint64_t>(bytes.size()));
                switch (rng() % 6) {
                case 0: { // a number token becomes a hostile one
                    qsizetype b = at;
                    while (b > 0 && !std::isspace(static_cast<unsigned char>(bytes[b - 1])))
                        --b;
                    qsizetype end = at;
                    while (end < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[end])))
                        ++end;
                    bytes.replace(b, end - b, hostile[static_cast<qsizetype>(rng() % static_cast<std::uint64_t>(hostile.size()))]);
                    break;
                }
                case 1: // a binary count or index becomes 0xFFFFFFFF or 0x80000000
                    bytes.replace(at, std::min<qsizetype>(4, bytes.size() - at), rng() % 2 ? "\xFF\xFF\xFF\xFF" : QByteArray("\x00\x00\x00\x80", 4));
                    break;
                case 2:
                    bytes[at] = static_cast<char>(rng());
                    break;
                case 3:
                    bytes.truncate(at);
                    break;
                case 4: { // a line repeated up to 2000 times
                    const qsizetype b = bytes.lastIndexOf('\n', at) + 1;
                    const qsizetype end = bytes.indexOf('\n', at);
                    if (end > b)
                        bytes.insert(end + 1, bytes.mid(b, end + 1 - b).repeated(1 + static_cast<int>(rng() % 2000)));
                    break;
                }
                default: // a byte-order mark or tabs, which readers must take
                    if (rng() % 2)
                        bytes.prepend("\xEF\xBB\xBF");
                    else
                        bytes.replace(' ', '\t');
                    break;
                }
            }
            QElapsedTimer timer;
            timer.start();
            QString failure;
            try {
                const ks::geometry::Mesh mesh =
                    ks::geometry::readMesh(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), format);
                ks::geometry::MeshSampler::check(mesh, mesh.closed ? ks::geometry::MeshFill::Volume : ks::geometry::MeshFill::Surface);
                ++accepted;
            } catch (const ks::geometry::ShapeError& e) {
                if (QString::fromStdString(e.what()).contains(QLatin1Char('\n')))
                    failure = QStringLiteral("a message of more than one line");
            } catch (const std::exception& e) {
                failure = QStringLiteral("not a bad-input error: ") + QString::fromLocal8Bit(e.what());
            }
            if (!failure.isEmpty() || timer.elapsed() > kCaseLimitMs) {
                const QString name = QStringLiteral("failing-mesh-%1.%2").arg(c).arg(QString::fromStdString(format));
                writeCase(name, bytes);
                QFAIL(qPrintable(QStringLiteral("mesh case %1 (%2 ms): %3; kept as %4 in %5")
                                     .arg(c)
                                     .arg(timer.elapsed())
                                     .arg(failure, name, m_tmp.path())));
            }
        }
        qInfo("%d mutated meshes, %d accepted", kMeshCases, accepted);
    }

    void mutatedDocumentsThroughValidate()
    {
        Mutator mutator(131);
        QList<QStringList> runs;
        for (int c = 0; c < kValidateRuns; ++c) {
            const QString file = writeCase(QStringLiteral("v%1.keyswarm").arg(c),
                                           mutator.mutate(m_examples[static_cast<std::size_t>(c) % m_examples.size()], false));
            runs.append({QStringLiteral("validate"), file});
        }
        runPairs(runs, QStringList(runs.size(), QString()));
    }

    void mutatedDocumentsThroughRender()
    {
        Mutator mutator(1313);
        QList<QStringList> runs;
        QStringList outs;
        for (int c = 0; c < kRenderRuns; ++c) {
            const bool mild = c % 2 == 0;
            const QString file = writeCase(QStringLiteral("r%1.keyswarm").arg(c),
                                           mutator.mutate(m_examples[static_cast<std::size_t>(c) % m_examples.size()], mild));
            const QString out = m_tmp.filePath(QStringLiteral("r%1-out").arg(c));
            outs.append(out);
            runs.append({QStringLiteral("render"), file, QStringLiteral("-o"), out, QStringLiteral("--frames"),
                         QStringLiteral("0-%1").arg(c % 3), QStringLiteral("--size"), QStringLiteral("32x18"),
                         QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--progress"),
                         QStringLiteral("none")});
        }
        runPairs(runs, outs);
    }

    void mutatedCachesThroughRender()
    {
        // One small real cache, then kCacheRuns mutated copies of it through `render --from-cache`.
        const QString cache = m_tmp.filePath(QStringLiteral("real-cache"));
        const CliResult made = runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                            QStringLiteral("-o"), cache, QStringLiteral("--size"),
                                            QStringLiteral("32x18"), QStringLiteral("--frames"),
                                            QStringLiteral("30-32"), QStringLiteral("--ply"),
                                            QStringLiteral("--progress"), QStringLiteral("none")},
                                           m_tmp.path(), kProcessLimitMs);
        KS_EXPECT_EXIT(made, 0);
        // What a link leading out points to: a real PLY of the same cache (so only its place is wrong).
        const QString outside = m_tmp.filePath(QStringLiteral("outside.ply"));
        QVERIFY(QFile::copy(QDir(cache).filePath(QStringLiteral("frame_0030.ply")), outside));
        CacheMutator mutator(29);
        QList<QStringList> runs;
        QStringList outs;
        for (int c = 0; c < kCacheRuns; ++c) {
            const QString dir = m_tmp.filePath(QStringLiteral("c%1").arg(c));
            QVERIFY(copyFolder(cache, dir));
            bool mayWrite = false;
            // A mutation that cannot be made (a second one on an entry the first took apart) leaves
            // the copy as the first made it: still a case.
            mutator.mutate(dir, outside, &mayWrite);
            const QString out = dir + QStringLiteral("-out");
            outs.append(mayWrite ? QString() : out);
            runs.append({QStringLiteral("render"), QStringLiteral("--from-cache"), dir, QStringLiteral("-o"), out,
                         QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--progress"),
                         QStringLiteral("none")});
        }
        runPairs(runs, outs);
    }

    void fixedCases()
    {
        // A self-crossing SVG path of 3000 chords (hung in QPainterPath::simplified before).
        QByteArray d = "M";
        for (int i = 0; i < 3000; ++i) {
            const double a = 2.0 * M_PI * ((i * 1001) % 3000) / 3000.0;
            d += QByteArray::number(50 + 45 * std::cos(a)) + ' ' + QByteArray::number(50 + 45 * std::sin(a)) + ' ';
        }
        const QString svg = writeCase(QStringLiteral("star.svg"),
                                      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\"><path d=\"" + d +
                                          "Z\"/></svg>");
        // A PNG cut inside its pixels.
        const QByteArray png = readAll(sourcePath(QStringLiteral("resources/examples/image-morph.png")));
        const QString cut = writeCase(QStringLiteral("cut.png"), png.left(png.indexOf("IDAT") + 40));
        // A cache whose manifest names a file outside it.
        const QString cache = m_tmp.filePath(QStringLiteral("cache"));
        QDir().mkpath(cache);
        writeCase(QStringLiteral("cache/manifest.json"),
                  QJsonDocument(QJsonObject{{QStringLiteral("format"), QStringLiteral("keyswarm-export")},
                                            {QStringLiteral("version"), 1},
                                            {QStringLiteral("frames"),
                                             QJsonArray{QJsonObject{{QStringLiteral("frame"), 0},
                                                                    {QStringLiteral("particleCount"), 1},
                                                                    {QStringLiteral("ply"), QStringLiteral("/etc/passwd")}}}}})
                      .toJson());
        const QList<QStringList> runs{
            {QStringLiteral("quick"), QStringLiteral("--svg"), svg, QStringLiteral("-o"), m_tmp.filePath(QStringLiteral("svg-out"))},
            {QStringLiteral("quick"), QStringLiteral("--image"), cut, QStringLiteral("-o"), m_tmp.filePath(QStringLiteral("png-out"))},
            {QStringLiteral("render"), QStringLiteral("--from-cache"), cache, QStringLiteral("-o"),
             m_tmp.filePath(QStringLiteral("cache-out"))}};
        for (const QStringList& args : runs) {
            const CliResult r = runKeyswarm(args, m_tmp.path(), kProcessLimitMs);
            KS_EXPECT_EXIT(r, 2);
            QVERIFY2(isOneLine(r.err), qPrintable(r.err));
        }

        // Ctrl-C while a big document is still being read.
        QByteArray big = "{\"format\":\"keyswarm\",\"version\":2,\"shapes\":[{\"id\":1,\"name\":\"x\",\"origin\":\"drawn\","
                         "\"polygons\":[{\"outer\":[";
        for (int i = 0; i < 1'900'000; ++i)
            big += i ? ",[0.25,0.5]" : "[0.25,0.5]";
        big += "]}]}]}";
        const QString file = writeCase(QStringLiteral("big.keyswarm"), big);
        QProcess process;
        process.setProcessEnvironment(headlessEnvironment());
        process.start(keyswarmExe(), {QStringLiteral("render"), file, QStringLiteral("-o"), m_tmp.filePath(QStringLiteral("big-out"))});
        QVERIFY(process.waitForStarted());
        if (waitForInterruptHandler(process)) {
            ::kill(static_cast<pid_t>(process.processId()), SIGINT);
            QVERIFY(process.waitForFinished(kProcessLimitMs));
            QCOMPARE(process.exitStatus(), QProcess::NormalExit);
            QCOMPARE(process.exitCode(), 130);
            QVERIFY(isOneLine(QString::fromLocal8Bit(process.readAllStandardError())));
            QVERIFY(!QFileInfo::exists(m_tmp.filePath(QStringLiteral("big-out"))));
        }
    }

    void cleanupTestCase()
    {
        qInfo("fuzz stage: %lld ms", static_cast<long long>(m_stage.elapsed()));
        QVERIFY2(m_stage.elapsed() < kStageBudgetMs, "the stage ran over its time budget");
    }
};

QTEST_MAIN(TestFuzz)
#include "test_fuzz.moc"
