// keyswarm render / quick end to end: frames, manifest, PLY read back against the engine, byte
// determinism across runs and thread counts, Ctrl-C, and quick's last formed frame showing its
// target (text, a real Adwaita icon).

#include "cli_runner.h"
#include "document/scene.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "render/export_manifest.h"
#include "render/srgb.h"
#include "sim/world.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QPainterPath>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QtEndian>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <signal.h>

namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 90;

std::optional<ks::render::ExportManifest> readManifest(const QString& dir)
{
    const QByteArray bytes = readAll(QDir(dir).filePath(QStringLiteral("manifest.json")));
    QString error;
    auto manifest = ks::render::ExportManifest::fromJson(QJsonDocument::fromJson(bytes).object(), &error);
    if (!manifest)
        qWarning("manifest: %s", qPrintable(error));
    return manifest;
}

/// One vertex of the binary PLY the exporter writes (see ks::render::PlyWriter).
struct PlyVertex
{
    float x, y, z;
    std::int32_t id;
    std::uint8_t r, g, b, a;
    float vx, vy, vz;
    float size, opacity, linearRed, linearGreen, linearBlue;
};

/// Parses the PLY independently of the writer: checks the header line by line, then reads the
/// little-endian records. Empty on any deviation (with a QWARN saying which).
std::optional<std::vector<PlyVertex>> parsePly(const QByteArray& bytes)
{
    const QByteArray endHeader("end_header\n");
    const qsizetype headerEnd = bytes.indexOf(endHeader);
    if (headerEnd < 0) {
        qWarning("PLY: no end_header");
        return std::nullopt;
    }
    const QList<QByteArray> lines = bytes.left(headerEnd).split('\n');
    const QList<QByteArray> expected{"ply",
                                     "format binary_little_endian 1.0",
                                     "", // element vertex N, checked below
                                     "property float x",
                                     "property float y",
                                     "property float z",
                                     "property int id",
                                     "property uchar red",
                                     "property uchar green",
                                     "property uchar blue",
                                     "property uchar alpha",
                                     "property float vx",
                                     "property float vy",
                                     "property float vz",
                                     "property float size",
                                     "property float opacity",
                                     "property float linear_red",
                                     "property float linear_green",
                                     "property float linear_blue"};
    // Comment lines may appear anywhere before the elements; skip them.
    QList<QByteArray> significant;
    for (const QByteArray& line : lines)
        if (!line.startsWith("comment") && !line.isEmpty())
            significant << line;
    if (significant.size() != expected.size()) {
        qWarning("PLY: header has %d lines: %s", int(significant.size()), bytes.left(headerEnd).constData());
        return std::nullopt;
    }
    std::size_t count = 0;
    for (qsizetype i = 0; i < expected.size(); ++i) {
        if (i == 2) {
            const QList<QByteArray> parts = significant[i].split(' ');
            bool ok = false;
            if (parts.size() == 3 && parts[0] == "element" && parts[1] == "vertex")
                count = parts[2].toULongLong(&ok);
            if (!ok) {
                qWarning("PLY: bad element line %s", significant[i].constData());
                return std::nullopt;
            }
        } else if (significant[i] != expected[i]) {
            qWarning("PLY: line %d is '%s'", int(i), significant[i].constData());
            return std::nullopt;
        }
    }
    const qsizetype body = headerEnd + endHeader.size();
    if (static_cast<std::size_t>(bytes.size() - body) != count * 52) {
        qWarning("PLY: %lld body bytes for %zu vertices", static_cast<long long>(bytes.size() - body), count);
        return std::nullopt;
    }
    std::vector<PlyVertex> vertices(count);
    const auto* p = reinterpret_cast<const uchar*>(bytes.constData() + body);
    auto f32 = [](const uchar* q) {
        const quint32 bits = qFromLittleEndian<quint32>(q);
        float v;
        std::memcpy(&v, &bits, 4);
        return v;
    };
    for (std::size_t i = 0; i < count; ++i, p += 52) {
        PlyVertex& v = vertices[i];
        v.x = f32(p);
        v.y = f32(p + 4);
        v.z = f32(p + 8);
        v.id = qFromLittleEndian<qint32>(p + 12);
        v.r = p[16];
        v.g = p[17];
        v.b = p[18];
        v.a = p[19];
        v.vx = f32(p + 20);
        v.vy = f32(p + 24);
        v.vz = f32(p + 28);
        v.size = f32(p + 32);
        v.opacity = f32(p + 36);
        v.linearRed = f32(p + 40);
        v.linearGreen = f32(p + 44);
        v.linearBlue = f32(p + 48);
    }
    return vertices;
}

