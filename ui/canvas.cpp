#include "canvas.h"

#include "document/commands/item_commands.h"
#include "document/commands/set_value_command.h"
#include "document/commands/shape_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/scene_builder.h"
#include "document/scene_writer.h"

#include <QFileInfo>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QJsonArray>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks::ui {

namespace {

constexpr double kCloseRadiusPx = 8.0; // clicking this near the first vertex closes a polygon
constexpr double kGrabRadiusPx = 6.0;  // vertex handles
constexpr int kEllipseSegments = 48;

QPainterPath pathOf(const geometry::Shape& shape)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    const auto addRing = [&](const geometry::Ring& ring) {
        if (ring.points.size() < 2)
            return;
        QPolygonF poly;
        for (const auto& p : ring.points)
            poly << QPointF(p.x(), p.y());
        poly << poly.first();
        path.addPolygon(poly);
    };
    for (const auto& part : shape.parts) {
        addRing(part.outer);
        for (const auto& hole : part.holes)
            addRing(hole);
    }
    return path;
}

geometry::Ring ringOf(const std::vector<QPointF>& points, bool counterClockwise)
{
    geometry::Ring ring;
    for (const QPointF& p : points)
        ring.points.emplace_back(p.x(), p.y());
    if ((geometry::signedArea(ring) > 0.0) != counterClockwise)
        std::reverse(ring.points.begin(), ring.points.end());
    return ring;
}

double distanceToSegment(QPointF p, QPointF a, QPointF b, double* along = nullptr)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    double t = len2 > 0.0 ? QPointF::dotProduct(p - a, ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    if (along)
        *along = t;
    const QPointF q = a + t * ab;
    return std::hypot(p.x() - q.x(), p.y() - q.y());
}

} // namespace

Canvas::Canvas(doc::Document* document, QWidget* parent)
    : QGraphicsView(parent), m_document(document), m_scene(new QGraphicsScene(this))
{
    setScene(m_scene);
    setRenderHint(QPainter::Antialiasing);
    setMouseTracking(true);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    setFocusPolicy(Qt::StrongFocus);
    m_scene->setSceneRect(-1e4, -1e4, 2e4, 2e4);
    connect(m_document, &doc::Document::changed, this, &Canvas::onChanged);
    rebuild();
    fitFrame();
}

void Canvas::setTool(Tool tool)
{
    cancelDraft();
    m_tool = tool;
    setCursor(tool == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
}

void Canvas::setTextOptions(const QString& text, const QString& family, double size)
{
    m_text = text;
    m_family = family;
    m_textSize = size;
}

void Canvas::setAssetDir(const QDir& dir)
{
    m_assetDir = dir;
    rebuild();
}

void Canvas::selectShape(std::optional<std::uint32_t> id)
{
    if (id == m_selected)
        return;
    m_selected = id;
    rebuild();
    emit shapeSelected(id);
}

void Canvas::setDestinations(const std::vector<QPointF>& from, const std::vector<QPointF>& to)
{
    m_destFrom = from;
    m_destTo = to;
    if (m_showDestinations)
        rebuild();
}

void Canvas::setDestinationsVisible(bool visible)
{
    m_showDestinations = visible;
    rebuild();
}

QPointF Canvas::toScene(QPoint widgetPos) const
{
    return mapToScene(widgetPos);
}

QPoint Canvas::toWidget(QPointF scenePoint) const
{
    return mapFromScene(scenePoint);
}

double Canvas::pixelsToUnits(double pixels) const
{
    const double scale = std::abs(transform().m11());
    return scale > 0.0 ? pixels / scale : pixels;
}

void Canvas::fitFrame()
{
    const doc::Settings& s = m_document->scene().settings;
    const double h = s.viewHeight;
    const double w = h * s.width / std::max(1, s.height);
    const QRectF frame(s.viewCenterX - w / 2, s.viewCenterY - h / 2, w, h);
    const double scale = std::min(viewport()->width() / (w * 1.1), viewport()->height() / (h * 1.1));
    if (!(scale > 0.0) || !std::isfinite(scale))
        return;
    setTransform(QTransform::fromScale(scale, -scale)); // y up
    centerOn(frame.center());
}

std::optional<std::uint32_t> Canvas::importFile(doc::ShapeOrigin origin, const QString& path)
{
    const doc::Settings& s = m_document->scene().settings;
    const double h = s.viewHeight * 0.8;
    const double w = h * s.width / std::max(1, s.height);
    doc::Shape shape;
    shape.id = m_document->scene().nextId();
    shape.name = QFileInfo(path).completeBaseName().toStdString();
    shape.origin = origin;
    shape.asset.file = QFileInfo(path).absoluteFilePath();
    geometry::Bounds fit;
    fit.min = {s.viewCenterX - w / 2, s.viewCenterY - h / 2};
    fit.max = {s.viewCenterX + w / 2, s.viewCenterY + h / 2};
    fit.empty = false;
    shape.placement.fit = fit;
    // Check with the importer first, so a file it refuses never becomes an undo step.
    doc::Scene probe = m_document->scene();
    probe.shapes.push_back(shape);
    try {
        doc::resolveShape(probe, probe.shapes.size() - 1, m_assetDir);
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
        return std::nullopt;
    }
    push(new doc::AddShape(m_document, shape));
    selectShape(shape.id);
    return shape.id;
}

void Canvas::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    fitFrame();
}

