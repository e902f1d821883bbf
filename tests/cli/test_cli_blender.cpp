// The Blender add-on (packaging/blender/keyswarm_cache.py) against Blender itself: a cache made
// by the real `keyswarm render --ply` is imported by `blender -b` with the add-on installed the way
// a user installs it; the points Blender holds at two frames must be the PLY's particles to the
// bit (positions, colours, sizes, opacities, velocities, ids), the scene must take the manifest's
// frame rate, range, resolution and camera, bad caches must be refused with a message, and a
// Cycles render of a frame must cover the pixels Keyswarm's own PNG of that frame covers.
//
// The comparison reads the PLY files with Keyswarm's PlyReader, not with the add-on's reader, so
// the two implementations check each other.

#include "cli_runner.h"
#include "render/ply_reader.h"
#include "render/srgb.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

// letter-s: at frame 60 the smoke ball is on its way, at 101 it has nearly formed the "S".
constexpr int kFrameA = 60;
constexpr int kFrameB = 101;
constexpr int kWidth = 160;
constexpr int kHeight = 90;
constexpr int kFps = 25;
constexpr double kCenterX = 0.15;
constexpr double kCenterY = -0.1;
constexpr double kViewHeight = 2.4;
// A pixel is covered when a channel differs from the (black) background by more than this.
constexpr int kCoverThreshold = 32;
// Cycles' spheres against Keyswarm's soft sprites, 16 samples: measured 0.967 on this scene
// (0.365 against the other frame); 0.85 leaves room for sampling noise and other Cycles versions.
constexpr double kMinIoU = 0.85;

/// Attribute name -> the values Blender must hold for it.
using CachedColumns = std::vector<std::pair<QString, std::vector<float>>>;

/// Appends `value` big-endian.
template <typename T> void putBig(QByteArray& out, T value)
{
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::little)
        std::reverse(bytes, bytes + sizeof(T));
    out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

/// The particles as another tool might write them: big-endian, properties in another order and
/// of other types, an extra property, no size, velocity or linear colour, and an (empty) face
/// element after the vertices.
QByteArray otherLayoutPly(const ks::render::CachedParticles& p)
{
    QByteArray out = "ply\nformat binary_big_endian 1.0\ncomment another tool's layout\n";
    out += "element vertex " + QByteArray::number(static_cast<qulonglong>(p.count())) + "\n";
    out += "property uchar alpha\nproperty double z\nproperty float y\nproperty uchar red\n"
           "property uchar green\nproperty uchar blue\nproperty short extra\nproperty double x\n"
           "property uint id\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::size_t i = 0; i < p.count(); ++i) {
        putBig(out, ks::render::unitToByte(p.a[i]));
        putBig(out, static_cast<double>(p.z[i]));
        putBig(out, p.y[i]);
        putBig(out, ks::render::linearToSrgb8(p.r[i]));
        putBig(out, ks::render::linearToSrgb8(p.g[i]));
        putBig(out, ks::render::linearToSrgb8(p.b[i]));
        putBig(out, static_cast<std::int16_t>(7));
        putBig(out, static_cast<double>(p.x[i]));
        putBig(out, p.id[i]);
    }
    return out;
}

/// letter-s with its own frame rate and view, so that nothing the test checks is a default.
QByteArray sceneWithView()
{
    QJsonObject doc = QJsonDocument::fromJson(readAll(example(QStringLiteral("letter-s")))).object();
    QJsonObject settings = doc.value("settings").toObject();
    settings["fps"] = kFps;
    settings["view"] = QJsonObject{{"center", QJsonArray{kCenterX, kCenterY}}, {"height", kViewHeight}};
    doc["settings"] = settings;
    return QJsonDocument(doc).toJson();
}

