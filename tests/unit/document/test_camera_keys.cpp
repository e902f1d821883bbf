// The moving document camera (issue 25): its fields are ordinary animations; a document written
// before them, with a `settings.camera.keys` list, is migrated on read into those animations with the
// same camera at every time; the commands that key the whole camera; the export that carries it.

#include "document/commands/animation_commands.h"
#include "document/commands/camera_key_commands.h"
#include "document/commands/set_camera_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/export_request.h"
#include "document/fields/settings_fields.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "legacy_camera_path.h"
#include "sim/auto_handles.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>
#include <QUndoStack>

using namespace ks;
using namespace ks::doc;

namespace {

QByteArray withCamera(const QByteArray& camera)
{
    return R"({"format": "keyswarm", "version": 1,
               "settings": {"fps": 30, "substeps": 4, "durationFrames": 100, "camera": )" +
           camera + R"(},
               "sources": [{"id": 1, "shape": "ball", "count": 10}]})";
}

/// The path of the DocumentError reading `json` gives ("" when it loads).
QString errorPath(const QByteArray& json)
{
    try {
        SceneReader::read(json);
    } catch (const DocumentError& e) {
        return e.path();
    }
    return {};
}

/// The keys of kOldMove as render::CameraKey (a key leaves out what it does not set).
std::vector<render::CameraKey> oldMoveKeys()
{
    return {{.frame = 0, .position = {0, 0, 6}, .target = {0, 0, 0}, .fovDegrees = 35},
            {.frame = 20, .position = {3, 1, 5}, .target = {0, 0.2, 0}, .fovDegrees = 35},
            {.frame = 48,
             .position = {4, 2, 4},
             .target = {0, 0.5, 0},
             .up = {0, 1, 0.1},
             .fovDegrees = 35,
             .orthoHeight = 3}};
}

/// A camera move as documents before issue 25 wrote it.
const QByteArray kOldMove = R"({"position": [0, 0, 6], "fov": 50,
    "keys": [{"frame": 0, "position": [0, 0, 6], "target": [0, 0, 0], "fov": 35},
             {"frame": 20, "position": [3, 1, 5], "target": [0, 0.2, 0], "fov": 35},
             {"frame": 48, "position": [4, 2, 4], "target": [0, 0.5, 0], "up": [0, 1, 0.1], "fov": 35,
              "orthoHeight": 3}]})";

render::Camera3D viewAt(double x)
{
    render::Camera3D view;
    view.position = {x, 1.0, 5.0};
    view.fovDegrees = 30.0;
    return view;
}

} // namespace

class TestCameraKeys : public QObject
{
    Q_OBJECT

private slots:
    void anOldCameraMoveIsMigratedToTheSameCameraAtEveryTime()
    {
        const Scene scene = SceneReader::read(withCamera(kOldMove));
        const Settings& s = scene.settings;
        // What changes between the keys became animations; what does not (the field of view) a
        // plain value: the keys' own, not the camera's 50.
        QCOMPARE(s.animations.size(), std::size_t{4});
        QVERIFY(s.animations.contains("camera.position") && s.animations.contains("camera.target"));
        QVERIFY(s.animations.contains("camera.up") && s.animations.contains("camera.orthoHeight"));
        QCOMPARE(s.camera->fovDegrees, 35.0);
        QCOMPARE(s.animations.at("camera.position").keys[1].interpolation, sim::Interpolation::Bezier);
        QCOMPARE(s.camera->position, Eigen::Vector3d(0, 0, 6)); // the first key's
        // The camera at every frame and between frames is the one the key list gave.
        const render::CameraMotion motion = settings_fields::cameraMotionOf(s);
        double worst = 0.0;
        for (double f = -2.0; f <= 60.0; f += 0.25)
            worst = std::max(worst, test::cameraDistance(motion.at(*s.camera, f),
                                                         test::legacyCameraAt(*s.camera, oldMoveKeys(), f)));
        QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
        // Written back it is the ordinary animations, no key list; read again, the same settings.
        const QByteArray written = SceneWriter::write(scene);
        const QJsonObject camera =
            QJsonDocument::fromJson(written).object()["settings"].toObject()["camera"].toObject();
        QVERIFY(!camera["keys"].isArray());
        QCOMPARE(camera["position"].toObject()["keys"].toArray().size(), 3);
        QCOMPARE(camera["fov"].toDouble(), 35.0);
        QCOMPARE(SceneReader::read(written).settings, s);
        QCOMPARE(SceneWriter::write(SceneReader::read(written)), written);
    }