void Canvas::onChanged(const doc::ChangeEvent& event)
{
    if (event.action == doc::ChangeAction::Reset) {
        m_selected.reset();
        cancelDraft();
        rebuild();
        fitFrame();
        emit shapeSelected(m_selected);
        return;
    }
    if (event.kind == doc::ItemKind::Shape && event.action == doc::ChangeAction::Removed &&
        m_selected == event.id) {
        m_selected.reset();
        emit shapeSelected(m_selected);
    }
    rebuild();
}

void Canvas::rebuild()
{
    m_draftItem = nullptr;
    m_scene->clear();
    m_paths.clear();
    const doc::Scene& scene = m_document->scene();
    const QPalette& pal = palette();

    const doc::Settings& s = scene.settings;
    const double h = s.viewHeight;
    const double w = h * s.width / std::max(1, s.height);
    QPen framePen(pal.mid().color(), 0);
    framePen.setStyle(Qt::DashLine);
    m_scene->addRect(QRectF(s.viewCenterX - w / 2, s.viewCenterY - h / 2, w, h), framePen);

    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const doc::Shape& shape = scene.shapes[i];
        QPainterPath path;
        try {
            path = pathOf(doc::resolveShape(scene, i, m_assetDir).shape);
        } catch (const doc::DocumentError& e) {
            // Drawn shapes still show their raw outline so a bad polygon can be fixed by hand.
            if (shape.origin == doc::ShapeOrigin::Drawn)
                path = placementOf(shape.id).map(pathOf(shape.polygons));
        }
        m_paths.insert(shape.id, path);
        const bool selected = m_selected == shape.id;
        QColor fill = selected ? pal.highlight().color() : QColor(120, 160, 220);
        fill.setAlpha(selected ? 110 : 70);
        QPen pen(selected ? pal.highlight().color() : QColor(90, 130, 200), selected ? 2.0 : 1.0);
        pen.setCosmetic(true);
        auto* item = m_scene->addPath(path, pen, fill);
        item->setToolTip(QString::fromStdString(shape.name));
    }

    // Vertex handles of the selected drawn shape.
    if (m_selected) {
        const doc::Shape* shape = scene.findShape(*m_selected);
        if (shape && shape->origin == doc::ShapeOrigin::Drawn) {
            const QTransform t = placementOf(shape->id);
            QPen pen(pal.highlight().color(), 0);
            for (const auto& part : shape->polygons.parts) {
                std::vector<const geometry::Ring*> rings{&part.outer};
                for (const auto& hole : part.holes)
                    rings.push_back(&hole);
                for (const geometry::Ring* ring : rings) {
                    for (const auto& p : ring->points) {
                        const QPointF at = t.map(QPointF(p.x(), p.y()));
                        auto* handle = m_scene->addRect(QRectF(-4, -4, 8, 8), pen, pal.base());
                        handle->setFlag(QGraphicsItem::ItemIgnoresTransformations);
                        handle->setPos(at);
                        handle->setZValue(10);
                    }
                }
            }
        }
    }

    if (m_showDestinations && !m_destTo.empty()) {
        QPainterPath lines;
        const std::size_t n = std::min(m_destFrom.size(), m_destTo.size());
        for (std::size_t i = 0; i < n; ++i) {
            lines.moveTo(m_destFrom[i]);
            lines.lineTo(m_destTo[i]);
        }
        QPen linePen(QColor(230, 150, 60, 90), 0);
        m_scene->addPath(lines, linePen)->setZValue(5);
        QPainterPath dots;
        const double r = pixelsToUnits(1.2);
        for (const QPointF& p : m_destTo)
            dots.addEllipse(p, r, r);
        m_scene->addPath(dots, Qt::NoPen, QColor(240, 90, 60))->setZValue(6);
    }
    if (!m_draft.empty())
        updateDraft(m_lastDrag);
}