/// Pixels a rendered frame covers: brighter than `threshold` in any channel (smoke is additive
/// on a dark background).
std::vector<bool> coverage(const QImage& frame, int threshold)
{
    const QImage rgb = frame.convertToFormat(QImage::Format_RGB32);
    std::vector<bool> mask(static_cast<std::size_t>(rgb.width() * rgb.height()));
    for (int y = 0; y < rgb.height(); ++y)
        for (int x = 0; x < rgb.width(); ++x) {
            const QRgb c = rgb.pixel(x, y);
            mask[static_cast<std::size_t>(y * rgb.width() + x)] =
                std::max({qRed(c), qGreen(c), qBlue(c)}) >= threshold;
        }
    return mask;
}

/// The placed target shape rasterised with QPainter through the scene's camera.
std::vector<bool> shapeMask(const ks::geometry::Shape& shape, const ks::render::Camera& camera)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    auto addRing = [&](const ks::geometry::Ring& ring) {
        QPolygonF polygon;
        for (const ks::geometry::Point& p : ring.points)
            polygon << QPointF(camera.toPixelX(p.x()), camera.toPixelY(p.y()));
        path.addPolygon(polygon);
        path.closeSubpath();
    };
    for (const ks::geometry::PolygonWithHoles& part : shape.parts) {
        addRing(part.outer);
        for (const ks::geometry::Ring& hole : part.holes)
            addRing(hole);
    }
    QImage image(camera.width, camera.height, QImage::Format_Grayscale8);
    image.fill(0);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing, false);
        painter.fillPath(path, Qt::white);
    }
    std::vector<bool> mask(static_cast<std::size_t>(camera.width * camera.height));
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
            mask[static_cast<std::size_t>(y * camera.width + x)] = qGray(image.pixel(x, y)) > 127;
    return mask;
}

double iou(const std::vector<bool>& a, const std::vector<bool>& b)
{
    std::size_t both = 0;
    std::size_t either = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
    }
    return either == 0 ? 0.0 : static_cast<double>(both) / static_cast<double>(either);
}

} // namespace

