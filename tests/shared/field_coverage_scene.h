#pragma once

// A scene in which every field of every item kind means something for at least one item: the
// howdy example plus one item of each kind, mode and origin the examples leave out. Shared by the
// field-description property test and the inspector test.

#include "document/examples.h"
#include "document/scene.h"

namespace ks::testing {

inline doc::Scene fieldCoverageScene()
{
    using namespace ks::doc;
    Scene s = exampleScene(QStringLiteral("howdy"));
    s.exportSettings.firstFrame = 0;
    s.exportSettings.lastFrame = 100;
    s.exportSettings.voxelSize = 0.01;
    s.settings.playIn = 10; // the saved play range (both ends) and a marker
    s.settings.playOut = 100;
    s.settings.markers = {doc::Marker{30, QStringLiteral("beat")}};
    s.settings.audioFile = QStringLiteral("music.wav"); // a soundtrack (its offset and gain apply)
    s.settings.audioLowHz = 1.5; // below every audio.highHz the property test tries (up to 10 Hz)
    s.settings.camera.emplace();
    s.settings.camera->position = {1.0, 0.5, 4.0};
    // An image sprite (its picture embedded, a 2x2 PNG), turned and spinning.
    s.settings.spriteKind = render::SpriteKind::Image;
    s.settings.spriteImage.data = QByteArray::fromBase64(
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAEUlEQVR4nGP4////CRBmgDEAiRAPFZFxAGYAAAAASUVORK5CYII=");
    s.settings.spriteRotationJitter = 30.0;
    s.settings.spriteSpin = 12.0;
    std::uint32_t id = 100;
    const std::uint32_t text = s.shapes.front().id;

    Shape square;
    square.id = id++;
    square.name = "square";
    geometry::PolygonWithHoles p;
    p.outer.points = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
    square.paths = geometry::pathsFrom(geometry::Shape{{p}});
    s.shapes.push_back(square);
    Shape svg;
    svg.id = id++;
    svg.name = "svg";
    svg.origin = ShapeOrigin::Svg;
    svg.asset.data = QByteArrayLiteral("<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
                                       "<rect width='10' height='10'/></svg>");
    svg.extrusion.depth = 0.5;
    svg.extrusion.fill = geometry::MeshFill::Surface;
    s.shapes.push_back(svg);
    Shape image;
    image.id = id++;
    image.name = "image";
    image.origin = ShapeOrigin::Image;
    image.asset.file = QStringLiteral("missing.png");
    s.shapes.push_back(image);
    Shape mesh;
    mesh.id = id++;
    mesh.name = "mesh";
    mesh.origin = ShapeOrigin::Mesh;
    mesh.mesh.format = QStringLiteral("off");
    mesh.asset.data = QByteArrayLiteral("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    s.shapes.push_back(mesh);

    for (sim::SourceShape shape : {sim::SourceShape::Disk, sim::SourceShape::Rectangle, sim::SourceShape::Points}) {
        Source src;
        src.def.id = id++;
        src.def.name = "source";
        src.def.shape = shape;
        src.def.count = 100;
        src.def.emission = sim::EmissionMode::Rate;
        if (shape == sim::SourceShape::Points)
            src.def.points = {{0, 0, 0}, {0.1, 0, 0}};
        s.sources.push_back(src);
    }
    Source filled;
    filled.def.id = id++;
    filled.def.shape = sim::SourceShape::Points;
    filled.fromShape = square.id;
    s.sources.push_back(filled);

    for (sim::ForceKind kind : {sim::ForceKind::Gravity, sim::ForceKind::Wind, sim::ForceKind::Vortex,
                                sim::ForceKind::Attractor}) {
        Force f;
        f.def.id = id++;
        f.def.kind = kind;
        f.endFrame = 200.0;
        f.def.region.kind = kind == sim::ForceKind::Vortex ? sim::RegionKind::Sphere : sim::RegionKind::Box;
        s.forces.push_back(f);
    }

    const Keyframe form = s.keyframes.front();
    const auto add = [&](auto edit) {
        Keyframe k = form;
        k.id = id++;
        edit(k);
        s.keyframes.push_back(k);
    };
    add([](Keyframe& k) {
        k.selection.mode = sim::SelectionMode::IdRange;
        k.selection.idLast = 10;
        k.weight.function = sim::WeightFunction::Curve;
        k.weight.curve = {1.0, 0.5, 0.0};
    });
    add([&](Keyframe& k) {
        k.selection.mode = sim::SelectionMode::Region;
        k.selection.region.kind = sim::RegionKind::Sphere;
        k.weight.function = sim::WeightFunction::Constant;
        k.target.morphFrom = square.id;
    });
    add([](Keyframe& k) {
        k.selection.mode = sim::SelectionMode::Region;
        k.selection.region.kind = sim::RegionKind::Box;
    });
    add([&](Keyframe& k) {
        k.selection.mode = sim::SelectionMode::Count;
        k.selection.count = 10;
        k.target.kind = TargetKind::Points;
        k.target.points = {{0, 0, 0}, {0.1, 0.1, 0}};
        k.target.pairing = sim::PointPairing::Assign;
    });
    add([&](Keyframe& k) {
        k.selection.mode = sim::SelectionMode::Group;
        k.selection.group = s.sources.front().def.id;
        k.target.kind = TargetKind::Snapshot;
    });
    // Volumes first: the tests that edit areas take the last density keyframe, the plane one.
    add([&](Keyframe& k) {
        k.kind = sim::KeyframeKind::Density;
        DensityArea box;
        box.kind = AreaKind::Box;
        box.center = sim::Vec3(0.5, 0.0, 0.25);
        box.fraction = 0.25;
        DensityArea ball = box;
        ball.kind = AreaKind::Sphere;
        DensityArea solid;
        solid.shape = mesh.id;
        solid.fraction = 0.25;
        k.density.areas = {box, ball, solid};
    });
    add([&](Keyframe& k) {
        k.kind = sim::KeyframeKind::Density;
        k.density.areas = {DensityArea{text, 0.0, 0, 0.5}, DensityArea{square.id, 0.0, 0, 0.5}};
    });
    add([&](Keyframe& k) {
        k.kind = sim::KeyframeKind::Attribute;
        k.attributes.color = sim::Vec4(1.0, 0.5, 0.25, 1.0);
        k.colorsFromImage = image.id;
        k.attributes.easing.curve = sim::EasingCurve::Bezier; // a custom easing (its two handles)
    });

    Obstacle circle;
    circle.def.id = id++;
    circle.def.center = sim::Vec3(0.5, 0.5, 0.0);
    s.obstacles.push_back(circle);
    Obstacle polygon;
    polygon.def.id = id++;
    polygon.def.kind = sim::ObstacleKind::Polygon;
    polygon.fromShape = square.id;
    s.obstacles.push_back(polygon);
    for (sim::ObstacleKind kind : {sim::ObstacleKind::Sphere, sim::ObstacleKind::Box, sim::ObstacleKind::Mesh}) {
        Obstacle solid;
        solid.def.id = id++;
        solid.def.kind = kind;
        if (kind == sim::ObstacleKind::Mesh)
            solid.fromShape = mesh.id; // the closed tetrahedron
        else
            solid.def.center = sim::Vec3(-0.5, 0.5, 0.25);
        s.obstacles.push_back(solid);
    }
    return s;
}

} // namespace ks::testing