QTransform Canvas::placementOf(std::uint32_t shapeId) const
{
    QTransform t;
    const doc::Shape* shape = m_document->scene().findShape(shapeId);
    if (!shape)
        return t;
    const doc::Placement& p = shape->placement;
    t.translate(p.offsetX, p.offsetY);
    t.rotate(p.rotationDegrees);
    t.scale(p.scale, p.scale);
    return t;
}

std::optional<std::uint32_t> Canvas::shapeAt(QPointF scenePos) const
{
    // Topmost first: the last shape in the document is drawn last.
    const auto& shapes = m_document->scene().shapes;
    for (auto it = shapes.rbegin(); it != shapes.rend(); ++it) {
        const auto path = m_paths.constFind(it->id);
        if (path != m_paths.constEnd() && path->contains(scenePos))
            return it->id;
    }
    return std::nullopt;
}

std::optional<Canvas::VertexRef> Canvas::vertexAt(QPointF scenePos) const
{
    if (!m_selected)
        return std::nullopt;
    const doc::Shape* shape = m_document->scene().findShape(*m_selected);
    if (!shape || shape->origin != doc::ShapeOrigin::Drawn)
        return std::nullopt;
    const QTransform t = placementOf(shape->id);
    const double grab = pixelsToUnits(kGrabRadiusPx);
    for (int pi = 0; pi < static_cast<int>(shape->polygons.parts.size()); ++pi) {
        const auto& part = shape->polygons.parts[pi];
        for (int ri = 0; ri <= static_cast<int>(part.holes.size()); ++ri) {
            const geometry::Ring& ring = ri == 0 ? part.outer : part.holes[ri - 1];
            for (int vi = 0; vi < static_cast<int>(ring.points.size()); ++vi) {
                const QPointF at = t.map(QPointF(ring.points[vi].x(), ring.points[vi].y()));
                if (std::hypot(at.x() - scenePos.x(), at.y() - scenePos.y()) <= grab)
                    return VertexRef{pi, ri, vi};
            }
        }
    }
    return std::nullopt;
}

bool Canvas::push(QUndoCommand* command)
{
    m_document->undoStack()->push(command);
    return true;
}

void Canvas::addDrawnShape(const std::vector<QPointF>& points, const QString& name)
{
    if (points.size() < 3)
        return;
    doc::Shape shape;
    shape.id = m_document->scene().nextId();
    shape.name = name.toStdString();
    shape.origin = doc::ShapeOrigin::Drawn;
    geometry::PolygonWithHoles part;
    part.outer = ringOf(points, true);
    shape.polygons.parts.push_back(part);
    if (geometry::area(shape.polygons) <= 0.0) {
        emit editRejected(tr("The shape has no area."));
        return;
    }
    push(new doc::AddShape(m_document, shape));
    selectShape(shape.id);
}

