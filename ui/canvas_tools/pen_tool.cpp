#include "canvas_tools/pen_tool.h"

#include "canvas_tools/bezier_painter.h"
#include "document/commands/item_commands.h"
#include "item_ref.h"

#include <QApplication>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QObject>
#include <QPen>

#include <cmath>
#include <numbers>

namespace ks::ui {

namespace {

constexpr double kCloseRadiusPx = 8.0; // a press this near the first node closes the path

geometry::Point g(QPointF p)
{
    return {p.x(), p.y()};
}

QPointF q(const geometry::Point& p)
{
    return {p.x(), p.y()};
}

} // namespace

QPointF PenTool::constrained(QPointF from, QPointF p)
{
    const QPointF d = p - from;
    const double len = std::hypot(d.x(), d.y());
    if (len == 0.0)
        return p;
    const double step = std::numbers::pi / 4.0;
    const double a = std::round(std::atan2(d.y(), d.x()) / step) * step;
    return from + QPointF(len * std::cos(a), len * std::sin(a));
}

bool PenTool::mousePress(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return false;
    QPointF p = host().snapped(host().sceneAt(event->position()));
    m_pressPos = event->position().toPoint();
    m_dragged = false;
    if (m_path.nodes.size() >= 2) {
        const QPointF first = host().widgetAt(q(m_path.nodes.front().p));
        if (std::hypot(first.x() - event->position().x(), first.y() - event->position().y()) <= kCloseRadiusPx) {
            m_drag = Drag::Closing;
            return true;
        }
    }
    if (!m_path.nodes.empty() && (event->modifiers() & Qt::ShiftModifier))
        p = constrained(q(m_path.nodes.back().p), p);
    m_path.nodes.push_back(geometry::PathNode{g(p), {}, {}});
    m_drag = Drag::NewNode;
    host().overlayChanged();
    return true;
}

bool PenTool::mouseMove(QMouseEvent* event)
{
    m_cursor = host().sceneAt(event->position());
    m_hasCursor = true;
    if (m_drag != Drag::None && (event->buttons() & Qt::LeftButton)) {
        if (!m_dragged && (event->position().toPoint() - m_pressPos).manhattanLength() < QApplication::startDragDistance())
            return true; // still a click
        m_dragged = true;
        geometry::PathNode& node = m_drag == Drag::Closing ? m_path.nodes.front() : m_path.nodes.back();
        QPointF handle = m_cursor;
        if (event->modifiers() & Qt::ShiftModifier)
            handle = constrained(q(node.p), handle);
        const geometry::Point h = g(handle);
        const geometry::Point mirror = 2.0 * node.p - h;
        const bool alt = event->modifiers() & Qt::AltModifier;
        if (m_drag == Drag::NewNode) {
            // The out handle follows the pointer; the in handle mirrors it unless Alt breaks them.
            node.out = h;
            if (!alt)
                node.in = mirror;
        } else {
            // Closing: the drag points the way the path goes on through the first node.
            node.in = mirror;
            if (!alt)
                node.out = h;
        }
    }
    host().overlayChanged();
    return true;
}

bool PenTool::mouseRelease(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return false;
    const Drag drag = std::exchange(m_drag, Drag::None);
    if (drag == Drag::Closing)
        finish(true);
    host().overlayChanged();
    return true;
}

bool PenTool::mouseDoubleClick(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return false;
    // The first click of the double-click placed a node here; the second one finishes.
    finish(false);
    return true;
}

bool PenTool::wantsKey(const QKeyEvent* event) const
{
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
    case Qt::Key_Backspace:
    case Qt::Key_Delete:
        return !m_path.nodes.empty();
    case Qt::Key_Escape:
        return true;
    default:
        return false;
    }
}

bool PenTool::keyPress(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        finish(false);
        return true;
    case Qt::Key_Backspace:
    case Qt::Key_Delete:
        if (m_path.nodes.empty())
            return false;
        m_path.nodes.pop_back();
        host().overlayChanged();
        return true;
    case Qt::Key_Escape:
        if (m_path.nodes.empty())
            return false; // the canvas goes back to Select
        cancel();
        host().say(QObject::tr("Path dropped (Escape again: Select)."));
        return true;
    default:
        return false;
    }
}

void PenTool::finish(bool closed)
{
    geometry::BezierPath path = std::exchange(m_path, {});
    m_drag = Drag::None;
    host().overlayChanged();
    if (path.nodes.size() < 2 || (closed && path.nodes.size() < 2)) {
        if (!path.nodes.empty())
            host().reject(QObject::tr("A path needs at least two nodes."));
        return;
    }
    path.closed = closed;
    doc::Document* d = host().document();
    doc::Shape shape;
    shape.id = d->scene().nextId();
    shape.name = numberedName(d->scene(), doc::ItemKind::Shape, QObject::tr("path")).toStdString();
    shape.origin = doc::ShapeOrigin::Drawn;
    shape.paths.paths.push_back(std::move(path));
    if (host().pushCommand(new doc::AddShape(d, shape)))
        host().selectShapeId(shape.id);
}

void PenTool::cancel()
{
    m_path = {};
    m_drag = Drag::None;
    host().overlayChanged();
}

void PenTool::drawOverlay(QGraphicsScene* scene)
{
    if (m_path.nodes.empty())
        return;
    const QPalette pal = host().toolPalette();
    QPainterPath curve;
    appendBezier(curve, m_path);
    // The segment the next click would make, from the last node to the pointer.
    if (m_hasCursor && m_drag == Drag::None) {
        const geometry::PathNode& last = m_path.nodes.back();
        if (last.out)
            curve.cubicTo(q(*last.out), m_cursor, m_cursor);
        else
            curve.lineTo(m_cursor);
    }
    QPen pen(pal.highlight().color(), 1.5);
    pen.setCosmetic(true);
    scene->addPath(curve, pen)->setZValue(20);
    QPen thin(pal.highlight().color(), 0);
    QPainterPath handles;
    for (const geometry::PathNode& n : m_path.nodes) {
        for (const auto& h : {n.in, n.out}) {
            if (h) {
                handles.moveTo(q(n.p));
                handles.lineTo(q(*h));
            }
        }
    }
    scene->addPath(handles, thin)->setZValue(20);
    for (std::size_t i = 0; i < m_path.nodes.size(); ++i) {
        auto* dot = scene->addRect(QRectF(-4, -4, 8, 8), thin, i == 0 ? pal.highlight() : pal.base());
        dot->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        dot->setPos(q(m_path.nodes[i].p));
        dot->setZValue(21);
    }
}

} // namespace ks::ui