    void aStillCameraReadsAndWritesAsBefore()
    {
        const QByteArray still = withCamera(R"({"position": [0, 0, 6], "target": [0, 1, 0], "fov": 30})");
        const Scene scene = SceneReader::read(still);
        QVERIFY(scene.settings.animations.empty());
        const QByteArray written = SceneWriter::write(scene);
        QVERIFY(!written.contains("\"keys\""));
        QCOMPARE(SceneWriter::write(SceneReader::read(written)), written);
    }

    void badKeysNameTheirPlace()
    {
        const QByteArray k0 = R"({"frame": 10, "position": [0, 0, 6], "target": [0, 0, 0]})";
        const QByteArray k1 = R"({"frame": 5, "position": [1, 0, 6], "target": [0, 0, 0]})";
        QCOMPARE(errorPath(withCamera(R"({"position": [0, 0, 6], "keys": [)" + k0 + ", " + k1 + "]}")),
                 QStringLiteral("settings.camera.keys[1].frame"));
        QCOMPARE(
            errorPath(withCamera(R"({"position": [0, 0, 6], "keys": [{"frame": 3, "target": [0, 0, 0]}]})")),
            QStringLiteral("settings.camera.keys[0].position"));
        QCOMPARE(errorPath(withCamera(R"({"position": [0, 0, 6], "keys": [{"frame": 3, "position": [0, 0, 6],
                                          "target": [0, 0, 0], "fov": 190}]})")),
                 QStringLiteral("settings.camera.keys[0].fov"));
        QCOMPARE(errorPath(withCamera(R"({"keys": [)" + k0 + "]}")), QStringLiteral("settings.camera.keys"));
        // The old list and the new animations at once: which would win is not for the reader to guess.
        QCOMPARE(errorPath(withCamera(
                     R"({"position": {"keys": [{"frame": 0, "value": [0, 0, 6]}]}, "keys": [)" + k0 + "]}")),
                 QStringLiteral("settings.camera.keys"));
        // A camera field's animation: the key that is wrong.
        QCOMPARE(errorPath(withCamera(R"({"position": [0, 0, 6],
                                          "fov": {"keys": [{"frame": 0, "value": 30}, {"frame": 10, "value": 190}]}})")),
                 QStringLiteral("settings.camera.fov.keys[1].value"));
        // A move whose camera looks at its own position at some frame: the field and the frame.
        QCOMPARE(errorPath(withCamera(R"({"position": {"keys": [{"frame": 0, "value": [0, 0, 6]},
                                                                {"frame": 10, "value": [0, 0, -6]}]}})")),
                 QStringLiteral("settings.camera.target"));
    }

    void theWholeCameraIsKeyedOneUndoStepEach()
    {
        Document doc;
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(0.0), 20));
        QVERIFY(doc.scene().settings.camera); // the first key made the camera
        QCOMPARE(doc.scene().settings.animations.size(), settings_fields::cameraMotionFields().size());
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(2.0), 5));
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(3.0), 20)); // replaces
        const sim::Animation& position = doc.scene().settings.animations.at("camera.position");
        QCOMPARE(position.keys.size(), std::size_t{2});
        QCOMPARE(position.keys[0].time, 5.0);
        QCOMPARE(position.keys[1].value[0], 3.0);
        QCOMPARE(doc.scene().settings.camera->position.x(), 2.0); // the plain value: the first key's
        QCOMPARE(settings_fields::cameraMotionOf(doc.scene().settings).at(*doc.scene().settings.camera, 20.0),
                 viewAt(3.0));
        QVERIFY(ChangeCameraKeys::removeKey(&doc, 6) == nullptr);
        doc.undoStack()->push(ChangeCameraKeys::removeKey(&doc, 5));
        QCOMPARE(doc.scene().settings.animations.at("camera.position").keys.size(), std::size_t{1});
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().settings.animations.at("camera.position").keys.size(), std::size_t{2});
        // An orthographic view makes the camera orthographic: the key renders what the view shows.
        render::Camera3D flat = viewAt(1.0);
        flat.projection = render::Projection::Orthographic;
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, flat, 40));
        QCOMPARE(doc.scene().settings.camera->projection, render::Projection::Orthographic);
        // Clearing the camera clears its animations; undo brings both back.
        doc.undoStack()->push(new SetCamera(&doc, std::nullopt));
        QVERIFY(doc.scene().settings.animations.empty());
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().settings.animations.at("camera.position").keys.size(), std::size_t{3});
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        QVERIFY(!doc.scene().settings.camera);
        QVERIFY(doc.scene().settings.animations.empty());
    }

    void newKeysAreSmoothAndTheirNeighboursFollow()
    {
        // View > Key Camera at Current Frame: Bézier keys with automatic handles (sim/auto_handles.h),
        // not linear ones with a kink at each key.
        Document doc;
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(0.0), 0));
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(4.0), 60));
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(1.0), 20)); // between them
        for (const auto& [field, animation] : doc.scene().settings.animations) {
            QCOMPARE(animation.keys.size(), std::size_t{3});
            for (std::size_t i = 0; i < 3; ++i) {
                QCOMPARE(animation.keys[i].interpolation, sim::Interpolation::Bezier);
                QVERIFY2(sim::hasAutoHandles(animation, i), field.c_str());
            }
        }
        const sim::Animation& position = doc.scene().settings.animations.at("camera.position");
        // The first key's out handle now reaches a third of the way to frame 20 (it was zero long
        // while it was the only key); the middle key's x slope is Catmull-Rom's (4 - 0) / 60,
        // which the 1 / 20 secant before it allows (<= 3 / 20).
        QCOMPARE(position.keys[0].out.time, 20.0 / 3.0);
        QVERIFY(std::abs(position.keys[1].out.value[0] - 4.0 / 60.0 * 40.0 / 3.0) < 1e-12);
        QVERIFY(std::abs(position.keys[1].in.value[0] + 4.0 / 60.0 * 20.0 / 3.0) < 1e-12);
        // y and z do not change: flat handles.
        QCOMPARE(position.keys[1].out.value[1], 0.0);
        QCOMPARE(position.keys[1].out.value[2], 0.0);
        // The move is smooth through the middle key and never goes back.
        const render::CameraMotion motion = settings_fields::cameraMotionOf(doc.scene().settings);
        double previous = -1.0;
        for (double f = 0.0; f <= 60.0; f += 0.25) {
            const double x = motion.at(*doc.scene().settings.camera, f).position.x();
            QVERIFY(x >= previous);
            previous = x;
        }
        // A handle the user edited is kept when a key is added next to it.
        sim::Animation edited = position;
        edited.keys[2].in.value[0] = -0.25;
        doc.undoStack()->push(new SetFieldAnimation(&doc, ItemKind::Settings, 0,
                                                    settings_fields::cameraPosition.info, edited));
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(3.0), 40));
        const sim::Animation& after = doc.scene().settings.animations.at("camera.position");
        QCOMPARE(after.keys.size(), std::size_t{4});
        QCOMPARE(after.keys[3].in.value[0], -0.25);
        QVERIFY(sim::hasAutoHandles(after, 1) && sim::hasAutoHandles(after, 2));
        QCOMPARE(after.keys[1].out.time, 20.0 / 3.0); // its segment is 20 frames long now
        // Removing a key recomputes its neighbours' automatic handles; undo gives the old ones.
        const sim::Animation before = after;
        doc.undoStack()->push(ChangeCameraKeys::removeKey(&doc, 40));
        const sim::Animation& removed = doc.scene().settings.animations.at("camera.position");
        QCOMPARE(removed.keys[1].out.time, 40.0 / 3.0);
        QVERIFY(sim::hasAutoHandles(removed, 1));
        QCOMPARE(removed.keys[2].in.value[0], -0.25); // still the user's
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().settings.animations.at("camera.position"), before);
    }

    void aBadKeyIsRefusedBeforeItIsPushed()
    {
        Document doc;
        render::Camera3D blind = viewAt(0.0);
        blind.target = blind.position;
        try {
            ChangeCameraKeys::setKey(&doc, blind, 10);
            QFAIL("a key looking at its own position was accepted");
        } catch (const DocumentError& e) {
            QVERIFY2(e.path().contains(QStringLiteral("camera")), qPrintable(e.path()));
        }
        QVERIFY(!doc.scene().settings.camera);
    }

    void theExportCarriesTheMove()
    {
        const Scene scene = SceneReader::read(withCamera(kOldMove));
        ExportRequest request;
        request.outputDir = QStringLiteral("/tmp/unused");
        const render::ExportDef def = exportDefOf(scene, request);
        QCOMPARE(def.cameraMotion, settings_fields::cameraMotionOf(scene.settings));
        QCOMPARE(*def.cameraAt(48).view3d, test::legacyCameraAt(*scene.settings.camera, oldMoveKeys(), 48.0));
        QVERIFY(def.cameraAt(0).view3d->position != def.cameraAt(30).view3d->position);
        QVERIFY(def.validate().isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestCameraKeys)
#include "test_camera_keys.moc"