void Canvas::finishPolygon(bool asHole)
{
    std::vector<QPointF> points = m_draft;
    cancelDraft();
    if (points.size() < 3)
        return;
    if (asHole && m_selected) {
        const doc::Shape* shape = m_document->scene().findShape(*m_selected);
        if (shape && shape->origin == doc::ShapeOrigin::Drawn) {
            const QTransform inverse = placementOf(shape->id).inverted();
            for (QPointF& p : points)
                p = inverse.map(p);
            doc::Shape edited = *shape;
            for (auto& part : edited.polygons.parts) {
                QPolygonF outer;
                for (const auto& q : part.outer.points)
                    outer << QPointF(q.x(), q.y());
                if (outer.containsPoint(points.front(), Qt::OddEvenFill)) {
                    part.holes.push_back(ringOf(points, false));
                    try {
                        push(new doc::SetValue(
                            m_document, doc::ItemKind::Shape, edited.id, QStringLiteral("polygons"),
                            doc::SceneWriter::shapeJson(edited).value(QStringLiteral("polygons"))));
                    } catch (const doc::DocumentError& e) {
                        emit editRejected(QString::fromStdString(e.what()));
                    }
                    return;
                }
            }
            emit editRejected(tr("A hole must start inside the selected shape."));
            return;
        }
    }
    addDrawnShape(points, tr("polygon"));
}

void Canvas::cancelDraft()
{
    m_draft.clear();
    m_dragStart.reset();
    if (m_draftItem) {
        m_scene->removeItem(m_draftItem);
        delete m_draftItem;
        m_draftItem = nullptr;
    }
}

void Canvas::updateDraft(QPointF cursor)
{
    QPainterPath path;
    if (m_tool == Tool::Polygon && !m_draft.empty()) {
        path.moveTo(m_draft.front());
        for (std::size_t i = 1; i < m_draft.size(); ++i)
            path.lineTo(m_draft[i]);
        path.lineTo(cursor);
    } else if ((m_tool == Tool::Rectangle || m_tool == Tool::Ellipse) && m_dragStart) {
        const QRectF r = QRectF(*m_dragStart, cursor).normalized();
        if (m_tool == Tool::Rectangle)
            path.addRect(r);
        else
            path.addEllipse(r);
    }
    if (!m_draftItem) {
        QPen pen(palette().highlight().color(), 1.5);
        pen.setCosmetic(true);
        pen.setStyle(Qt::DashLine);
        m_draftItem = m_scene->addPath(path, pen);
        m_draftItem->setZValue(20);
    } else {
        m_draftItem->setPath(path);
    }
}

void Canvas::mousePressEvent(QMouseEvent* event)
{
    const QPointF p = mapToScene(event->position().toPoint());
    if (event->button() == Qt::MiddleButton) {
        m_dragStart = p;
        m_lastDrag = event->position();
        return;
    }
    if (event->button() != Qt::LeftButton) {
        QGraphicsView::mousePressEvent(event);
        return;
    }
    setFocus();
    m_lastDrag = p;
    switch (m_tool) {
    case Tool::Select: {
        if (auto v = vertexAt(p)) {
            m_dragVertex = v;
            return;
        }
        const auto hit = shapeAt(p);
        selectShape(hit);
        if (hit) {
            const doc::Shape* shape = m_document->scene().findShape(*hit);
            m_movingShape = true;
            m_moveTotal = {};
            m_offsetAtPress = QPointF(shape->placement.offsetX, shape->placement.offsetY);
            m_dragStart = p;
        }
        return;
    }
    case Tool::Polygon: {
        if (m_draft.size() >= 3) {
            const QPoint first = mapFromScene(m_draft.front());
            if (std::hypot(first.x() - event->position().x(), first.y() - event->position().y()) <=
                kCloseRadiusPx) {
                finishPolygon(event->modifiers() & Qt::ShiftModifier);
                return;
            }
        }
        m_draft.push_back(p);
        updateDraft(p);
        return;
    }
    case Tool::Rectangle:
    case Tool::Ellipse:
        m_dragStart = p;
        updateDraft(p);
        return;
    case Tool::Text: {
        if (m_text.trimmed().isEmpty()) {
            emit editRejected(tr("The text tool needs some text."));
            return;
        }
        doc::Shape shape;
        shape.id = m_document->scene().nextId();
        shape.name = m_text.toStdString();
        shape.origin = doc::ShapeOrigin::Text;
        shape.text.text = m_text;
        shape.text.fontFamily = m_family;
        // Fitted into a box m_textSize tall centred on the click; wide enough for any string, so
        // the height decides the scale.
        const double halfW = m_textSize * 0.5 * std::max<qsizetype>(1, m_text.size()) * 4.0;
        geometry::Bounds fit;
        fit.min = {p.x() - halfW, p.y() - m_textSize / 2};
        fit.max = {p.x() + halfW, p.y() + m_textSize / 2};
        fit.empty = false;
        shape.placement.fit = fit;
        push(new doc::AddShape(m_document, shape));
        selectShape(shape.id);
        return;
    }
    }
}

