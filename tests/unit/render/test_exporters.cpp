#include "particle_arrays.h"
#include "render/atomic_file.h"
#include "render/csv_writer.h"
#include "render/export_manifest.h"
#include "render/ply_reader.h"
#include "render/ply_writer.h"
#include "render/splat_renderer.h"
#include "render/png_writer.h"
#include "render/srgb.h"

#include <QColorSpace>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <vector>

using namespace ks::render;

namespace {

/// Three particles with every array set, values chosen to exercise the encoders' edges.
struct Arrays : ks::testing::ParticleArrays
{
    Arrays()
    {
        x = {1.5f, -2.25f, 0.1f};
        y = {0.5f, 3.0f, -1e-7f};
        z = {0.0f, -1.0f, 2.5f};
        r = {0.0f, 1.0f, 0.5f};
        g = {0.2f, 0.0f, 0.5f};
        b = {1.0f, 0.0f, 0.5f};
        a = {1.0f, 0.5f, 0.0f};
        size = {0.01f, 0.02f, 0.03f};
        vx = {0.1f, 0.2f, 0.3f};
        vy = {-1.0f, 0.0f, 1.0f};
        vz = {7.0f, 8.0f, 9.0f};
        id = {10, 20, 4000000000u};
    }
};

float readFloat(const char* p)
{
    float v;
    std::memcpy(&v, p, 4); // the test host is little-endian like the file
    return v;
}

std::int32_t readInt(const char* p)
{
    std::int32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

/// Pixel equality whatever the formats and colour spaces (Qt's operator== compares those too).
bool samePixels(const QImage& a, const QImage& b)
{
    if (a.size() != b.size())
        return false;
    const QImage ca = a.convertToFormat(QImage::Format_RGBA8888);
    const QImage cb = b.convertToFormat(QImage::Format_RGBA8888);
    for (int y = 0; y < ca.height(); ++y)
        if (std::memcmp(ca.constScanLine(y), cb.constScanLine(y), static_cast<std::size_t>(ca.width()) * 4) != 0)
            return false;
    return true;
}

/// A path whose parent is a regular file: no user, not even root, can create it.
QString unwritablePath(const QTemporaryDir& dir, const QString& name)
{
    const QString blocker = dir.filePath("not-a-folder");
    QFile f(blocker);
    f.open(QIODevice::WriteOnly);
    f.write("x");
    return blocker + "/" + name;
}

} // namespace

class TestExporters : public QObject
{
    Q_OBJECT

private slots:
    void plyHeaderIsExact()
    {
        QCOMPARE(PlyWriter::header(3),
                 QByteArray("ply\n"
                            "format binary_little_endian 1.0\n"
                            "comment Keyswarm particle cache; colour sRGB, alpha linear; size, opacity, "
                            "linear_* exact\n"
                            "element vertex 3\n"
                            "property float x\n"
                            "property float y\n"
                            "property float z\n"
                            "property int id\n"
                            "property uchar red\n"
                            "property uchar green\n"
                            "property uchar blue\n"
                            "property uchar alpha\n"
                            "property float vx\n"
                            "property float vy\n"
                            "property float vz\n"
                            "property float size\n"
                            "property float opacity\n"
                            "property float linear_red\n"
                            "property float linear_green\n"
                            "property float linear_blue\n"
                            "end_header\n"));
    }

