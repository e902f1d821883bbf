#include "canvas_tools/node_tool.h"

#include "document/commands/item_commands.h"
#include "document/document_error.h"

#include <QApplication>
#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QObject>
#include <QPen>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks::ui {

namespace {

constexpr double kGrabRadiusPx = 6.0;

geometry::Point g(QPointF p)
{
    return {p.x(), p.y()};
}

QPointF q(const geometry::Point& p)
{
    return {p.x(), p.y()};
}

double distance(QPointF a, QPointF b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

/// Both handles present and pointing opposite ways from the node (within a degree).
bool isSmooth(const geometry::PathNode& n)
{
    if (!n.in || !n.out)
        return false;
    const geometry::Point a = *n.in - n.p;
    const geometry::Point b = *n.out - n.p;
    const double la = a.norm(), lb = b.norm();
    return la > 0.0 && lb > 0.0 && a.dot(b) / (la * lb) < -std::cos(std::numbers::pi / 180.0);
}

} // namespace

NodeTool::NodeTool(ToolHost& host) : CanvasTool(host), m_gesture(host.document()->undoStack()) {}

const doc::Shape* NodeTool::shape() const
{
    const auto id = host().selectedShapeId();
    const doc::Shape* s = id ? host().document()->scene().findShape(*id) : nullptr;
    return s && s->origin == doc::ShapeOrigin::Drawn ? s : nullptr;
}

QPointF NodeTool::toLocal(QPointF scenePos) const
{
    const doc::Shape* s = shape();
    return s ? host().placementTransform(s->id).inverted().map(scenePos) : scenePos;
}

std::optional<NodeTool::NodeRef> NodeTool::nodeAt(QPointF widgetPos) const
{
    const doc::Shape* s = shape();
    if (!s)
        return std::nullopt;
    const QTransform t = host().placementTransform(s->id);
    for (int pi = 0; pi < static_cast<int>(s->paths.paths.size()); ++pi) {
        const auto& nodes = s->paths.paths[pi].nodes;
        for (int ni = 0; ni < static_cast<int>(nodes.size()); ++ni) {
            if (distance(host().widgetAt(t.map(q(nodes[ni].p))), widgetPos) <= kGrabRadiusPx)
                return NodeRef{pi, ni};
        }
    }
    return std::nullopt;
}

std::optional<std::pair<NodeTool::NodeRef, NodeTool::Side>> NodeTool::handleAt(QPointF widgetPos) const
{
    const doc::Shape* s = shape();
    if (!s)
        return std::nullopt;
    const QTransform t = host().placementTransform(s->id);
    for (int pi = 0; pi < static_cast<int>(s->paths.paths.size()); ++pi) {
        const auto& nodes = s->paths.paths[pi].nodes;
        for (int ni = 0; ni < static_cast<int>(nodes.size()); ++ni) {
            const geometry::PathNode& n = nodes[ni];
            if (n.out && distance(host().widgetAt(t.map(q(*n.out))), widgetPos) <= kGrabRadiusPx)
                return std::pair{NodeRef{pi, ni}, Side::Out};
            if (n.in && distance(host().widgetAt(t.map(q(*n.in))), widgetPos) <= kGrabRadiusPx)
                return std::pair{NodeRef{pi, ni}, Side::In};
        }
    }
    return std::nullopt;
}

void NodeTool::replace(const doc::Shape& edited, const QString& text, bool gesture)
{
    try {
        auto* command = new doc::ReplaceItem(host().document(), edited, text, gesture ? m_gesture.id() : 0);
        if (gesture)
            m_gesture.push(command, text);
        else
            host().pushCommand(command);
    } catch (const doc::DocumentError& e) {
        host().reject(QString::fromStdString(e.what()));
    }
}

bool NodeTool::mousePress(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return false;
    m_gesture.end();
    const QPointF p = host().sceneAt(event->position());
    m_pressScene = p;
    m_pressPos = event->position().toPoint();
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    if (const auto h = handleAt(event->position())) {
        m_before = *shape();
        m_handleNode = h->first;
        m_handleSide = h->second;
        m_handleSmooth = isSmooth(m_before->paths.paths[h->first.first].nodes[h->first.second]);
        m_drag = Drag::Handle;
        return true;
    }
    if (const auto n = nodeAt(event->position())) {
        if (shift) {
            if (!m_nodes.erase(*n))
                m_nodes.insert(*n);
        } else if (!m_nodes.count(*n)) {
            m_nodes = {*n};
        }
        m_before = *shape();
        m_pressLocal = toLocal(p);
        m_drag = m_nodes.count(*n) ? Drag::Nodes : Drag::None;
        host().overlayChanged();
        return true;
    }
    const auto under = host().shapeUnder(p);
    if (under && under != host().selectedShapeId()) {
        m_nodes.clear();
        host().selectShapeId(under);
        return true;
    }
    m_drag = Drag::Band;
    m_bandAdds = shift;
    m_band = QRectF(p, p);
    return true;
}

bool NodeTool::mouseMove(QMouseEvent* event)
{
    if (m_drag == Drag::None || !(event->buttons() & Qt::LeftButton))
        return true;
    const QPointF p = host().sceneAt(event->position());
    if (m_drag == Drag::Band) {
        m_band = QRectF(m_pressScene, p).normalized();
        host().overlayChanged();
        return true;
    }
    if ((event->position().toPoint() - m_pressPos).manhattanLength() < QApplication::startDragDistance())
        return true;
    if (!m_before || !shape() || shape()->id != m_before->id)
        return true;
    doc::Shape edited = *m_before;
    const QPointF local = toLocal(p);
    if (m_drag == Drag::Nodes) {
        const geometry::Point delta = g(local) - g(m_pressLocal);
        for (const NodeRef& r : m_nodes) {
            if (r.first >= static_cast<int>(edited.paths.paths.size()) ||
                r.second >= static_cast<int>(edited.paths.paths[r.first].nodes.size()))
                continue;
            geometry::PathNode& n = edited.paths.paths[r.first].nodes[r.second];
            n.p += delta;
            if (n.in)
                *n.in += delta;
            if (n.out)
                *n.out += delta;
        }
        replace(edited, QObject::tr("Move nodes"), true);
    } else if (m_drag == Drag::Handle) {
        geometry::PathNode& n = edited.paths.paths[m_handleNode.first].nodes[m_handleNode.second];
        auto& moved = m_handleSide == Side::Out ? n.out : n.in;
        auto& other = m_handleSide == Side::Out ? n.in : n.out;
        moved = g(local);
        // A smooth node stays smooth: the other handle turns to stay in line, keeping its length.
        if (m_handleSmooth && !(event->modifiers() & Qt::AltModifier) && other) {
            const geometry::Point dir = *moved - n.p;
            if (dir.norm() > 0.0)
                other = n.p - dir.normalized() * (*other - n.p).norm();
        }
        replace(edited, QObject::tr("Move handle"), true);
    }
    return true;
}

bool NodeTool::mouseRelease(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return false;
    if (m_drag == Drag::Band) {
        if (const doc::Shape* s = shape()) {
            const QTransform t = host().placementTransform(s->id);
            if (!m_bandAdds)
                m_nodes.clear();
            for (int pi = 0; pi < static_cast<int>(s->paths.paths.size()); ++pi) {
                const auto& nodes = s->paths.paths[pi].nodes;
                for (int ni = 0; ni < static_cast<int>(nodes.size()); ++ni) {
                    if (m_band.contains(t.map(q(nodes[ni].p))))
                        m_nodes.insert({pi, ni});
                }
            }
        }
        m_band = {};
    }
    m_drag = Drag::None;
    m_before.reset();
    m_gesture.end();
    host().overlayChanged();
    return true;
}

bool NodeTool::mouseDoubleClick(QMouseEvent* event)
{
    const doc::Shape* s = shape();
    if (event->button() != Qt::LeftButton || !s)
        return false;
    const QPointF local = toLocal(host().sceneAt(event->position()));
    const double scale = std::max(1e-12, std::abs(s->placement.scale));
    double best = kGrabRadiusPx * host().unitsPerPixel() / scale;
    int bestPath = -1;
    geometry::SegmentHit hit;
    for (int pi = 0; pi < static_cast<int>(s->paths.paths.size()); ++pi) {
        const geometry::SegmentHit h = geometry::nearestOnPath(s->paths.paths[pi], g(local));
        if (h.segment >= 0 && h.distance <= best) {
            best = h.distance;
            bestPath = pi;
            hit = h;
        }
    }
    if (bestPath < 0)
        return true;
    doc::Shape edited = *s;
    const int node = geometry::splitSegment(edited.paths.paths[bestPath], hit.segment, hit.t);
    m_nodes = {NodeRef{bestPath, node}};
    replace(edited, QObject::tr("Insert node"), false);
    host().overlayChanged();
    return true;
}

void NodeTool::removeSelected()
{
    const doc::Shape* s = shape();
    if (!s || m_nodes.empty())
        return;
    doc::Shape edited = *s;
    for (auto it = m_nodes.rbegin(); it != m_nodes.rend(); ++it) {
        if (it->first < static_cast<int>(edited.paths.paths.size())) {
            auto& nodes = edited.paths.paths[it->first].nodes;
            if (it->second < static_cast<int>(nodes.size()))
                nodes.erase(nodes.begin() + it->second);
        }
    }
    std::erase_if(edited.paths.paths, [](const geometry::BezierPath& p) { return p.nodes.size() < 2; });
    if (edited.paths.paths.empty()) {
        host().reject(QObject::tr("That would leave no path; delete the shape instead (Select, Delete)."));
        return;
    }
    m_nodes.clear();
    replace(edited, QObject::tr("Delete nodes"), false);
}

void NodeTool::setSmooth(bool smooth)
{
    const doc::Shape* s = shape();
    if (!s || m_nodes.empty())
        return;
    doc::Shape edited = *s;
    for (const NodeRef& r : m_nodes) {
        if (r.first >= static_cast<int>(edited.paths.paths.size()))
            continue;
        geometry::BezierPath& path = edited.paths.paths[r.first];
        const int count = static_cast<int>(path.nodes.size());
        if (r.second >= count)
            continue;
        geometry::PathNode& n = path.nodes[r.second];
        if (!smooth) {
            n.in.reset();
            n.out.reset();
            continue;
        }
        // Handles along the line through the neighbours, a third of the way to each.
        const bool hasPrev = path.closed || r.second > 0;
        const bool hasNext = path.closed || r.second + 1 < count;
        const geometry::Point prev = hasPrev ? path.nodes[(r.second + count - 1) % count].p : n.p;
        const geometry::Point next = hasNext ? path.nodes[(r.second + 1) % count].p : n.p;
        geometry::Point dir = next - prev;
        if (n.in && n.out && (*n.out - *n.in).norm() > 0.0)
            dir = *n.out - *n.in; // already curved: only line the handles up
        if (!(dir.norm() > 0.0))
            continue;
        dir.normalize();
        const double before = n.in ? (*n.in - n.p).norm() : (n.p - prev).norm() / 3.0;
        const double after = n.out ? (*n.out - n.p).norm() : (next - n.p).norm() / 3.0;
        if (hasPrev)
            n.in = n.p - dir * before;
        if (hasNext)
            n.out = n.p + dir * after;
    }
    replace(edited, smooth ? QObject::tr("Make nodes smooth") : QObject::tr("Make nodes corners"), false);
}

void NodeTool::breakOrJoin(bool join)
{
    const doc::Shape* s = shape();
    if (!s || m_nodes.empty())
        return;
    doc::Shape edited = *s;
    std::set<int> paths;
    for (const NodeRef& r : m_nodes)
        paths.insert(r.first);
    bool changed = false;
    std::set<NodeRef> selected;
    for (int pi : paths) {
        if (pi >= static_cast<int>(edited.paths.paths.size()))
            continue;
        geometry::BezierPath& path = edited.paths.paths[pi];
        auto& nodes = path.nodes;
        if (join) {
            // Close: the last node back to the first; ends on one point become one node.
            if (path.closed || nodes.size() < 2)
                continue;
            if (nodes.size() > 2 && nodes.back().p == nodes.front().p) {
                nodes.front().in = nodes.back().in;
                nodes.pop_back();
            }
            path.closed = true;
            changed = true;
            continue;
        }
        // Open a closed path at its first selected node: the node splits in two ends on the same
        // point (the arriving handle on the last, the leaving one on the first), the curve unchanged.
        if (!path.closed)
            continue;
        const auto first = std::find_if(m_nodes.begin(), m_nodes.end(), [pi](const NodeRef& r) { return r.first == pi; });
        const auto at = static_cast<std::ptrdiff_t>(first->second);
        if (at >= static_cast<std::ptrdiff_t>(nodes.size()))
            continue;
        std::rotate(nodes.begin(), nodes.begin() + at, nodes.end());
        geometry::PathNode end = nodes.front();
        end.out.reset();
        nodes.front().in.reset();
        nodes.push_back(end);
        path.closed = false;
        changed = true;
        selected.insert({pi, 0});
        selected.insert({pi, static_cast<int>(nodes.size()) - 1});
    }
    if (!changed) {
        host().say(join ? QObject::tr("Join: the selected nodes' paths are closed already")
                        : QObject::tr("Break: select a node of a closed path to open it there"));
        return;
    }
    if (!join)
        m_nodes = selected;
    replace(edited, join ? QObject::tr("Close path") : QObject::tr("Open path"), false);
}

bool NodeTool::wantsKey(const QKeyEvent* event) const
{
    switch (event->key()) {
    case Qt::Key_B:
    case Qt::Key_J:
        return !m_nodes.empty() && event->modifiers() == Qt::ShiftModifier;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
    case Qt::Key_S:
    case Qt::Key_C:
        return !m_nodes.empty() && event->modifiers() == Qt::NoModifier;
    case Qt::Key_Escape:
        return !m_nodes.empty();
    default:
        return false;
    }
}

bool NodeTool::keyPress(QKeyEvent* event)
{
    if (!wantsKey(event))
        return false;
    switch (event->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        removeSelected();
        return true;
    case Qt::Key_S:
        setSmooth(true);
        return true;
    case Qt::Key_C:
        setSmooth(false);
        return true;
    case Qt::Key_Escape:
        m_nodes.clear();
        host().overlayChanged();
        return true;
    case Qt::Key_B:
    case Qt::Key_J:
        breakOrJoin(event->key() == Qt::Key_J);
        return true;
    default:
        return false;
    }
}

void NodeTool::cancel()
{
    m_gesture.end();
    m_drag = Drag::None;
    m_before.reset();
    m_band = {};
}

void NodeTool::drawOverlay(QGraphicsScene* scene)
{
    const QPalette pal = host().toolPalette();
    QPen thin(pal.highlight().color(), 0);
    if (!m_band.isNull()) {
        QPen band(pal.highlight().color(), 0, Qt::DashLine);
        scene->addRect(m_band, band)->setZValue(22);
    }
    const doc::Shape* s = shape();
    if (!s) {
        m_nodes.clear();
        return;
    }
    std::erase_if(m_nodes, [&](const NodeRef& r) {
        return r.first >= static_cast<int>(s->paths.paths.size()) ||
               r.second >= static_cast<int>(s->paths.paths[r.first].nodes.size());
    });
    const QTransform t = host().placementTransform(s->id);
    QPainterPath lines;
    for (int pi = 0; pi < static_cast<int>(s->paths.paths.size()); ++pi) {
        const auto& nodes = s->paths.paths[pi].nodes;
        for (int ni = 0; ni < static_cast<int>(nodes.size()); ++ni) {
            const geometry::PathNode& n = nodes[ni];
            const QPointF at = t.map(q(n.p));
            for (const auto& h : {n.in, n.out}) {
                if (!h)
                    continue;
                const QPointF hp = t.map(q(*h));
                lines.moveTo(at);
                lines.lineTo(hp);
                auto* dot = scene->addEllipse(QRectF(-3.5, -3.5, 7, 7), thin, pal.base());
                dot->setFlag(QGraphicsItem::ItemIgnoresTransformations);
                dot->setPos(hp);
                dot->setZValue(21);
            }
            const bool selected = m_nodes.count({pi, ni}) > 0;
            auto* box = scene->addRect(QRectF(-4, -4, 8, 8), thin, selected ? pal.highlight() : pal.base());
            if (isSmooth(n))
                box->setRotation(45.0); // a diamond for a smooth node
            box->setFlag(QGraphicsItem::ItemIgnoresTransformations);
            box->setPos(at);
            box->setZValue(22);
        }
    }
    scene->addPath(lines, thin)->setZValue(20);
}

} // namespace ks::ui