void Canvas::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF p = mapToScene(event->position().toPoint());
    if (event->buttons() & Qt::MiddleButton) {
        const QPointF delta = event->position() - m_lastDrag;
        m_lastDrag = event->position();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - static_cast<int>(delta.x()));
        verticalScrollBar()->setValue(verticalScrollBar()->value() - static_cast<int>(delta.y()));
        return;
    }
    if (m_dragVertex && m_selected) {
        const QPointF local = placementOf(*m_selected).inverted().map(p);
        push(new doc::MoveVertex(m_document, *m_selected, m_dragVertex->part, m_dragVertex->ring,
                                 m_dragVertex->vertex, geometry::Point(local.x(), local.y())));
        return;
    }
    if (m_movingShape && m_selected && m_dragStart) {
        const QPointF offset = m_offsetAtPress + (p - *m_dragStart);
        try {
            push(new doc::SetValue(m_document, doc::ItemKind::Shape, *m_selected,
                                   QStringLiteral("placement.offset"), QJsonArray{offset.x(), offset.y()}));
        } catch (const doc::DocumentError& e) {
            emit editRejected(QString::fromStdString(e.what()));
        }
        return;
    }
    if (m_tool != Tool::Select) {
        m_lastDrag = p;
        if (!m_draft.empty() || m_dragStart)
            updateDraft(p);
    }
}

void Canvas::mouseReleaseEvent(QMouseEvent* event)
{
    const QPointF p = mapToScene(event->position().toPoint());
    if (event->button() == Qt::LeftButton && (m_tool == Tool::Rectangle || m_tool == Tool::Ellipse) &&
        m_dragStart) {
        const QRectF r = QRectF(*m_dragStart, p).normalized();
        cancelDraft();
        if (r.width() < pixelsToUnits(3) || r.height() < pixelsToUnits(3))
            return;
        std::vector<QPointF> points;
        if (m_tool == Tool::Rectangle) {
            points = {r.bottomLeft(), r.bottomRight(), r.topRight(), r.topLeft()};
            addDrawnShape(points, tr("rectangle"));
        } else {
            for (int i = 0; i < kEllipseSegments; ++i) {
                const double a = 2.0 * std::numbers::pi * i / kEllipseSegments;
                points.emplace_back(r.center().x() + r.width() / 2 * std::cos(a),
                                    r.center().y() + r.height() / 2 * std::sin(a));
            }
            addDrawnShape(points, tr("ellipse"));
        }
        return;
    }
    m_dragVertex.reset();
    m_movingShape = false;
    if (m_tool == Tool::Select)
        m_dragStart.reset();
    QGraphicsView::mouseReleaseEvent(event);
}

