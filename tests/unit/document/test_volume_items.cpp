// Volumes in the document (issue 16): density areas of kind box and sphere and of a closed mesh
// shape, obstacles of kind sphere, box and mesh. Read, written back the same, built into the
// engine's volumes, and refused with the JSON path of the problem.
#include "document/document_error.h"
#include "document/examples.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 1,
    "settings": { "fps": 30, "substeps": 4, "durationFrames": 60 },
    "sources": [ { "id": 1, "shape": "ball", "count": 100 } ],
    "shapes": [ { "id": 2, "origin": "drawn", "polygons": [ { "outer": [[0, 0], [1, 0], [1, 1]] } ] } ],
    "keyframes": [ { "id": 3, "kind": "density", "activation": 1, "arrival": 20,
        "density": { "areas": [
            { "kind": "box", "center": [1, 2, 3], "halfExtents": [0.5, 0.25, 2], "fraction": 0.5 },
            { "kind": "sphere", "center": [-1, 0, 0.5], "radius": 0.75, "count": 20 },
            { "shape": 2, "z": 0.5, "fraction": 0.2 } ] } } ],
    "obstacles": [
        { "id": 4, "kind": "sphere", "center": [0, 1, -2], "radius": 0.3 },
        { "id": 5, "kind": "box", "center": [2, 0, 1], "halfExtents": [0.1, 0.2, 0.3] },
        { "id": 6, "kind": "circle", "center": [3, 3], "radius": 0.2 } ]
})";

QString readError(QByteArray json)
{
    try {
        doc::SceneReader::read(json);
    } catch (const doc::DocumentError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

QString buildError(const doc::Scene& scene)
{
    try {
        doc::toSceneDef(scene, doc::exampleDir());
    } catch (const doc::DocumentError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

std::size_t meshShape(const doc::Scene& s)
{
    for (std::size_t i = 0; i < s.shapes.size(); ++i)
        if (s.shapes[i].origin == doc::ShapeOrigin::Mesh)
            return i;
    return s.shapes.size();
}

} // namespace

class TestVolumeItems : public QObject
{
    Q_OBJECT

private slots:
    void readWriteAndBuild()
    {
        const doc::Scene scene = doc::SceneReader::read(kScene);
        const auto& areas = scene.keyframes[0].density.areas;
        QCOMPARE(areas[0].kind, doc::AreaKind::Box);
        QCOMPARE(areas[0].halfExtents, sim::Vec3(0.5, 0.25, 2));
        QCOMPARE(areas[1].kind, doc::AreaKind::Sphere);
        QCOMPARE(areas[1].radius, 0.75);
        QCOMPARE(areas[2].kind, doc::AreaKind::Shape);
        QCOMPARE(scene.obstacles[0].def.kind, sim::ObstacleKind::Sphere);
        QCOMPARE(scene.obstacles[0].def.center, sim::Vec3(0, 1, -2));
        QCOMPARE(scene.obstacles[1].def.halfExtents, sim::Vec3(0.1, 0.2, 0.3));
        QCOMPARE(scene.obstacles[2].def.center, sim::Vec3(3, 3, 0));
        QCOMPARE(doc::SceneReader::read(doc::SceneWriter::write(scene)), scene);
        // A circle keeps its two-number centre in the file.
        const QJsonObject written = QJsonDocument::fromJson(doc::SceneWriter::write(scene)).object();
        QCOMPARE(written[QStringLiteral("obstacles")].toArray()[2].toObject()[QStringLiteral("center")].toArray().size(), 2);
        QCOMPARE(written[QStringLiteral("obstacles")].toArray()[0].toObject()[QStringLiteral("center")].toArray().size(), 3);

        const sim::SceneDef def = doc::toSceneDef(scene, QDir());
        const auto& da = def.keyframes[0].density.areas;
        QVERIFY(da[0].volume && da[0].volume->kind == geometry::VolumeKind::Box);
        QCOMPARE(da[0].volume->center, geometry::Point3(1, 2, 3));
        QVERIFY(da[1].volume && da[1].volume->kind == geometry::VolumeKind::Sphere);
        QVERIFY(!da[2].volume);
        QCOMPARE(da[2].z, 0.5);
        QCOMPARE(def.obstacles[1].kind, sim::ObstacleKind::Box);
    }

    void badVolumesNameTheirPath()
    {
        QByteArray json(kScene);
        QVERIFY(readError(QByteArray(json).replace("\"radius\": 0.75", "\"radius\": 0"))
                    .startsWith("keyframes[0].density.areas[1].radius"));
        QVERIFY(readError(QByteArray(json).replace("[0.1, 0.2, 0.3]", "[0.1, -0.2, 0.3]"))
                    .startsWith("obstacles[1].halfExtents[1]"));
        // A box area has no shape; a circle no z in its centre.
        QVERIFY(readError(QByteArray(json).replace("\"kind\": \"box\", \"center\"", "\"kind\": \"box\", \"shape\": 2, \"center\""))
                    .startsWith("keyframes[0].density.areas[0].shape"));
        QVERIFY(readError(QByteArray(json).replace("[3, 3]", "[3, 3, 1]")).startsWith("obstacles[2].center"));
        QVERIFY(readError(QByteArray(json).replace("\"kind\": \"sphere\", \"center\": [0, 1, -2]",
                                                   "\"kind\": \"sphere\", \"center\": [0, 1]"))
                    .startsWith("obstacles[0].center"));
    }

    void closedMeshShapesAreVolumes()
    {
        // The torus example's mesh is closed: a density area and an obstacle of it are its volume.
        doc::Scene scene = doc::exampleScene(QStringLiteral("torus"));
        const std::uint32_t torus = scene.shapes[meshShape(scene)].id;
        doc::Keyframe k;
        k.id = scene.nextId();
        k.kind = sim::KeyframeKind::Density;
        k.activation = 10;
        k.arrival = 40;
        doc::DensityArea area;
        area.shape = torus;
        area.fraction = 0.5;
        k.density.areas = {area};
        scene.keyframes.push_back(k);
        doc::Obstacle o;
        o.def.id = scene.nextId();
        o.def.kind = sim::ObstacleKind::Mesh;
        o.fromShape = torus;
        scene.obstacles.push_back(o);
        const sim::SceneDef def = doc::toSceneDef(scene, doc::exampleDir());
        const auto& da = def.keyframes.back().density.areas[0];
        QVERIFY(da.volume && da.volume->kind == geometry::VolumeKind::Mesh && da.volume->mesh.closed);
        QVERIFY(!def.obstacles.back().mesh.triangles.empty());
        QCOMPARE(doc::SceneReader::read(doc::SceneWriter::write(scene)), scene);

        // A mesh obstacle needs a mesh shape.
        doc::Scene drawn = doc::SceneReader::read(kScene);
        doc::Obstacle bad;
        bad.def.id = 50;
        bad.def.kind = sim::ObstacleKind::Mesh;
        bad.fromShape = 2;
        drawn.obstacles.push_back(bad);
        QVERIFY2(buildError(drawn).startsWith("obstacles[3].fromShape: shape 2 is not a mesh"), qPrintable(buildError(drawn)));
    }
};

QTEST_GUILESS_MAIN(TestVolumeItems)
#include "test_volume_items.moc"