class TestCliRender : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_tmp;
    static constexpr std::int64_t kFirst = 103;
    static constexpr std::int64_t kLast = 106;
    QString m_runA; // letter-s frames kFirst-kLast, --threads 2, --ply
    QString m_runB; // the same again
    QString m_runC; // the same with --threads 1

    QString renderExample(const QString& name, const QString& dirName, const QStringList& extra)
    {
        const QString dir = m_tmp.filePath(dirName);
        QStringList args{QStringLiteral("render"), example(name),
                         QStringLiteral("-o"),     dir,
                         QStringLiteral("--size"), QStringLiteral("%1x%2").arg(kWidth).arg(kHeight)};
        const CliResult r = runKeyswarm(args + extra);
        if (r.crashed || r.exitCode != 0)
            qWarning("render %s: exit %d: %s", qPrintable(name), r.exitCode, qPrintable(r.err));
        return r.exitCode == 0 && !r.crashed ? dir : QString();
    }

    /// Runs quick on a target, finds the boundary keyframe's arrival frame from a first, one-frame
    /// run's manifest, renders that frame and returns its IoU with the placed target shape.
    double quickFormedIoU(const QString& tag, const QStringList& target, QString* framePath,
                          double* mirroredIoU)
    {
        const QString size = QStringLiteral("320x180");
        const QString probeDir = m_tmp.filePath(tag + QStringLiteral("-probe"));
        const QString saved = m_tmp.filePath(tag + QStringLiteral(".keyswarm"));
        const CliResult probe = runKeyswarm(
            QStringList{QStringLiteral("quick")} + target +
            QStringList{QStringLiteral("-o"), probeDir, QStringLiteral("--frames"), QStringLiteral("0"),
                        QStringLiteral("--size"), size, QStringLiteral("--save"), saved});
        if (probe.exitCode != 0) {
            qWarning("quick probe: %s", qPrintable(probe.err));
            return -1.0;
        }
        const auto manifest = readManifest(probeDir);
        if (!manifest)
            return -1.0;
        std::optional<std::int64_t> arrival;
        for (const ks::render::ManifestKeyframe& k : manifest->keyframes)
            if (k.kind == QLatin1String("position") && !arrival)
                arrival = k.arrivalFrame;
        if (!arrival) {
            qWarning("quick: no position keyframe in the manifest");
            return -1.0;
        }

        const QString dir = m_tmp.filePath(tag);
        const QString frame = QString::number(*arrival);
        const CliResult r =
            runKeyswarm(QStringList{QStringLiteral("quick")} + target +
                        QStringList{QStringLiteral("-o"), dir, QStringLiteral("--frames"),
                                    frame + QLatin1Char('-') + frame, QStringLiteral("--size"), size});
        if (r.exitCode != 0) {
            qWarning("quick: %s", qPrintable(r.err));
            return -1.0;
        }
        const auto formed = readManifest(dir);
        if (!formed || formed->frames.size() != 1)
            return -1.0;
        *framePath = QDir(dir).filePath(formed->frames.front().png);
        const QImage image(*framePath);
        if (image.size() != QSize(320, 180))
            return -1.0;

        // The target as the document places it, rasterised independently of the particles.
        ks::doc::Scene scene = ks::doc::SceneReader::readFile(saved);
        scene.settings.width = 320;
        scene.settings.height = 180;
        const ks::render::Camera camera = ks::doc::cameraOf(scene.settings);
        std::optional<std::uint32_t> shapeId;
        for (const ks::doc::Keyframe& k : scene.keyframes)
            if (k.kind == ks::sim::KeyframeKind::Position && !shapeId)
                shapeId = k.target.shape;
        ks::geometry::Shape target2d;
        for (std::size_t i = 0; i < scene.shapes.size(); ++i)
            if (shapeId && scene.shapes[i].id == *shapeId)
                target2d = ks::doc::resolveShape(scene, i, QFileInfo(saved).absoluteDir()).shape;
        if (target2d.parts.empty()) {
            qWarning("quick: the saved scene has no target shape");
            return -1.0;
        }
        const std::vector<bool> covered = coverage(image, 48);
        // The same shape upside down (mirrored about its own middle): an upright frame matches it
        // much worse than the shape itself.
        ks::geometry::Shape mirrored = target2d;
        const ks::geometry::Bounds box = ks::geometry::bounds(target2d);
        for (ks::geometry::PolygonWithHoles& part : mirrored.parts) {
            for (ks::geometry::Point& p : part.outer.points)
                p.y() = box.min.y() + box.max.y() - p.y();
            for (ks::geometry::Ring& hole : part.holes)
                for (ks::geometry::Point& p : hole.points)
                    p.y() = box.min.y() + box.max.y() - p.y();
        }
        *mirroredIoU = iou(covered, shapeMask(mirrored, camera));
        return iou(covered, shapeMask(target2d, camera));
    }