void Canvas::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (m_tool != Tool::Select || !m_selected)
        return;
    const doc::Shape* shape = m_document->scene().findShape(*m_selected);
    if (!shape || shape->origin != doc::ShapeOrigin::Drawn)
        return;
    // Insert a vertex on the nearest edge of the selected drawn shape.
    const QTransform t = placementOf(shape->id);
    const QPointF p = mapToScene(event->position().toPoint());
    const QPointF local = t.inverted().map(p);
    doc::Shape edited = *shape;
    double best = pixelsToUnits(kGrabRadiusPx) / std::max(1e-12, shape->placement.scale);
    geometry::Ring* bestRing = nullptr;
    std::size_t bestIndex = 0;
    for (auto& part : edited.polygons.parts) {
        std::vector<geometry::Ring*> rings{&part.outer};
        for (auto& hole : part.holes)
            rings.push_back(&hole);
        for (geometry::Ring* ring : rings) {
            const std::size_t n = ring->points.size();
            for (std::size_t i = 0; i < n; ++i) {
                const auto& a = ring->points[i];
                const auto& b = ring->points[(i + 1) % n];
                const double d = distanceToSegment(local, QPointF(a.x(), a.y()), QPointF(b.x(), b.y()));
                if (d < best) {
                    best = d;
                    bestRing = ring;
                    bestIndex = i + 1;
                }
            }
        }
    }
    if (!bestRing)
        return;
    bestRing->points.insert(bestRing->points.begin() + static_cast<std::ptrdiff_t>(bestIndex),
                            geometry::Point(local.x(), local.y()));
    try {
        push(new doc::SetValue(m_document, doc::ItemKind::Shape, edited.id, QStringLiteral("polygons"),
                               doc::SceneWriter::shapeJson(edited).value(QStringLiteral("polygons"))));
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
    }
}

void Canvas::keyPressEvent(QKeyEvent* event)
{
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        if (m_tool == Tool::Polygon) {
            finishPolygon(event->modifiers() & Qt::ShiftModifier);
            return;
        }
        break;
    case Qt::Key_Escape:
        cancelDraft();
        return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace: {
        if (!m_selected)
            break;
        const QPointF p = mapToScene(mapFromGlobal(QCursor::pos()));
        if (auto v = vertexAt(p)) {
            doc::Shape edited = *m_document->scene().findShape(*m_selected);
            auto& part = edited.polygons.parts[v->part];
            geometry::Ring& ring = v->ring == 0 ? part.outer : part.holes[v->ring - 1];
            if (ring.points.size() <= 3) {
                emit editRejected(tr("A ring needs at least three vertices."));
                return;
            }
            ring.points.erase(ring.points.begin() + v->vertex);
            try {
                push(
                    new doc::SetValue(m_document, doc::ItemKind::Shape, edited.id, QStringLiteral("polygons"),
                                      doc::SceneWriter::shapeJson(edited).value(QStringLiteral("polygons"))));
            } catch (const doc::DocumentError& e) {
                emit editRejected(QString::fromStdString(e.what()));
            }
        } else {
            push(new doc::RemoveItem(m_document, doc::ItemKind::Shape, *m_selected));
        }
        return;
    }
    default:
        break;
    }
    QGraphicsView::keyPressEvent(event);
}

void Canvas::wheelEvent(QWheelEvent* event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0)
        return;
    if (m_selected && (event->modifiers() & (Qt::AltModifier | Qt::ShiftModifier))) {
        const doc::Shape* shape = m_document->scene().findShape(*m_selected);
        if (!shape)
            return;
        try {
            if (event->modifiers() & Qt::AltModifier)
                push(new doc::SetValue(m_document, doc::ItemKind::Shape, shape->id,
                                       QStringLiteral("placement.scale"),
                                       shape->placement.scale * std::pow(1.1, notches)));
            else
                push(new doc::SetValue(m_document, doc::ItemKind::Shape, shape->id,
                                       QStringLiteral("placement.rotationDegrees"),
                                       shape->placement.rotationDegrees + 5.0 * notches));
        } catch (const doc::DocumentError& e) {
            emit editRejected(QString::fromStdString(e.what()));
        }
        return;
    }
    const double factor = std::pow(1.15, notches);
    scale(factor, factor);
}

} // namespace ks::ui