    void plyBodyReadsBack()
    {
        QTemporaryDir dir;
        const Arrays p;
        const QString path = dir.filePath("frame_0001.ply");
        QString error;
        QVERIFY2(PlyWriter::write(p.view(), path, &error), qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        const QByteArray header = PlyWriter::header(3);
        QVERIFY(bytes.startsWith(header));
        QCOMPARE(bytes.size(), header.size() + 3 * 52);

        // Parse the body the way a PLY reader does: from the property list, field by field.
        const char* v = bytes.constData() + header.size();
        for (int i = 0; i < 3; ++i, v += 52) {
            QCOMPARE(readFloat(v + 0), p.x[i]);
            QCOMPARE(readFloat(v + 4), p.y[i]);
            QCOMPARE(readFloat(v + 8), p.z[i]);
            QCOMPARE(static_cast<std::uint32_t>(readInt(v + 12)), p.id[i]);
            QCOMPARE(std::uint8_t(v[16]), linearToSrgb8(p.r[i]));
            QCOMPARE(std::uint8_t(v[17]), linearToSrgb8(p.g[i]));
            QCOMPARE(std::uint8_t(v[18]), linearToSrgb8(p.b[i]));
            QCOMPARE(std::uint8_t(v[19]), unitToByte(p.a[i]));
            QCOMPARE(readFloat(v + 20), p.vx[i]);
            QCOMPARE(readFloat(v + 24), p.vy[i]);
            QCOMPARE(readFloat(v + 28), p.vz[i]);
            QCOMPARE(readFloat(v + 32), p.size[i]);
            QCOMPARE(readFloat(v + 36), p.a[i]);
            QCOMPARE(readFloat(v + 40), p.r[i]);
            QCOMPARE(readFloat(v + 44), p.g[i]);
            QCOMPARE(readFloat(v + 48), p.b[i]);
        }
        // Spot values that do not depend on the helpers above.
        const char* first = bytes.constData() + header.size();
        QCOMPARE(std::uint8_t(first[16]), std::uint8_t(0));
        QCOMPARE(std::uint8_t(first[18]), std::uint8_t(255));
        QCOMPARE(std::uint8_t(first[52 + 19]), std::uint8_t(128));
        QCOMPARE(std::uint8_t(first[104 + 16]), std::uint8_t(188)); // sRGB of linear 0.5
    }

    void plyWithoutOptionalArrays()
    {
        Arrays p;
        ParticleView view = p.view();
        view.z = view.vx = view.vy = view.vz = nullptr;
        view.id = nullptr;
        const QByteArray bytes = PlyWriter::encode(view);
        const char* v = bytes.constData() + PlyWriter::header(3).size() + 52;
        QCOMPARE(readFloat(v + 8), 0.0f);
        QCOMPARE(readInt(v + 12), 1);
        QCOMPARE(readFloat(v + 28), 0.0f);
    }

    void plyCacheReadsBackExactly()
    {
        const Arrays p;
        const QByteArray bytes = PlyWriter::encode(p.view());
        QString error;
        const std::optional<CachedParticles> back = PlyReader::decode(bytes, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->count(), std::size_t(3));
        // Bit for bit: these are the renderer's inputs.
        QVERIFY(back->x == p.x && back->y == p.y && back->z == p.z);
        QVERIFY(back->r == p.r && back->g == p.g && back->b == p.b && back->a == p.a);
        QVERIFY(back->size == p.size && back->id == p.id);
        QVERIFY(back->vx == p.vx && back->vy == p.vy && back->vz == p.vz);

        // So a frame drawn from the cache is the frame drawn from the particles.
        Camera camera;
        camera.width = 64;
        camera.height = 48;
        camera.visibleHeight = 8.0;
        RenderSettings look;
        look.blend = BlendMode::Alpha;
        SplatRenderer renderer(look);
        const QImage direct = renderer.render(p.view(), camera, &error);
        const QImage cached = renderer.render(back->view(), camera, &error);
        QVERIFY(!direct.isNull());
        QCOMPARE(cached, direct);
    }

    void plyCacheRefusesDamage()
    {
        const Arrays p;
        const QByteArray bytes = PlyWriter::encode(p.view());
        QString error;
        QVERIFY(!PlyReader::decode(bytes.chopped(7), &error));
        QVERIFY2(error.contains("truncated") && error.contains("3 particles"), qPrintable(error));
        QVERIFY(!PlyReader::decode(bytes + "x", &error));
        QVERIFY2(error.contains("trailing"), qPrintable(error));
        QByteArray renamed = bytes;
        renamed.replace("property float size\n", "property float sizf\n");
        QVERIFY(!PlyReader::decode(renamed, &error));
        QVERIFY2(error.contains("not a Keyswarm particle cache"), qPrintable(error));
        QByteArray recounted = bytes;
        recounted.replace("element vertex 3\n", "element vertex 4\n");
        QVERIFY(!PlyReader::decode(recounted, &error));
        QVERIFY2(error.contains("truncated"), qPrintable(error));
        QVERIFY(!PlyReader::decode("ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n", &error));
        QVERIFY2(error.contains("vertex count"), qPrintable(error));
        QVERIFY(!PlyReader::decode("not a ply", &error));
        QVERIFY2(error.contains("not a PLY"), qPrintable(error));

        QTemporaryDir dir;
        QVERIFY(!PlyReader::read(dir.filePath("gone.ply"), &error));
        QVERIFY2(error.contains("gone.ply") && error.contains("no such file"), qPrintable(error));
        const QString path = dir.filePath("short.ply");
        QVERIFY(writeFileAtomically(path, bytes.chopped(1), &error));
        QVERIFY(!PlyReader::read(path, &error));
        QVERIFY2(error.startsWith(path + ": truncated"), qPrintable(error));
        // An empty frame (before any emission) is a valid cache.
        QVERIFY(PlyReader::decode(PlyWriter::encode(ParticleView{}), &error));
    }

    void csvReadsBack()
    {
        QTemporaryDir dir;
        const Arrays p;
        const QString path = dir.filePath("frame_0001.csv");
        QString error;
        QVERIFY2(CsvWriter::write(p.view(), path, &error), qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
        const QList<QByteArray> lines = file.readAll().split('\n');
        QCOMPARE(lines.size(), 5); // header, 3 rows, empty after the final newline
        QCOMPARE(lines[0], QByteArray("id,x,y,z,vx,vy,vz,r,g,b,a,size"));
        QVERIFY(lines[4].isEmpty());
        for (int i = 0; i < 3; ++i) {
            const QList<QByteArray> f = lines[i + 1].split(',');
            QCOMPARE(f.size(), 12);
            QCOMPARE(f[0].toULongLong(), static_cast<qulonglong>(p.id[i]));
            const float expected[] = {p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i],
                                      p.r[i], p.g[i], p.b[i], p.a[i], p.size[i]};
            for (int c = 0; c < 11; ++c) {
                bool ok = false;
                QCOMPARE(f[c + 1].toFloat(&ok), expected[c]); // exact: shortest round-trip form
                QVERIFY(ok);
            }
        }
    }

    void manifestFields()
    {
        QTemporaryDir dir;
        ExportManifest m;
        m.generator = "Keyswarm test";
        m.scene = "howdy.keyswarm";
        m.sceneHash = ExportManifest::hashScene("scene bytes");
        m.fps = 24;
        m.width = 1280;
        m.height = 720;
        m.firstFrame = 1;
        m.lastFrame = 240;
        m.particleCount = 12000;
        m.frames.push_back({1, "frame_0001.png", "frame_0001.ply", {}, 11000});
        m.frames.push_back({2, "frame_0002.png", "frame_0002.ply", {}, 12000});
        m.keyframes.push_back({"k1", "Howdy", "boundary", 30, 90});
        m.stoppedAtFrame = 3;
        m.stopReason = "cancelled";
        Camera camera;
        camera.centerX = 0.1;
        camera.centerY = -1.0 / 3.0;
        camera.visibleHeight = 2.7182818284590451;
        camera.width = 1280;
        camera.height = 720;
        m.camera = camera;
        RenderSettings look;
        look.background = {0.1f, 0.2f, 1.0f / 3.0f, 0.0f};
        look.blend = BlendMode::Alpha;
        look.softness = 0.35f;
        look.exposure = 1.1f;
        look.sizeMultiplier = 0.7f;
        look.minRadiusPx = 0.6f;
        m.look = look;
        const QString path = dir.filePath("manifest.json");
        QString error;
        QVERIFY2(m.write(path, &error), qPrintable(error));

        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(json["format"].toString(), QString("keyswarm-export"));
        QCOMPARE(json["version"].toInt(), ExportManifest::kVersion);
        QCOMPARE(json["fps"].toInt(), 24);
        QCOMPARE(json["width"].toInt(), 1280);
        QCOMPARE(json["height"].toInt(), 720);
        QCOMPARE(json["particleCount"].toInt(), 12000);
        QCOMPARE(json["sceneHash"].toString(), ExportManifest::hashScene("scene bytes"));
        QCOMPARE(json["frames"].toArray().size(), 2);
        QCOMPARE(json["frames"].toArray()[1].toObject()["png"].toString(), QString("frame_0002.png"));
        QVERIFY(!json["frames"].toArray()[1].toObject().contains("csv"));
        const QJsonObject key = json["keyframes"].toArray()[0].toObject();
        QCOMPARE(key["activationFrame"].toInt(), 30);
        QCOMPARE(key["arrivalFrame"].toInt(), 90);
        QCOMPARE(key["kind"].toString(), QString("boundary"));
        QCOMPARE(json["complete"].toBool(true), false);
        QCOMPARE(json["stoppedAtFrame"].toInt(), 3);
        QCOMPARE(json["stopReason"].toString(), QString("cancelled"));

        const auto back = ExportManifest::fromJson(json, &error);
        QVERIFY2(back.has_value(), qPrintable(error));
        QCOMPARE(back->toJson(), json);
        // Camera and look come back bit for bit from the file's text (render --from-cache needs it).
        QVERIFY(back->camera && back->look);
        QCOMPARE(back->camera->centerX, camera.centerX);
        QCOMPARE(back->camera->centerY, camera.centerY);
        QCOMPARE(back->camera->visibleHeight, camera.visibleHeight);
        QCOMPARE(back->camera->width, 1280);
        QVERIFY(!back->camera->view3d); // a 2D render's manifest has no 3D camera
        {
            ExportManifest turned = *back;
            Camera3D view;
            view.position = {1.0 / 3.0, 2.0, -4.5};
            view.up = {0.1, 1.0, 0.0};
            view.projection = Projection::Orthographic;
            view.orthoHeight = 3.25;
            turned.camera->view3d = view;
            const auto again = ExportManifest::fromJson(turned.toJson(), &error);
            QVERIFY2(again && again->camera, qPrintable(error));
            QCOMPARE(again->camera->view3d, std::optional<Camera3D>(view));
            QCOMPARE(again->camera->centerX, camera.centerX); // the old keys stay as they were
        }
        QCOMPARE(back->look->background, look.background);
        QCOMPARE(back->look->blend, BlendMode::Alpha);
        QCOMPARE(back->look->softness, look.softness);
        QCOMPARE(back->look->exposure, look.exposure);
        QCOMPARE(back->look->sizeMultiplier, look.sizeMultiplier);
        QCOMPARE(back->look->minRadiusPx, look.minRadiusPx);
        QJsonObject badLook = json;
        QJsonObject render = json["render"].toObject();
        render["softness"] = 3.0;
        badLook["render"] = render;
        QVERIFY(!ExportManifest::fromJson(badLook, &error));
        QVERIFY2(error.contains("render.softness"), qPrintable(error));
        QJsonObject badCamera = json;
        badCamera["camera"] = QJsonObject{{"centerX", 0}, {"centerY", 0}, {"visibleHeight", 2}, {"width", 0},
                                          {"height", 10}};
        QVERIFY(!ExportManifest::fromJson(badCamera, &error));
        QVERIFY2(error.contains("camera"), qPrintable(error));
        QJsonObject old = json;
        old.remove("camera");
        old.remove("render");
        const auto older = ExportManifest::fromJson(old, &error);
        QVERIFY(older && !older->camera && !older->look);

        QJsonObject broken = json;
        broken["frames"] = QJsonArray{QJsonObject{{"frame", 1.5}, {"particleCount", 1}}};
        QVERIFY(!ExportManifest::fromJson(broken, &error));
        QVERIFY2(error.contains("frames[0].frame"), qPrintable(error));
    }

    // The soundtrack's entry (issue 28) comes back as written: render --from-cache muxes it.
    void manifestAudioReadsBack()
    {
        ExportManifest m;
        m.fps = 30;
        m.width = 64;
        m.height = 36;
        m.audioFile = "/music/take 1.wav";
        m.audioOffsetFrames = -12;
        m.audioGain = 0.75;
        const QJsonObject json = m.toJson();
        QCOMPARE(json["audio"].toObject(),
                 (QJsonObject{{"file", "/music/take 1.wav"}, {"offsetFrames", -12}, {"gain", 0.75}}));
        QString error;
        const auto back = ExportManifest::fromJson(json, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->audioFile, m.audioFile);
        QCOMPARE(back->audioOffsetFrames, std::int64_t(-12));
        QCOMPARE(back->audioGain, 0.75);
        QCOMPARE(back->toJson(), json);
        // No soundtrack: no entry, and none read back.
        ExportManifest silent = m;
        silent.audioFile.clear();
        QVERIFY(!silent.toJson().contains("audio"));
        const auto unheard = ExportManifest::fromJson(silent.toJson(), &error);
        QVERIFY2(unheard && unheard->audioFile.isEmpty(), qPrintable(error));
        for (const auto& [audio, message] :
             {std::pair{QJsonObject{{"offsetFrames", 0}, {"gain", 1}}, "audio.file: must be a file name"},
              std::pair{QJsonObject{{"file", "a.wav"}, {"offsetFrames", 0.5}, {"gain", 1}}, "audio.offsetFrames"},
              std::pair{QJsonObject{{"file", "a.wav"}, {"offsetFrames", 0}, {"gain", -1}}, "audio.gain: must be a number >= 0"}}) {
            QJsonObject bad = json;
            bad["audio"] = audio;
            QVERIFY(!ExportManifest::fromJson(bad, &error));
            QVERIFY2(error.startsWith(QLatin1String(message)), qPrintable(error));
        }
    }

    void sceneHashIsSha256()
    {
        QCOMPARE(ExportManifest::hashScene("abc"),
                 QString("sha256:ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
    }

    void pngRoundTripKeepsAlpha()
    {
        QTemporaryDir dir;
        QImage image(7, 5, QImage::Format_RGBA8888);
        image.fill(QColor(10, 200, 30, 77));
        const QString path = dir.filePath("f.png");
        QString error;
        QVERIFY2(writePng(image, path, &error), qPrintable(error));
        const QImage back(path);
        QCOMPARE(back.size(), image.size());
        QVERIFY(back.hasAlphaChannel());
        QCOMPARE(back.pixelColor(3, 2), QColor(10, 200, 30, 77));
        QCOMPARE(back.colorSpace(), QColorSpace(QColorSpace::SRgb)); // the sRGB chunk
        // Every level writes a valid PNG with the same pixels.
        for (int level : {0, 1, 9}) {
            const QByteArray bytes = encodePng(image, &error, level);
            QVERIFY(!bytes.isEmpty());
            QVERIFY(samePixels(QImage::fromData(bytes, "png"), image));
        }
    }

    void pngFormats()
    {
        // The renderer's opaque format becomes 8-bit RGB; a gradient checks the Up filter.
        QImage opaque(300, 40, QImage::Format_RGBX8888);
        for (int y = 0; y < opaque.height(); ++y)
            for (int x = 0; x < opaque.width(); ++x)
                opaque.setPixelColor(x, y, QColor(x % 256, (x * y) % 256, (255 - y) % 256));
        QString error;
        const QImage back = QImage::fromData(encodePng(opaque, &error), "png");
        QVERIFY(!back.hasAlphaChannel());
        QVERIFY(samePixels(back, opaque));
        // Same pixels, same bytes.
        QCOMPARE(encodePng(opaque), encodePng(opaque.copy()));
        // Any other format goes through Qt's writer and still round-trips.
        const QImage argb = opaque.convertToFormat(QImage::Format_ARGB32);
        QVERIFY(samePixels(QImage::fromData(encodePng(argb, &error), "png"), argb));
    }

    void failedWritesLeaveNothing()
    {
        QTemporaryDir dir;
        const Arrays p;
        QString error;
        const QString png = unwritablePath(dir, "frame_0001.png");
        QImage image(4, 4, QImage::Format_RGBA8888);
        image.fill(Qt::red);
        QVERIFY(!writePng(image, png, &error));
        QVERIFY2(error.contains("frame_0001.png"), qPrintable(error));
        QVERIFY(!PlyWriter::write(p.view(), unwritablePath(dir, "a.ply"), &error));
        QVERIFY2(error.contains("a.ply"), qPrintable(error));
        QVERIFY(!CsvWriter::write(p.view(), unwritablePath(dir, "a.csv"), &error));
        QVERIFY2(error.contains("a.csv"), qPrintable(error));
        QVERIFY(!ExportManifest().write(unwritablePath(dir, "manifest.json"), &error));
        QVERIFY2(error.contains("manifest.json"), qPrintable(error));

        // A writer that fails half way: the old file stays whole, no temporary is left behind.
        const QString path = dir.filePath("keep.bin");
        QVERIFY(writeFileAtomically(path, QByteArray("old contents"), &error));
        const bool ok = writeFileAtomically(
            path,
            [](QIODevice& device, QString* why) {
                device.write("new but incompl");
                *why = "simulated failure";
                return false;
            },
            &error);
        QVERIFY(!ok);
        QVERIFY2(error.contains("keep.bin") && error.contains("simulated failure"), qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray("old contents"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
                 QStringList({"keep.bin", "not-a-folder"}));

        // A null image is refused before anything is created.
        QVERIFY(!writePng(QImage(), dir.filePath("null.png"), &error));
        QVERIFY(!QFile::exists(dir.filePath("null.png")));
    }
};

QTEST_GUILESS_MAIN(TestExporters)
#include "test_exporters.moc"
