#include "canvas_tools/freehand_tool.h"

#include "canvas_tools/bezier_painter.h"
#include "document/commands/item_commands.h"
#include "geometry/stroke_fit.h"
#include "item_ref.h"

#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QObject>
#include <QPainterPathStroker>
#include <QPen>

#include <cmath>

namespace ks::ui {

namespace {

constexpr double kMinStepPx = 1.5;     // pointer moves shorter than this add no point
constexpr double kCloseRadiusPx = 12.0; // a stroke ending this near its start is closed
constexpr double kResamplePx = 3.0;     // the stroke is resampled at this step before smoothing

geometry::Point g(QPointF p)
{
    return {p.x(), p.y()};
}

double distance(QPointF a, QPointF b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

} // namespace

bool FreehandTool::mousePress(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return false;
    m_stroke.clear();
    m_stroke.push_back(host().snapped(host().sceneAt(event->position())));
    m_lastWidget = event->position();
    m_drawing = true;
    host().overlayChanged();
    return true;
}

bool FreehandTool::mouseMove(QMouseEvent* event)
{
    if (!m_drawing || !(event->buttons() & Qt::LeftButton))
        return true;
    if (distance(event->position(), m_lastWidget) < kMinStepPx)
        return true;
    m_lastWidget = event->position();
    m_stroke.push_back(host().sceneAt(event->position()));
    host().overlayChanged();
    return true;
}

bool FreehandTool::mouseRelease(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || !m_drawing)
        return false;
    if (distance(event->position(), m_lastWidget) >= kMinStepPx || m_stroke.size() == 1)
        m_stroke.push_back(host().sceneAt(event->position()));
    m_stroke.back() = host().snapped(m_stroke.back());
    finish(event->modifiers() & Qt::ShiftModifier);
    return true;
}

bool FreehandTool::mouseDoubleClick(QMouseEvent* event)
{
    return event->button() == Qt::LeftButton; // a double-click is two tiny strokes, both dropped
}

bool FreehandTool::wantsKey(const QKeyEvent* event) const
{
    return event->key() == Qt::Key_Escape && m_drawing;
}

bool FreehandTool::keyPress(QKeyEvent* event)
{
    if (event->key() != Qt::Key_Escape || !m_drawing)
        return false; // Escape with no stroke: the canvas goes back to Select
    cancel();
    host().say(QObject::tr("Stroke dropped (Escape again: Select)."));
    return true;
}

void FreehandTool::finish(bool forceClosed)
{
    std::vector<QPointF> stroke = std::exchange(m_stroke, {});
    m_drawing = false;
    host().overlayChanged();
    const double upp = host().unitsPerPixel();
    double length = 0.0;
    for (std::size_t i = 1; i < stroke.size(); ++i)
        length += distance(stroke[i - 1], stroke[i]);
    if (stroke.size() < 2 || length < 3.0 * upp)
        return; // a click: nothing drawn
    // Closed when it comes back near its start, unless it never went anywhere.
    const double closeRadius = kCloseRadiusPx * upp;
    const bool closed =
        forceClosed || (distance(stroke.front(), stroke.back()) <= closeRadius && length > 4.0 * closeRadius);
    std::vector<geometry::Point> points;
    points.reserve(stroke.size());
    for (const QPointF& p : stroke)
        points.push_back(g(p));
    if (closed && points.size() > 2 && distance(stroke.front(), stroke.back()) <= closeRadius)
        points.pop_back(); // the end is the start
    points = geometry::resampleStroke(points, kResamplePx * upp, closed);
    points = geometry::smoothStroke(points, m_options.smoothing, closed);
    points.front() = g(stroke.front()); // where it started (snapped) stays put; smoothing keeps an open end
    geometry::BezierPath centre = geometry::fitStroke(points, m_options.tolerancePx * upp, closed);

    doc::Document* d = host().document();
    doc::Shape shape;
    shape.id = d->scene().nextId();
    shape.origin = doc::ShapeOrigin::Drawn;
    if (closed) {
        if (centre.nodes.size() < 2) {
            host().reject(QObject::tr("The stroke encloses nothing."));
            return;
        }
        shape.name = numberedName(d->scene(), doc::ItemKind::Shape, QObject::tr("freehand")).toStdString();
        shape.paths.paths.push_back(std::move(centre));
    } else {
        if (!(m_options.width > 0.0)) {
            host().reject(QObject::tr("A freehand stroke needs a width above 0."));
            return;
        }
        shape.name = numberedName(d->scene(), doc::ItemKind::Shape, QObject::tr("stroke")).toStdString();
        shape.paths = strokeOutline(centre, m_options.width);
        if (shape.paths.paths.empty()) {
            host().reject(QObject::tr("The stroke has no outline."));
            return;
        }
    }
    if (host().pushCommand(new doc::AddShape(d, shape)))
        host().selectShapeId(shape.id);
}

geometry::BezierShape FreehandTool::strokeOutline(const geometry::BezierPath& centre, double width)
{
    QPainterPath line;
    appendBezier(line, centre);
    QPainterPathStroker stroker;
    stroker.setWidth(width);
    stroker.setCapStyle(Qt::RoundCap);
    stroker.setJoinStyle(Qt::RoundJoin);
    // Qt flattens the offset curves to this fraction of the width; the result is still cubics.
    stroker.setCurveThreshold(width * 1e-3);
    QPainterPath outline = stroker.createStroke(line);
    outline.setFillRule(Qt::WindingFill); // a stroke is filled nonzero, as QPainter fills it
    return fromPainterPath(outline);
}

geometry::BezierShape FreehandTool::fromPainterPath(const QPainterPath& path)
{
    geometry::BezierShape shape;
    shape.rule = path.fillRule() == Qt::WindingFill ? geometry::FillRule::NonZero : geometry::FillRule::EvenOdd;
    geometry::BezierPath current;
    const auto flush = [&] {
        if (current.nodes.size() >= 2 && current.nodes.back().p == current.nodes.front().p) {
            current.nodes.front().in = current.nodes.back().in;
            current.nodes.pop_back();
        }
        if (current.nodes.size() >= 2)
            shape.paths.push_back(std::move(current));
        current = {};
    };
    const int n = path.elementCount();
    for (int i = 0; i < n; ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        const geometry::Point p(e.x, e.y);
        switch (e.type) {
        case QPainterPath::MoveToElement:
            flush();
            current.nodes.push_back(geometry::PathNode{p, {}, {}});
            break;
        case QPainterPath::LineToElement:
            if (current.nodes.empty() || current.nodes.back().p != p)
                current.nodes.push_back(geometry::PathNode{p, {}, {}});
            break;
        case QPainterPath::CurveToElement: {
            if (i + 2 >= n || current.nodes.empty())
                break;
            const QPainterPath::Element c2 = path.elementAt(i + 1), end = path.elementAt(i + 2);
            current.nodes.back().out = p;
            current.nodes.push_back(geometry::PathNode{{end.x, end.y}, geometry::Point(c2.x, c2.y), {}});
            i += 2;
            break;
        }
        case QPainterPath::CurveToDataElement:
            break; // consumed with its CurveToElement
        }
    }
    flush();
    for (geometry::BezierPath& bp : shape.paths)
        bp.closed = true;
    return shape;
}

void FreehandTool::cancel()
{
    m_stroke.clear();
    m_drawing = false;
    host().overlayChanged();
}

void FreehandTool::drawOverlay(QGraphicsScene* scene)
{
    if (m_stroke.size() < 2)
        return;
    QPainterPath line(m_stroke.front());
    for (std::size_t i = 1; i < m_stroke.size(); ++i)
        line.lineTo(m_stroke[i]);
    // The stroke at its width (what an open stroke becomes), and the pointer's track on it.
    QColor wide = host().toolPalette().highlight().color();
    wide.setAlpha(70);
    QPen body(wide, m_options.width);
    body.setCapStyle(Qt::RoundCap);
    body.setJoinStyle(Qt::RoundJoin);
    scene->addPath(line, body)->setZValue(19);
    QPen pen(host().toolPalette().highlight().color(), 1.5);
    pen.setCosmetic(true);
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    scene->addPath(line, pen)->setZValue(20);
}

} // namespace ks::ui