/// sceneWithView() seen through a perspective camera that moves from kFrameA to kFrameB (camera keys).
QByteArray sceneWithCameraMove()
{
    QJsonObject doc = QJsonDocument::fromJson(sceneWithView()).object();
    QJsonObject settings = doc.value("settings").toObject();
    const QJsonArray target{kCenterX, kCenterY, 0.0};
    settings["camera"] = QJsonObject{
        {"position", QJsonArray{0.0, 0.0, 3.0}},
        {"target", target},
        {"fov", 45.0},
        {"keys", QJsonArray{QJsonObject{{"frame", kFrameA}, {"position", QJsonArray{-1.4, 0.7, 2.6}},
                                        {"target", target}, {"fov", 50.0}},
                            QJsonObject{{"frame", kFrameB}, {"position", QJsonArray{1.1, 0.5, 2.4}},
                                        {"target", target}, {"up", QJsonArray{0.1, 1.0, 0.0}}, {"fov", 44.0}}}}};
    doc["settings"] = settings;
    return QJsonDocument(doc).toJson();
}

/// Floats (or ints) Blender wrote with array.tofile: native byte order, which is this machine's.
template <typename T> std::vector<T> readArray(const QString& path)
{
    const QByteArray bytes = readAll(path);
    std::vector<T> values(static_cast<std::size_t>(bytes.size()) / sizeof(T));
    std::memcpy(values.data(), bytes.constData(), values.size() * sizeof(T));
    return values;
}

/// The particles' columns interleaved as Blender stores them (xyz xyz ..., rgba rgba ...).
std::vector<float> interleaved(std::initializer_list<const std::vector<float>*> columns)
{
    std::vector<float> out;
    const std::size_t n = (*columns.begin())->size();
    out.reserve(n * columns.size());
    for (std::size_t i = 0; i < n; ++i)
        for (const std::vector<float>* column : columns)
            out.push_back((*column)[i]);
    return out;
}

/// Which pixels differ from black by more than kCoverThreshold in some channel.
std::vector<bool> coverage(const QImage& image)
{
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    std::vector<bool> mask;
    mask.reserve(static_cast<std::size_t>(rgb.width()) * rgb.height());
    for (int y = 0; y < rgb.height(); ++y)
        for (int x = 0; x < rgb.width(); ++x) {
            const QRgb p = rgb.pixel(x, y);
            mask.push_back(qMax(qRed(p), qMax(qGreen(p), qBlue(p))) > kCoverThreshold);
        }
    return mask;
}

/// Intersection over union of two equally sized masks (0 when both are empty).
double iou(const std::vector<bool>& a, const std::vector<bool>& b)
{
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
    }
    return either == 0 ? 0.0 : static_cast<double>(both) / static_cast<double>(either);
}

} // namespace

