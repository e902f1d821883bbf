#pragma once
// Shared by the authoring tests (outliner, Edit menu, source tools): a small scene with one item of
// every kind, and real mouse gestures on a widget.
#include "canvas.h"
#include "document/scene.h"

#include <QApplication>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QMouseEvent>
#include <QtTest>

namespace ks::testing {

/// Source 1 ("ball"), force 2 ("drag"), shape 3 ("square", drawn), keyframes 4 ("tint") and 5
/// ("fade", attribute), obstacle 6 ("rock", circle), source 7 ("fill", emits from shape 3).
inline doc::Scene authoringScene()
{
    doc::Scene scene;
    scene.settings.durationFrames = 60;
    doc::Source ball;
    ball.def.id = 1;
    ball.def.name = "ball";
    ball.def.count = 300;
    ball.def.radius = 0.2;
    ball.def.center = sim::Vec3(-0.5, 0.0, 0.0);
    ball.def.size = 0.01;
    scene.sources.push_back(ball);
    doc::Force drag;
    drag.def.id = 2;
    drag.def.name = "drag";
    drag.def.kind = sim::ForceKind::Drag;
    scene.forces.push_back(drag);
    doc::Shape square;
    square.id = 3;
    square.name = "square";
    square.origin = doc::ShapeOrigin::Drawn;
    geometry::PolygonWithHoles part;
    part.outer.points = {{0.2, -0.2}, {0.6, -0.2}, {0.6, 0.2}, {0.2, 0.2}};
    square.paths = geometry::pathsFrom(geometry::Shape{{part}});
    scene.shapes.push_back(square);
    for (std::uint32_t id : {4u, 5u}) {
        doc::Keyframe k;
        k.id = id;
        k.name = id == 4 ? "tint" : "fade";
        k.kind = sim::KeyframeKind::Attribute;
        k.activation = 5;
        k.arrival = 30;
        if (id == 4)
            k.attributes.color = sim::Vec4(1.0, 0.3, 0.1, 1.0);
        else
            k.attributes.opacity = 0.2;
        scene.keyframes.push_back(k);
    }
    doc::Obstacle rock;
    rock.def.id = 6;
    rock.def.name = "rock";
    rock.def.kind = sim::ObstacleKind::Circle;
    rock.def.center = sim::Vec3(-0.1, 0.5, 0.0);
    rock.def.radius = 0.1;
    scene.obstacles.push_back(rock);
    doc::Source fill;
    fill.def.id = 7;
    fill.def.name = "fill";
    fill.def.shape = sim::SourceShape::Points;
    fill.def.count = 200;
    fill.def.size = 0.01;
    fill.fromShape = 3;
    scene.sources.push_back(fill);
    return scene;
}

/// A left-button drag in four moves, with `mods` held throughout.
inline void drag(QWidget* w, QPoint from, QPoint to, Qt::KeyboardModifiers mods = {})
{
    QTest::mousePress(w, Qt::LeftButton, mods, from);
    for (int i = 1; i <= 4; ++i) {
        const QPoint at = from + (to - from) * i / 4;
        QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(w->mapToGlobal(at)), Qt::NoButton,
                         Qt::LeftButton, mods);
        QApplication::sendEvent(w, &move);
    }
    QTest::mouseRelease(w, Qt::LeftButton, mods, to);
}

/// Canvas items carrying `tag` (what they draw: "source", "obstacle", ...).
inline int itemsTagged(ui::Canvas* canvas, const QString& tag)
{
    int n = 0;
    for (const QGraphicsItem* item : canvas->scene()->items())
        n += item->data(0).toString() == tag ? 1 : 0;
    return n;
}

} // namespace ks::testing
