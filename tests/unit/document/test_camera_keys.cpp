// The keyframed document camera: settings.camera.keys read, written and checked through the field
// tables, the commands that add and remove keys, and the export definition that carries them.

#include "document/commands/camera_key_commands.h"
#include "document/commands/set_camera_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/export_request.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"

#include <QTest>
#include <QUndoStack>

using namespace ks;
using namespace ks::doc;

namespace {

QByteArray withCamera(const QByteArray& camera)
{
    return R"({"format": "keyswarm", "version": 1,
               "settings": {"fps": 30, "substeps": 4, "durationFrames": 100, "camera": )" + camera + R"(},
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
    void keysAreReadAndWrittenBack()
    {
        const Scene scene = SceneReader::read(withCamera(R"({"position": [0, 0, 6],
            "keys": [{"frame": 0, "position": [0, 0, 6], "target": [0, 0, 0], "fov": 35},
                     {"frame": 48, "position": [4, 2, 4], "target": [0, 0.5, 0], "up": [0, 1, 0.1],
                      "orthoHeight": 3}]})"));
        const std::vector<render::CameraKey>& keys = scene.settings.cameraKeys;
        QCOMPARE(keys.size(), std::size_t{2});
        QCOMPARE(keys[0].fovDegrees, 35.0);
        QCOMPARE(keys[1].frame, std::int64_t{48});
        QCOMPARE(keys[1].up, Eigen::Vector3d(0.0, 1.0, 0.1));
        QCOMPARE(keys[1].orthoHeight, 3.0);
        QCOMPARE(SceneReader::read(SceneWriter::write(scene)).settings, scene.settings);
        // Without keys nothing about the file changes.
        const Scene still = SceneReader::read(withCamera(R"({"position": [0, 0, 6]})"));
        QVERIFY(!SceneWriter::write(still).contains("\"keys\""));
    }

    void badKeysNameTheirPlace()
    {
        const QByteArray k0 = R"({"frame": 10, "position": [0, 0, 6], "target": [0, 0, 0]})";
        const QByteArray k1 = R"({"frame": 5, "position": [1, 0, 6], "target": [0, 0, 0]})";
        QCOMPARE(errorPath(withCamera(R"({"position": [0, 0, 6], "keys": [)" + k0 + ", " + k1 + "]}")),
                 QStringLiteral("settings.camera.keys[1].frame"));
        QCOMPARE(errorPath(withCamera(R"({"position": [0, 0, 6], "keys": [{"frame": 3, "target": [0, 0, 0]}]})")),
                 QStringLiteral("settings.camera.keys[0].position"));
        QCOMPARE(errorPath(withCamera(R"({"position": [0, 0, 6], "keys": [{"frame": 3, "position": [0, 0, 6],
                                          "target": [0, 0, 0], "fov": 190}]})")),
                 QStringLiteral("settings.camera.keys[0].fov"));
        QCOMPARE(errorPath(withCamera(R"({"keys": [)" + k0 + "]}")), QStringLiteral("settings.camera.keys"));
        // A key whose camera looks at its own position: refused for the frame it is at.
        QCOMPARE(errorPath(withCamera(R"({"position": [0, 0, 6], "keys": [{"frame": 3, "position": [0, 0, 0],
                                          "target": [0, 0, 0]}]})")),
                 QStringLiteral("settings.camera.keys"));
    }

    void keysAreSetAndRemovedOneUndoStepEach()
    {
        Document doc;
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(0.0), 20));
        QVERIFY(doc.scene().settings.camera); // the first key made the camera
        QCOMPARE(doc.scene().settings.cameraKeys.size(), std::size_t{1});
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(2.0), 5));
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(3.0), 20)); // replaces
        const std::vector<render::CameraKey>& keys = doc.scene().settings.cameraKeys;
        QCOMPARE(keys.size(), std::size_t{2});
        QCOMPARE(keys[0].frame, std::int64_t{5});
        QCOMPARE(keys[1], render::CameraKey::of(viewAt(3.0), 20));
        QVERIFY(ChangeCameraKeys::removeKey(&doc, 6) == nullptr);
        doc.undoStack()->push(ChangeCameraKeys::removeKey(&doc, 5));
        QCOMPARE(doc.scene().settings.cameraKeys.size(), std::size_t{1});
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().settings.cameraKeys.size(), std::size_t{2});
        // An orthographic view makes the camera orthographic: the key renders what the view shows.
        render::Camera3D flat = viewAt(1.0);
        flat.projection = render::Projection::Orthographic;
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, flat, 40));
        QCOMPARE(doc.scene().settings.camera->projection, render::Projection::Orthographic);
        // Clearing the camera clears its keys; undo brings both back.
        doc.undoStack()->push(new SetCamera(&doc, std::nullopt));
        QVERIFY(doc.scene().settings.cameraKeys.empty());
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().settings.cameraKeys.size(), std::size_t{3});
        while (doc.undoStack()->canUndo())
            doc.undoStack()->undo();
        QVERIFY(!doc.scene().settings.camera);
        QVERIFY(doc.scene().settings.cameraKeys.empty());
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

    void theExportCarriesTheKeys()
    {
        Document doc;
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(0.0), 0));
        doc.undoStack()->push(ChangeCameraKeys::setKey(&doc, viewAt(2.0), 30));
        ExportRequest request;
        request.outputDir = QStringLiteral("/tmp/unused");
        const render::ExportDef def = exportDefOf(doc.scene(), request);
        QCOMPARE(def.cameraKeys, doc.scene().settings.cameraKeys);
        QCOMPARE(*def.cameraAt(30).view3d, render::cameraAt(*doc.scene().settings.camera, def.cameraKeys, 30.0));
        QVERIFY(def.cameraAt(0).view3d->position != def.cameraAt(30).view3d->position);
        QVERIFY(def.validate().isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestCameraKeys)
#include "test_camera_keys.moc"