class TestCliBlender : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_work;
    QString m_cache;
    QString m_out;
    QString m_otherLayout;
    QString m_keyed;
    QJsonObject m_result;

    QString ply(int frame) const
    {
        return QDir(m_cache).filePath(QStringLiteral("frame_%1.ply").arg(frame, 4, 10, QLatin1Char('0')));
    }
    QString png(int frame) const
    {
        return QDir(m_cache).filePath(QStringLiteral("frame_%1.png").arg(frame, 4, 10, QLatin1Char('0')));
    }
    QString bin(const QString& tag, const QString& name) const
    {
        return QDir(m_out).filePath(QStringLiteral("%1_%2.bin").arg(tag, name));
    }

    /// Everything Blender reported for one dump ("frame_a", ...) equals the PLY of `frame`.
    void compareWithPly(const QString& tag, int frame)
    {
        QString error;
        const auto particles = ks::render::PlyReader::read(ply(frame), &error);
        QVERIFY2(particles, qPrintable(error));
        const QJsonObject info = m_result.value(tag).toObject();
        const std::size_t n = particles->count();
        QVERIFY(n > 0);
        QCOMPARE(info.value("count").toInteger(), static_cast<qint64>(n));
        QCOMPARE(info.value("faces").toInteger(-1), qint64(0));
        QCOMPARE(info.value("edges").toInteger(-1), qint64(0));
        const QJsonObject attributes = info.value("attributes").toObject();
        for (const auto& [name, type] :
             {std::pair{"color", "FLOAT_COLOR"}, std::pair{"size", "FLOAT"}, std::pair{"opacity", "FLOAT"},
              std::pair{"velocity", "FLOAT_VECTOR"}, std::pair{"id", "INT"}}) {
            const QJsonArray typeAndDomain = attributes.value(QLatin1String(name)).toArray();
            QCOMPARE(typeAndDomain.at(0).toString(), QLatin1String(type));
            QCOMPARE(typeAndDomain.at(1).toString(), QStringLiteral("POINT"));
        }
        const CachedColumns expected{
            {QStringLiteral("position"), interleaved({&particles->x, &particles->y, &particles->z})},
            {QStringLiteral("color"),
             interleaved({&particles->r, &particles->g, &particles->b, &particles->a})},
            {QStringLiteral("size"), particles->size},
            {QStringLiteral("opacity"), particles->a},
            {QStringLiteral("velocity"), interleaved({&particles->vx, &particles->vy, &particles->vz})}};
        for (const auto& [name, values] : expected) {
            const std::vector<float> got = readArray<float>(bin(tag, name));
            QVERIFY2(got.size() == values.size(), qPrintable(tag + QLatin1Char(' ') + name));
            // Bit for bit: the add-on must hand Blender the very floats of the cache.
            QVERIFY2(std::memcmp(got.data(), values.data(), got.size() * sizeof(float)) == 0,
                     qPrintable(QStringLiteral("%1 %2 differs from %3").arg(tag, name, ply(frame))));
        }
        const std::vector<std::int32_t> ids = readArray<std::int32_t>(bin(tag, QStringLiteral("id")));
        QCOMPARE(ids.size(), n);
        for (std::size_t i = 0; i < n; ++i)
            QCOMPARE(static_cast<std::uint32_t>(ids[i]), particles->id[i]);
    }