private slots:
    void initTestCase()
    {
        QVERIFY(QFile::exists(keyswarmExe()));
        QVERIFY(m_tmp.isValid());
        // Frames around the "S" keyframe's arrival (105): keyframed, arriving and holding particles.
        const QStringList common{QStringLiteral("--frames"), QStringLiteral("%1-%2").arg(kFirst).arg(kLast),
                                 QStringLiteral("--ply")};
        m_runA = renderExample(QStringLiteral("letter-s"), QStringLiteral("a"),
                               common + QStringList{QStringLiteral("--threads"), QStringLiteral("2")});
        m_runB = renderExample(QStringLiteral("letter-s"), QStringLiteral("b"),
                               common + QStringList{QStringLiteral("--threads"), QStringLiteral("2")});
        m_runC = renderExample(QStringLiteral("letter-s"), QStringLiteral("c"),
                               common + QStringList{QStringLiteral("--threads"), QStringLiteral("1")});
        QVERIFY(!m_runA.isEmpty() && !m_runB.isEmpty() && !m_runC.isEmpty());
    }

    void framesAndManifest()
    {
        const auto manifest = readManifest(m_runA);
        QVERIFY(manifest);
        QVERIFY(manifest->complete);
        QVERIFY(!manifest->stoppedAtFrame);
        QCOMPARE(manifest->width, kWidth);
        QCOMPARE(manifest->height, kHeight);
        QCOMPARE(manifest->firstFrame, kFirst);
        QCOMPARE(manifest->lastFrame, kLast);
        QVERIFY(manifest->fps > 0);
        QVERIFY(manifest->sceneHash.startsWith(QLatin1String("sha256:")));
        QVERIFY(manifest->scene.contains(QLatin1String("letter-s")));
        QVERIFY(!manifest->keyframes.empty());
        for (const ks::render::ManifestKeyframe& k : manifest->keyframes)
            QVERIFY(k.arrivalFrame > k.activationFrame);
        QVERIFY(manifest->particleCount > 0);
        QCOMPARE(manifest->frames.size(), std::size_t(4));
        for (std::size_t i = 0; i < manifest->frames.size(); ++i) {
            const ks::render::ManifestFrame& f = manifest->frames[i];
            QCOMPARE(f.frame, kFirst + static_cast<std::int64_t>(i));
            const QImage image(QDir(m_runA).filePath(f.png));
            QVERIFY2(!image.isNull(), qPrintable(f.png));
            QCOMPARE(image.size(), QSize(kWidth, kHeight));
            QVERIFY(QFile::exists(QDir(m_runA).filePath(f.ply)));
        }
        // The same scene gives the same hash.
        QCOMPARE(readManifest(m_runC)->sceneHash, manifest->sceneHash);
    }

    void plyMatchesTheEngine()
    {
        const auto manifest = readManifest(m_runA);
        QVERIFY(manifest);
        const ks::render::ManifestFrame& last = manifest->frames.back();
        const auto vertices = parsePly(readAll(QDir(m_runA).filePath(last.ply)));
        QVERIFY(vertices);
        QCOMPARE(vertices->size(), last.particleCount);

        // Step the engine to the same frame in-process: the cache holds exactly its particles.
        const QString file = example(QStringLiteral("letter-s"));
        const ks::doc::Scene scene = ks::doc::SceneReader::readFile(file);
        const ks::sim::SceneDef def = ks::doc::toSceneDef(scene, QFileInfo(file).absoluteDir());
        ks::sim::World world(def);
        world.advanceTo(def.grid.frameToStep(last.frame));
        const ks::sim::ParticleBuffer& p = world.particles();
        QCOMPARE(vertices->size(), p.size());
        std::set<std::int32_t> ids;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const PlyVertex& v = (*vertices)[i];
            QCOMPARE(v.id, static_cast<std::int32_t>(p.id[i]));
            QCOMPARE(v.x, p.x()[i]);
            QCOMPARE(v.y, p.y()[i]);
            QCOMPARE(v.z, p.z()[i]);
            QCOMPARE(v.vx, p.vx()[i]);
            QCOMPARE(v.vy, p.vy()[i]);
            QCOMPARE(v.vz, p.vz()[i]);
            QCOMPARE(v.r, ks::render::linearToSrgb8(p.r()[i]));
            QCOMPARE(v.g, ks::render::linearToSrgb8(p.g()[i]));
            QCOMPARE(v.b, ks::render::linearToSrgb8(p.b()[i]));
            QCOMPARE(v.a, ks::render::unitToByte(p.a()[i]));
            // The exact render inputs, for render --from-cache.
            QCOMPARE(v.size, p.sizes[i]);
            QCOMPARE(v.opacity, p.a()[i]);
            QCOMPARE(v.linearRed, p.r()[i]);
            QCOMPARE(v.linearGreen, p.g()[i]);
            QCOMPARE(v.linearBlue, p.b()[i]);
            ids.insert(v.id);
        }
        QCOMPARE(ids.size(), p.size());
    }

    void determinism()
    {
        const auto manifest = readManifest(m_runA);
        QVERIFY(manifest);
        for (const ks::render::ManifestFrame& f : manifest->frames) {
            for (const QString& name : {f.png, f.ply}) {
                const QByteArray a = readAll(QDir(m_runA).filePath(name));
                QVERIFY(!a.isEmpty());
                QVERIFY2(a == readAll(QDir(m_runB).filePath(name)),
                         qPrintable(name + QStringLiteral(": run 2")));
                QVERIFY2(a == readAll(QDir(m_runC).filePath(name)),
                         qPrintable(name + QStringLiteral(": --threads 1 vs 2")));
            }
        }
    }

    void aDocumentCameraChangesTheFrame()
    {
        // The same scene with a 3D camera: another picture; the document without it is the 2D one
        // (determinism and the goldens hold it to its bytes).
        QFile in(example(QStringLiteral("letter-s")));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject json = QJsonDocument::fromJson(in.readAll()).object();
        QJsonObject settings = json.value(QStringLiteral("settings")).toObject();
        settings.insert(QStringLiteral("camera"),
                        QJsonObject{{QStringLiteral("position"), QJsonArray{2.0, 1.2, 2.5}},
                                    {QStringLiteral("fov"), 45.0}});
        json.insert(QStringLiteral("settings"), settings);
        const QString doc = m_tmp.filePath(QStringLiteral("letter-s-3d.keyswarm"));
        QFile out(doc);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(json).toJson());
        out.close();
        const QString dir = m_tmp.filePath(QStringLiteral("camera3d"));
        const CliResult r = runKeyswarm({QStringLiteral("render"), doc, QStringLiteral("-o"), dir,
                                         QStringLiteral("--size"), QStringLiteral("%1x%2").arg(kWidth).arg(kHeight),
                                         QStringLiteral("--frames"), QString::number(kLast)});
        QVERIFY2(r.exitCode == 0 && !r.crashed, qPrintable(r.err));
        const auto flat = readManifest(m_runA);
        const auto turned = readManifest(dir);
        QVERIFY(flat && turned);
        const QString name = turned->frames.front().png;
        const QImage a(QDir(m_runA).filePath(name));
        const QImage b(QDir(dir).filePath(name));
        QVERIFY(!a.isNull() && !b.isNull());
        QCOMPARE(b.size(), a.size());
        QVERIFY(a != b);

        // A bad camera is refused in one line, exit 2.
        settings.insert(QStringLiteral("camera"),
                        QJsonObject{{QStringLiteral("position"), QJsonArray{0.0, 3.0, 0.0}}});
        json.insert(QStringLiteral("settings"), settings);
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
        out.write(QJsonDocument(json).toJson());
        out.close();
        const CliResult bad = runKeyswarm({QStringLiteral("render"), doc, QStringLiteral("-o"),
                                           m_tmp.filePath(QStringLiteral("camera-bad"))});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains(QStringLiteral("camera.up")), qPrintable(bad.err));
        QCOMPARE(bad.err.trimmed().count(QLatin1Char('\n')), 0);
    }

    void interruptLeavesWholeFrames_data()
    {
        QTest::addColumn<int>("signal");
        QTest::newRow("Ctrl-C") << int{SIGINT};
        QTest::newRow("SIGTERM") << int{SIGTERM};
    }
    void interruptLeavesWholeFrames()
    {
        QFETCH(int, signal);
        const QString dir = m_tmp.filePath(QStringLiteral("interrupted-%1").arg(signal));
        QProcess process;
        process.setProcessEnvironment(headlessEnvironment());
        process.start(keyswarmExe(),
                      {QStringLiteral("render"), example(QStringLiteral("howdy")), QStringLiteral("-o"), dir,
                       QStringLiteral("--size"), QStringLiteral("320x180"), QStringLiteral("--ply")});
        QVERIFY(process.waitForStarted());
        // Wait for a couple of whole frames, then press Ctrl-C.
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(QDir(dir).filePath(QStringLiteral("frame_0002.png"))) ||
                                     process.state() == QProcess::NotRunning,
                                 120000);
        if (process.state() == QProcess::NotRunning)
            QSKIP("the export finished before it could be interrupted");
        ::kill(static_cast<pid_t>(process.processId()), signal);
        QVERIFY(process.waitForFinished(120000));
        QCOMPARE(process.exitStatus(), QProcess::NormalExit);
        QCOMPARE(process.exitCode(), 128 + signal);
        const QString err = QString::fromLocal8Bit(process.readAllStandardError());
        QVERIFY2(err.contains(QLatin1String("interrupted")), qPrintable(err));

        const auto manifest = readManifest(dir);
        QVERIFY(manifest);
        QVERIFY(!manifest->complete);
        QVERIFY(manifest->stoppedAtFrame);
        QCOMPARE(manifest->stopReason, QStringLiteral("cancelled"));
        QCOMPARE(*manifest->stoppedAtFrame, static_cast<std::int64_t>(manifest->frames.size()));
        QVERIFY(manifest->frames.size() >= 3);
        // Exactly the frames the manifest lists are on disk, each whole; no temporary leftovers.
        QStringList expected{QStringLiteral("manifest.json")};
        for (const ks::render::ManifestFrame& f : manifest->frames) {
            expected << f.png << f.ply;
            QCOMPARE(QImage(QDir(dir).filePath(f.png)).size(), QSize(320, 180));
            QVERIFY(parsePly(readAll(QDir(dir).filePath(f.ply))));
        }
        QStringList present = QDir(dir).entryList(QDir::Files | QDir::Hidden, QDir::Name);
        expected.sort();
        QCOMPARE(present, expected);
    }

    void csvTables()
    {
        const QString dir =
            renderExample(QStringLiteral("image-morph"), QStringLiteral("csv"),
                          {QStringLiteral("--frames"), QStringLiteral("5-6"), QStringLiteral("--csv")});
        QVERIFY(!dir.isEmpty());
        const auto manifest = readManifest(dir);
        QVERIFY(manifest);
        QCOMPARE(manifest->frames.size(), std::size_t(2));
        QCOMPARE(manifest->frames.front().frame, 5);
        for (const ks::render::ManifestFrame& f : manifest->frames) {
            QVERIFY(f.ply.isEmpty());
            const QList<QByteArray> lines = readAll(QDir(dir).filePath(f.csv)).trimmed().split('\n');
            QCOMPARE(lines.front(), QByteArray("id,x,y,z,vx,vy,vz,r,g,b,a,size"));
            QCOMPARE(static_cast<std::uint64_t>(lines.size() - 1), f.particleCount);
            QCOMPARE(lines.back().count(','), 11);
        }
    }

    void previewVideo_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("mp4") << "preview.mp4";
        QTest::newRow("gif") << "preview.gif";
    }

    void previewVideo()
    {
        QFETCH(QString, name);
        if (QStandardPaths::findExecutable(QStringLiteral("ffmpeg")).isEmpty())
            QSKIP("ffmpeg is not installed");
        const QString video = m_tmp.filePath(name);
        const QString dir = renderExample(
            QStringLiteral("letter-s"), QStringLiteral("video-") + name,
            {QStringLiteral("--frames"), QStringLiteral("0-5"), QStringLiteral("--video"), video});
        QVERIFY(!dir.isEmpty());
        QVERIFY(QFileInfo(video).size() > 0);
        const QByteArray head = readAll(video).left(12);
        if (name.endsWith(QLatin1String(".gif")))
            QVERIFY(head.startsWith("GIF89a"));
        else
            QCOMPARE(head.mid(4, 4), QByteArray("ftyp"));
        const auto manifest = readManifest(dir);
        QVERIFY(manifest);
        QVERIFY(!manifest->video.isEmpty());
    }

    void videoWithoutFfmpegIsRefused()
    {
        // With nothing on PATH, ffmpeg cannot be found: a clear message, exit 2, nothing written.
        QProcessEnvironment env = headlessEnvironment();
        env.insert(QStringLiteral("PATH"), m_tmp.filePath(QStringLiteral("empty-path")));
        const QString dir = m_tmp.filePath(QStringLiteral("no-ffmpeg"));
        const CliResult r =
            runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")), QStringLiteral("-o"),
                         dir, QStringLiteral("--frames"), QStringLiteral("0-1"), QStringLiteral("--video"),
                         m_tmp.filePath(QStringLiteral("x.mp4"))},
                        QString(), 120000, env);
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err.contains(QLatin1String("ffmpeg is not installed")), qPrintable(r.err));
        QVERIFY(!QDir(dir).exists());
    }

    void outputIsAFile()
    {
        const QString file = m_tmp.filePath(QStringLiteral("a-file"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        const CliResult r =
            runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")), QStringLiteral("-o"),
                         file, QStringLiteral("--frames"), QStringLiteral("0")});
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err.contains(QLatin1String("-o: ")) && r.err.contains(file), qPrintable(r.err));
    }

    void quickImageAndSave()
    {
        const QString image = sourcePath(QStringLiteral("resources/examples/image-morph.png"));
        const QString saved = m_tmp.filePath(QStringLiteral("image.keyswarm"));
        const QString dir = m_tmp.filePath(QStringLiteral("image"));
        const CliResult r =
            runKeyswarm({QStringLiteral("quick"), QStringLiteral("--image"), image,
                         QStringLiteral("--particles"), QStringLiteral("1500"), QStringLiteral("-o"), dir,
                         QStringLiteral("--frames"), QStringLiteral("0-1"), QStringLiteral("--size"),
                         QStringLiteral("160x90"), QStringLiteral("--ply"), QStringLiteral("--save"), saved});
        KS_EXPECT_EXIT(r, 0);
        const auto manifest = readManifest(dir);
        QVERIFY(manifest);
        QCOMPARE(manifest->frames.size(), std::size_t(2));
        QCOMPARE(manifest->particleCount, std::uint64_t(1500));
        const auto vertices = parsePly(readAll(QDir(dir).filePath(manifest->frames.back().ply)));
        QVERIFY(vertices);
        QCOMPARE(vertices->size(), std::size_t(1500));
        // The saved document is valid and renders the same first frame.
        const CliResult v = runKeyswarm({QStringLiteral("validate"), saved});
        KS_EXPECT_EXIT(v, 0);
        const QString again = m_tmp.filePath(QStringLiteral("image-again"));
        const CliResult a = runKeyswarm({QStringLiteral("render"), saved, QStringLiteral("-o"), again,
                                         QStringLiteral("--frames"), QStringLiteral("0-1"),
                                         QStringLiteral("--size"), QStringLiteral("160x90")});
        KS_EXPECT_EXIT(a, 0);
        for (const ks::render::ManifestFrame& f : manifest->frames)
            QVERIFY2(readAll(QDir(dir).filePath(f.png)) == readAll(QDir(again).filePath(f.png)),
                     qPrintable(f.png));
    }

    void quickImpossibleTargetSavesNothing()
    {
        // A million particles cannot each take one of the few thousand pixels of a 96x64 image.
        const QString saved = m_tmp.filePath(QStringLiteral("impossible.keyswarm"));
        const QString dir = m_tmp.filePath(QStringLiteral("impossible"));
        const CliResult r = runKeyswarm({QStringLiteral("quick"), QStringLiteral("--image"),
                                         sourcePath(QStringLiteral("resources/examples/image-morph.png")),
                                         QStringLiteral("--particles"), QStringLiteral("1000000"),
                                         QStringLiteral("-o"), dir, QStringLiteral("--save"), saved});
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err.contains(QLatin1String("image-morph.png")), qPrintable(r.err));
        QVERIFY(!QFile::exists(saved));
        QVERIFY(!QDir(dir).exists());
    }

    void quickWithFontFile()
    {
        const QString font = QStringLiteral("/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf");
        if (!QFile::exists(font))
            QSKIP("fonts-dejavu-core is not installed");
        const QString dir = m_tmp.filePath(QStringLiteral("font"));
        const CliResult r =
            runKeyswarm({QStringLiteral("quick"), QStringLiteral("--text"), QStringLiteral("Ks"),
                         QStringLiteral("--font"), font, QStringLiteral("--particles"),
                         QStringLiteral("2000"), QStringLiteral("-o"), dir, QStringLiteral("--frames"),
                         QStringLiteral("0"), QStringLiteral("--size"), QStringLiteral("160x90")});
        KS_EXPECT_EXIT(r, 0);
        QCOMPARE(readManifest(dir)->particleCount, std::uint64_t(2000));
    }

    void defaultSceneWithoutDisplay()
    {
        // `keyswarm` alone where no display can be opened (here: one that is named but does not
        // exist, which makes Qt abort in-process) renders the default scene to ./out/ and says so.
        const QString work = m_tmp.filePath(QStringLiteral("default"));
        QVERIFY(QDir().mkpath(work));
        QProcessEnvironment env = headlessEnvironment();
        env.insert(QStringLiteral("DISPLAY"), QStringLiteral(":4097"));
        const CliResult r = runKeyswarm({}, work, 240000, env);
        KS_EXPECT_EXIT(r, 0);
        QVERIFY2(r.err.contains(QLatin1String("cannot be opened")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QLatin1String("./out/")), qPrintable(r.err));
        const auto manifest = readManifest(QDir(work).filePath(QStringLiteral("out")));
        QVERIFY(manifest);
        QVERIFY(manifest->complete);
        QCOMPARE(manifest->scene, QStringLiteral("howdy.keyswarm"));
        QVERIFY(manifest->frames.size() >= 100);
        QCOMPARE(manifest->particleCount, std::uint64_t(12000));
    }

    void quickTextFormsTheText()
    {
        QString frame;
        double mirrored = 1.0;
        const double score = quickFormedIoU(
            QStringLiteral("text"), {QStringLiteral("--text"), QStringLiteral("Howdy")}, &frame, &mirrored);
        qInfo("quick --text Howdy: IoU %.3f, upside down %.3f (%s)", score, mirrored, qPrintable(frame));
        QVERIFY2(score > 0.6, qPrintable(QString::number(score)));
        QVERIFY2(mirrored < score - 0.2, qPrintable(QString::number(mirrored)));
    }

    void quickSvgFormsTheIcon()
    {
        const QString icon =
            QStringLiteral("/usr/share/icons/Adwaita/scalable/places/user-home-symbolic.svg");
        if (!QFile::exists(icon))
            QSKIP("adwaita-icon-theme is not installed (packaging/install-deps.sh installs it)");
        QString frame;
        double mirrored = 1.0;
        const double score =
            quickFormedIoU(QStringLiteral("svg"), {QStringLiteral("--svg"), icon}, &frame, &mirrored);
        qInfo("quick --svg user-home: IoU %.3f, upside down %.3f (%s)", score, mirrored, qPrintable(frame));
        QVERIFY2(score > 0.6, qPrintable(QString::number(score)));
        QVERIFY2(mirrored < score - 0.2, qPrintable(QString::number(mirrored)));
    }
};

QTEST_MAIN(TestCliRender)
#include "test_cli_render.moc"