private slots:
    void initTestCase()
    {
        const QString blender = QStandardPaths::findExecutable(QStringLiteral("blender"));
        if (blender.isEmpty())
            QSKIP("blender is not installed (apt-get install blender): the add-on is not tested");
        QVERIFY(m_work.isValid());

        const QString scene = m_work.filePath(QStringLiteral("letter-s.keyswarm"));
        QVERIFY(writeAll(scene, sceneWithView()));
        m_cache = m_work.filePath(QStringLiteral("cache"));
        const CliResult rendered = runKeyswarm(
            {QStringLiteral("render"), scene, QStringLiteral("-o"), m_cache, QStringLiteral("--ply"),
             QStringLiteral("--frames"), QStringLiteral("%1-%2").arg(kFrameA).arg(kFrameB),
             QStringLiteral("--size"), QStringLiteral("%1x%2").arg(kWidth).arg(kHeight),
             QStringLiteral("--progress"), QStringLiteral("none")});
        KS_EXPECT_EXIT(rendered, 0);
        const QString keyedScene = m_work.filePath(QStringLiteral("letter-s-camera-move.keyswarm"));
        QVERIFY(writeAll(keyedScene, sceneWithCameraMove()));
        m_keyed = m_work.filePath(QStringLiteral("keyed"));
        const CliResult keyedRender = runKeyswarm(
            {QStringLiteral("render"), keyedScene, QStringLiteral("-o"), m_keyed, QStringLiteral("--ply"),
             QStringLiteral("--frames"), QStringLiteral("%1-%2").arg(kFrameA).arg(kFrameB),
             QStringLiteral("--size"), QStringLiteral("%1x%2").arg(kWidth).arg(kHeight),
             QStringLiteral("--progress"), QStringLiteral("none")});
        KS_EXPECT_EXIT(keyedRender, 0);

        // Caches the import must refuse, each for its own reason.
        const QString empty = m_work.filePath(QStringLiteral("empty"));
        QVERIFY(QDir().mkpath(empty));
        const QString notJson = m_work.filePath(QStringLiteral("not-json/manifest.json"));
        QVERIFY(QDir().mkpath(QFileInfo(notJson).path()));
        QVERIFY(writeAll(notJson, "{ \"format\": \"keyswarm-export\", "));
        const QString truncated = m_work.filePath(QStringLiteral("truncated"));
        QVERIFY(copyFolder(m_cache, truncated));
        {
            const QString first = QDir(truncated).filePath(QFileInfo(ply(kFrameA)).fileName());
            QVERIFY(writeAll(first, readAll(first).chopped(7)));
        }
        const QString missing = m_work.filePath(QStringLiteral("missing"));
        QVERIFY(copyFolder(m_cache, missing));
        QVERIFY(QFile::remove(QDir(missing).filePath(QFileInfo(ply(kFrameB)).fileName())));
        // The cache with each frame entry of its manifest changed by `edit`, as a new folder `name`.
        const auto editedCopy = [this](const QString& name, const auto& edit) {
            const QString dir = m_work.filePath(name);
            QJsonObject manifest =
                QJsonDocument::fromJson(readAll(QDir(m_cache).filePath(QStringLiteral("manifest.json"))))
                    .object();
            QJsonArray frames;
            for (const QJsonValue& frame : manifest.value("frames").toArray()) {
                QJsonObject o = frame.toObject();
                edit(o);
                frames.append(o);
            }
            manifest["frames"] = frames;
            return copyFolder(m_cache, dir) &&
                   QFile::remove(QDir(dir).filePath(QStringLiteral("manifest.json"))) &&
                   writeAll(QDir(dir).filePath(QStringLiteral("manifest.json")),
                            QJsonDocument(manifest).toJson());
        };
        const QString noPly = m_work.filePath(QStringLiteral("no-ply"));
        QVERIFY(editedCopy(QStringLiteral("no-ply"), [](QJsonObject& o) { o.remove("ply"); }));
        const QString miscounted = m_work.filePath(QStringLiteral("miscounted"));
        QVERIFY(editedCopy(QStringLiteral("miscounted"), [](QJsonObject& o) {
            o["particleCount"] = o.value("particleCount").toInteger() - 1;
        }));

        m_otherLayout = m_work.filePath(QStringLiteral("other-layout"));
        QVERIFY(QDir().mkpath(m_otherLayout));
        {
            QString error;
            const auto particles = ks::render::PlyReader::read(ply(kFrameA), &error);
            QVERIFY2(particles, qPrintable(error));
            QVERIFY(writeAll(QDir(m_otherLayout).filePath(QStringLiteral("other.ply")),
                             otherLayoutPly(*particles)));
            QJsonObject manifest =
                QJsonDocument::fromJson(readAll(QDir(m_cache).filePath(QStringLiteral("manifest.json"))))
                    .object();
            manifest["frames"] =
                QJsonArray{QJsonObject{{"frame", kFrameA},
                                       {"ply", QStringLiteral("other.ply")},
                                       {"particleCount", static_cast<qint64>(particles->count())}}};
            QVERIFY(writeAll(QDir(m_otherLayout).filePath(QStringLiteral("manifest.json")),
                             QJsonDocument(manifest).toJson()));
        }

        m_out = m_work.filePath(QStringLiteral("blender"));
        QVERIFY(QDir().mkpath(m_out));
        const QString home = m_work.filePath(QStringLiteral("home"));
        QVERIFY(QDir().mkpath(home));
        QProcessEnvironment env = headlessEnvironment();
        // The add-on installs into this scratch user's config only, wherever Blender would look.
        env.insert(QStringLiteral("HOME"), home);
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), QDir(home).filePath(QStringLiteral(".config")));
        for (const char* variable : {"BLENDER_USER_CONFIG", "BLENDER_USER_SCRIPTS", "BLENDER_USER_DATAFILES",
                                     "BLENDER_SYSTEM_SCRIPTS"})
            env.remove(QLatin1String(variable));
        QProcess process;
        process.setProcessEnvironment(env);
        process.start(blender,
                      {QStringLiteral("-b"), QStringLiteral("--factory-startup"),
                       QStringLiteral("--python-exit-code"), QStringLiteral("1"), QStringLiteral("--python"),
                       sourcePath(QStringLiteral("tests/cli/blender_import_check.py")), QStringLiteral("--"),
                       sourcePath(QStringLiteral("packaging/blender/keyswarm_cache.py")), m_cache,
                       QString::number(kFrameA), QString::number(kFrameB), m_out, m_otherLayout, m_keyed, empty,
                       notJson, truncated, missing, noPly, miscounted});
        QVERIFY2(process.waitForStarted(30000), "could not start blender");
        const bool finished = process.waitForFinished(240000);
        const QString log =
            QString::fromLocal8Bit(process.readAllStandardOutput() + process.readAllStandardError());
        if (!finished)
            process.kill();
        QVERIFY2(finished, "blender timed out");
        QVERIFY2(process.exitStatus() == QProcess::NormalExit && process.exitCode() == 0, qPrintable(log));
        QJsonParseError parseError;
        m_result =
            QJsonDocument::fromJson(readAll(QDir(m_out).filePath(QStringLiteral("result.json"))), &parseError)
                .object();
        QVERIFY2(parseError.error == QJsonParseError::NoError,
                 qPrintable(QStringLiteral("no result.json from blender; its output:\n") + log));
    }

    void fileImportListsTheAddon()
    {
        QVERIFY2(m_result.value("import_menu").toArray().contains(QStringLiteral("keyswarm_cache")),
                 "File > Import has no entry from the keyswarm_cache add-on");
    }

    void badCachesAreRefusedWithAMessage()
    {
        const QJsonArray errors = m_result.value("errors").toArray();
        QCOMPARE(errors.size(), 6);
        const QStringList expected{
            QStringLiteral("empty/manifest.json: no such file"),
            QStringLiteral("not-json/manifest.json: not valid JSON"),
            QStringLiteral("truncated/frame_%1.ply: truncated").arg(kFrameA, 4, 10, QLatin1Char('0')),
            QStringLiteral("missing/frame_%1.ply: no such file (listed in")
                .arg(kFrameB, 4, 10, QLatin1Char('0')),
            QStringLiteral("no-ply/manifest.json: lists no PLY files"),
            QStringLiteral("miscounted/frame_%1.ply: 6000 particles, but the manifest lists 5999")
                .arg(kFrameA, 4, 10, QLatin1Char('0'))};
        for (int i = 0; i < errors.size(); ++i) {
            const QString message = errors[i].toString();
            QVERIFY2(message.contains(QStringLiteral("Keyswarm cache: ")) && message.contains(expected[i]),
                     qPrintable(QStringLiteral("expected '%1' in '%2'").arg(expected[i], message)));
        }
        // Nothing half-imported is left behind.
        QCOMPARE(m_result.value("objects_after_errors").toInt(-1), 0);
        QCOMPARE(m_result.value("mesh_objects").toInt(), 1);
    }

    void pointsFollowTheCacheFrameByFrame()
    {
        compareWithPly(QStringLiteral("frame_a"), kFrameA);
        compareWithPly(QStringLiteral("frame_b"), kFrameB);
    }

    void aReopenedFileStillFollowsTheCache() { compareWithPly(QStringLiteral("reopened_a"), kFrameA); }

    void plyPropertiesAreFoundByName()
    {
        QString error;
        const auto p = ks::render::PlyReader::read(ply(kFrameA), &error);
        QVERIFY2(p, qPrintable(error));
        const QString tag = QStringLiteral("other_layout");
        const std::size_t n = p->count();
        QCOMPARE(m_result.value(tag).toObject().value("count").toInteger(), static_cast<qint64>(n));
        const std::vector<float> position = readArray<float>(bin(tag, QStringLiteral("position")));
        const std::vector<float> color = readArray<float>(bin(tag, QStringLiteral("color")));
        const std::vector<float> size = readArray<float>(bin(tag, QStringLiteral("size")));
        const std::vector<float> velocity = readArray<float>(bin(tag, QStringLiteral("velocity")));
        const std::vector<std::int32_t> ids = readArray<std::int32_t>(bin(tag, QStringLiteral("id")));
        QVERIFY(position.size() == 3 * n && color.size() == 4 * n && size.size() == n &&
                velocity.size() == 3 * n && ids.size() == n);
        const std::vector<float> expected = interleaved({&p->x, &p->y, &p->z});
        QVERIFY2(std::memcmp(position.data(), expected.data(), position.size() * sizeof(float)) == 0,
                 "positions from doubles and a float in another order differ");
        for (std::size_t i = 0; i < n; ++i) {
            // Without linear floats the 8-bit sRGB colour and alpha are what there is.
            const float rgba[4] = {ks::render::srgb8ToLinear(ks::render::linearToSrgb8(p->r[i])),
                                   ks::render::srgb8ToLinear(ks::render::linearToSrgb8(p->g[i])),
                                   ks::render::srgb8ToLinear(ks::render::linearToSrgb8(p->b[i])),
                                   ks::render::unitToByte(p->a[i]) / 255.0f};
            for (int c = 0; c < 4; ++c)
                QVERIFY2(std::fabs(color[4 * i + c] - rgba[c]) <= 1e-6f,
                         qPrintable(QStringLiteral("particle %1 channel %2: %3, expected %4")
                                        .arg(i)
                                        .arg(c)
                                        .arg(color[4 * i + c])
                                        .arg(rgba[c])));
            QCOMPARE(static_cast<std::uint32_t>(ids[i]), p->id[i]);
            QCOMPARE(size[i], 0.01f); // the add-on's radius when a PLY has no size
            QCOMPARE(velocity[3 * i], 0.0f);
        }
    }

    void aFrameFileRemovedAfterTheImportShowsNoPoints()
    {
        QCOMPARE(m_result.value("points_after_removal").toInt(-1), 0);
    }

    void theSceneTakesTheManifestsTimingAndCamera()
    {
        const QJsonObject scene = m_result.value("scene").toObject();
        QCOMPARE(scene.value("fps").toInt(), kFps);
        QCOMPARE(scene.value("fps_base").toDouble(), 1.0);
        QCOMPARE(scene.value("frame_start").toInt(), kFrameA);
        QCOMPARE(scene.value("frame_end").toInt(), kFrameB);
        QCOMPARE(scene.value("resolution").toArray(), (QJsonArray{kWidth, kHeight, 100}));
        QCOMPARE(scene.value("camera_type").toString(), QStringLiteral("ORTHO"));
        QCOMPARE(scene.value("sensor_fit").toString(), QStringLiteral("VERTICAL"));
        QCOMPARE(static_cast<float>(scene.value("ortho_scale").toDouble()), static_cast<float>(kViewHeight));
        const QJsonArray location = scene.value("camera_location").toArray();
        QCOMPARE(static_cast<float>(location.at(0).toDouble()), static_cast<float>(kCenterX));
        QCOMPARE(static_cast<float>(location.at(1).toDouble()), static_cast<float>(kCenterY));
        QVERIFY(location.at(2).toDouble() > 0.0); // above the xy plane, looking down -z
        QCOMPARE(scene.value("camera_rotation").toArray(), (QJsonArray{0.0, 0.0, 0.0}));
        QCOMPARE(scene.value("modifiers").toArray(), QJsonArray{QStringLiteral("NODES")});
    }

    void aCyclesRenderCoversWhatKeyswarmDrew()
    {
        const QImage blender(m_result.value("render").toString());
        QVERIFY2(!blender.isNull(), "Blender wrote no render");
        QCOMPARE(blender.size(), QSize(kWidth, kHeight));
        const QImage frameB(png(kFrameB));
        const QImage frameA(png(kFrameA));
        QVERIFY(!frameB.isNull() && !frameA.isNull());
        const std::vector<bool> drawn = coverage(blender);
        const double same = iou(drawn, coverage(frameB));
        const double other = iou(drawn, coverage(frameA));
        qInfo("IoU of the covered pixels, Blender vs Keyswarm: %.3f at frame %d, %.3f against frame %d", same,
              kFrameB, other, kFrameA);
        QVERIFY2(same >= kMinIoU, qPrintable(QStringLiteral("IoU %1 < %2").arg(same).arg(kMinIoU)));
        // The render was started at frame A's state: it shows frame B, not what was on screen.
        QVERIFY(same > other);
    }

    void aCameraMoveBecomesAKeyedPerspectiveCamera()
    {
        const QJsonObject keyed = m_result.value("keyed").toObject();
        QCOMPARE(keyed.value("camera_type").toString(), QStringLiteral("PERSP"));
        QCOMPARE(keyed.value("sensor_fit").toString(), QStringLiteral("VERTICAL"));
        const QJsonObject manifest =
            QJsonDocument::fromJson(readAll(QDir(m_keyed).filePath(QStringLiteral("manifest.json")))).object();
        const auto vec = [](const QJsonValue& v) {
            const QJsonArray a = v.toArray();
            return Eigen::Vector3d(a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble());
        };
        int checked = 0;
        for (const QJsonValue& entry : manifest.value("frames").toArray()) {
            const QJsonObject frame = entry.toObject();
            const QString number = QString::number(frame.value("frame").toInt());
            if (!keyed.value("frames").toObject().contains(number))
                continue;
            // Blender's camera at that frame is the manifest's camera of that frame.
            const QJsonObject view = frame.value("view3d").toObject();
            const QJsonObject blender = keyed.value("frames").toObject().value(number).toObject();
            const Eigen::Vector3d eye = vec(view.value("position"));
            const Eigen::Vector3d forward = (vec(view.value("target")) - eye).normalized();
            const Eigen::Vector3d up = forward.cross(vec(view.value("up"))).normalized().cross(forward);
            QVERIFY((vec(blender.value("position")) - eye).norm() < 1e-5);
            QVERIFY((vec(blender.value("forward")) - forward).norm() < 1e-5);
            QVERIFY((vec(blender.value("up")) - up).norm() < 1e-5);
            QVERIFY(std::abs(blender.value("fov").toDouble() - view.value("fov").toDouble()) < 1e-4);
            ++checked;
        }
        QCOMPARE(checked, 2);

        const QImage blender(keyed.value("render").toString());
        QVERIFY2(!blender.isNull(), "Blender wrote no render through the keyed camera");
        const auto keyedPng = [this](int frame) {
            return QImage(QDir(m_keyed).filePath(QStringLiteral("frame_%1.png").arg(frame, 4, 10, QLatin1Char('0'))));
        };
        const std::vector<bool> drawn = coverage(blender);
        const double same = iou(drawn, coverage(keyedPng(kFrameB)));
        const double other = iou(drawn, coverage(keyedPng(kFrameA)));
        qInfo("IoU through the keyed perspective camera, Blender vs Keyswarm: %.3f at frame %d, %.3f against "
              "frame %d", same, kFrameB, other, kFrameA);
        QVERIFY2(same >= kMinIoU, qPrintable(QStringLiteral("IoU %1 < %2").arg(same).arg(kMinIoU)));
        QVERIFY(same > other);
    }
};

QTEST_GUILESS_MAIN(TestCliBlender)
#include "test_cli_blender.moc"
