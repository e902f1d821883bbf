#include "canvas.h"

#include "document/bare_source.h"
#include "document/commands/item_commands.h"
#include "document/commands/set_field_command.h"
#include "document/commands/shape_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/scene_builder.h"
#include "document/fields/obstacle_fields.h"
#include "document/fields/shape_fields.h"
#include "document/fields/source_fields.h"
#include "canvas_tools/bezier_painter.h"
#include "canvas_tools/node_tool.h"
#include "canvas_tools/path_operations.h"
#include "canvas_tools/pen_tool.h"
#include "canvas_ruler.h"
#include "item_ref.h"
#include "mesh_outline.h"

#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QEvent>
#include <QFileInfo>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace ks::ui {

namespace {

constexpr double kCloseRadiusPx = 8.0; // clicking this near the first vertex closes a polygon
constexpr double kGrabRadiusPx = 6.0;  // vertex handles
constexpr double kRotateHandlePx = 28.0; // the rotate handle sits this far above the bounds
constexpr double kRotateSnapDegrees = 15.0;

/// A hue at a lightness that reads on the palette's base: light on dark bases, dark on light ones.
QColor tone(int hue, const QPalette& pal, int alpha = 255)
{
    const bool dark = pal.color(QPalette::Base).lightness() < 128;
    QColor c = QColor::fromHsl(hue, 170, dark ? 170 : 90);
    c.setAlpha(alpha);
    return c;
}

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

/// A solid's outline seen from the front (along -z): a disk for a sphere, a rectangle for a box.
QPainterPath solidOutline(const sim::Vec3& center, double radius, const sim::Vec3* halfExtents)
{
    QPainterPath path;
    if (halfExtents)
        path.addRect(QRectF(center.x() - halfExtents->x(), center.y() - halfExtents->y(), 2.0 * halfExtents->x(),
                            2.0 * halfExtents->y()));
    else
        path.addEllipse(QPointF(center.x(), center.y()), radius, radius);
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

/// The circle or rectangle a source emits from (scene units); empty for Points / shape sources.
std::optional<QRectF> sourceRegion(const doc::Source& src, bool* round)
{
    const sim::SourceDef& d = src.def;
    if (src.fromShape || d.shape == sim::SourceShape::Points)
        return std::nullopt;
    const QPointF c(d.center.x(), d.center.y());
    if (d.shape == sim::SourceShape::Rectangle) {
        *round = false;
        return QRectF(c.x() - d.halfExtents.x(), c.y() - d.halfExtents.y(), 2 * d.halfExtents.x(),
                      2 * d.halfExtents.y());
    }
    *round = true;
    return QRectF(c.x() - d.radius, c.y() - d.radius, 2 * d.radius, 2 * d.radius);
}

} // namespace

Canvas::Canvas(doc::Document* document, QWidget* parent)
    : QGraphicsView(parent), m_document(document), m_scene(new QGraphicsScene(this)),
      m_gesture(document->undoStack()), m_lightGizmos(document)
{
    setScene(m_scene);
    setRenderHint(QPainter::Antialiasing);
    setMouseTracking(true);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    setFocusPolicy(Qt::StrongFocus);
    m_scene->setSceneRect(-1e4, -1e4, 2e4, 2e4);
    connect(m_document, &doc::Document::changed, this, &Canvas::onChanged);
    createPathActions();
    // Thin rulers in the viewport's top and left margins; guides are dragged out of them.
    setViewportMargins(CanvasRuler::kThickness, CanvasRuler::kThickness, 0, 0);
    new CanvasRuler(this, Qt::Horizontal);
    new CanvasRuler(this, Qt::Vertical);
    rebuild();
    fitFrame();
}

void Canvas::setFreehandOptions(const FreehandOptions& options)
{
    m_freehand = options;
    if (m_tool == Tool::Freehand && m_activeTool) {
        m_activeTool->cancel();
        m_activeTool = std::make_unique<FreehandTool>(static_cast<ToolHost&>(*this), m_freehand);
    }
}

void Canvas::setSnapping(bool on)
{
    m_snapper.setEnabled(on);
    viewport()->update(); // the grid
}

void Canvas::setGridSpacing(double spacing)
{
    m_snapper.setGridSpacing(spacing);
    viewport()->update();
}

void Canvas::addGuide(const Guide& guide)
{
    m_snapper.addGuide(guide);
    emit message(guide.orientation == Qt::Horizontal ? tr("Guide at y = %1").arg(guide.position, 0, 'g', 4)
                                                     : tr("Guide at x = %1").arg(guide.position, 0, 'g', 4));
    viewport()->update();
}

void Canvas::clearGuides(Qt::Orientation orientation)
{
    m_snapper.clearGuides(orientation);
    viewport()->update();
}

void Canvas::removeGuide(std::size_t index)
{
    m_snapper.removeGuide(index);
    viewport()->update();
}

void Canvas::setGuidePreview(std::optional<Guide> guide)
{
    m_guidePreview = guide;
    viewport()->update();
}

QPointF Canvas::snapped(QPointF scenePos, std::optional<std::uint32_t> exceptShape) const
{
    const Snapper::Result r =
        m_snapper.snap(scenePos, m_document->scene(), [this](std::uint32_t id) { return placementOf(id); },
                       pixelsToUnits(Snapper::kRadiusPx), exceptShape);
    // A ring where the point caught on something (not the grid, which is everywhere).
    const bool caught = (r.x != Snapper::Kind::None && r.x != Snapper::Kind::Grid) ||
                        (r.y != Snapper::Kind::None && r.y != Snapper::Kind::Grid);
    if (caught != m_snapHint.has_value() || (caught && *m_snapHint != r.point)) {
        m_snapHint = caught ? std::optional(r.point) : std::nullopt;
        viewport()->update();
    }
    return r.point;
}

void Canvas::drawBackground(QPainter* painter, const QRectF& rect)
{
    QGraphicsView::drawBackground(painter, rect);
    if (!m_snapper.enabled())
        return;
    // The grid, thinned out to every 2nd, 5th, 10th... line when its cells get smaller than 8 px.
    double step = m_snapper.gridSpacing();
    const double px = pixelsToUnits(1.0);
    for (int i = 0; step / px < 8.0 && i < 12; ++i)
        step *= i % 2 == 0 ? 2.0 : 2.5;
    QColor c = colors().frame;
    c.setAlpha(45);
    QPen pen(c, 0);
    painter->setPen(pen);
    for (double x = std::floor(rect.left() / step) * step; x <= rect.right(); x += step)
        painter->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
    for (double y = std::floor(rect.top() / step) * step; y <= rect.bottom(); y += step)
        painter->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
}

void Canvas::drawForeground(QPainter* painter, const QRectF& rect)
{
    QGraphicsView::drawForeground(painter, rect);
    const auto draw = [&](const Guide& g, bool preview) {
        QPen pen(tone(200, palette(), preview ? 140 : 220), 0);
        pen.setStyle(preview ? Qt::DashLine : Qt::SolidLine);
        painter->setPen(pen);
        if (g.orientation == Qt::Horizontal)
            painter->drawLine(QPointF(rect.left(), g.position), QPointF(rect.right(), g.position));
        else
            painter->drawLine(QPointF(g.position, rect.top()), QPointF(g.position, rect.bottom()));
    };
    for (const Guide& g : m_snapper.guides())
        draw(g, false);
    if (m_guidePreview)
        draw(*m_guidePreview, true);
    m_lightGizmos.draw(*painter, pixelsToUnits(1.0));
    if (m_snapHint && m_snapper.enabled()) {
        QPen pen(tone(200, palette()), 1.5);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->setBrush(Qt::NoBrush);
        const double r = pixelsToUnits(5.0);
        painter->drawEllipse(*m_snapHint, r, r);
    }
}

void Canvas::setTool(Tool tool)
{
    cancelDraft();
    const bool changed = tool != m_tool;
    const bool nodesChanged = changed && (tool == Tool::Nodes || m_tool == Tool::Nodes);
    m_tool = tool;
    if (nodesChanged)
        rebuild(); // the selection's scale and rotate handles give way to the node tool's
    if (changed || !m_activeTool) {
        if (m_activeTool)
            m_activeTool->cancel();
        m_activeTool.reset();
        if (tool == Tool::Pen)
            m_activeTool = std::make_unique<PenTool>(static_cast<ToolHost&>(*this));
        else if (tool == Tool::Nodes)
            m_activeTool = std::make_unique<NodeTool>(static_cast<ToolHost&>(*this));
        else if (tool == Tool::Freehand)
            m_activeTool = std::make_unique<FreehandTool>(static_cast<ToolHost&>(*this), m_freehand);
        overlayChanged();
    }
    setCursor(tool == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
    if (changed)
        emit toolChanged(tool);
}

void Canvas::finishOneShot(Qt::KeyboardModifiers modifiers, const QString& what)
{
    // As in vector editors: a placed item hands the canvas back to Select, so the next drag edits
    // instead of making a second one; Shift held while finishing keeps the tool for another.
    if (modifiers & Qt::ShiftModifier) {
        emit message(tr("%1 placed; Shift kept the tool for another (Escape: Select).").arg(what));
        return;
    }
    setTool(Tool::Select);
    emit message(tr("%1 placed; back to Select (hold Shift while placing to keep the tool).").arg(what));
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
    // The primary shape picked again (the window echoing the canvas's own pick) keeps the others.
    if (id == m_selected && !m_other)
        return;
    ShapeSelection picked;
    picked.set(id);
    pickShapes(picked);
}

void Canvas::selectShapes(const std::vector<std::uint32_t>& ids)
{
    ShapeSelection picked;
    for (std::uint32_t id : ids)
        if (m_document->scene().findShape(id))
            picked.add(id);
    pickShapes(picked);
}

void Canvas::pickShapes(const ShapeSelection& picked)
{
    m_other.reset();
    m_picked = picked;
    m_selected = picked.primary();
    rebuild();
    emit shapeSelected(m_selected);
}

void Canvas::repick()
{
    // Picked again: said again, so an item selected elsewhere since (a keyframe) gives way to it.
    if (m_selected)
        emit shapeSelected(m_selected);
    else if (m_other)
        emit itemSelected(m_other->kind, m_other->id);
}

std::optional<Canvas::Selection> Canvas::selection() const
{
    if (m_selected)
        return Selection{doc::ItemKind::Shape, *m_selected};
    return m_other;
}

void Canvas::select(std::optional<Selection> item)
{
    if (!item || item->kind == doc::ItemKind::Shape) {
        selectShape(item ? std::optional(item->id) : std::nullopt);
        return;
    }
    if (m_other == item && !m_selected)
        return;
    m_selected.reset();
    m_picked.set(std::nullopt);
    m_other = item;
    rebuild();
    emit itemSelected(item->kind, item->id);
}

void Canvas::setFocusKeyframe(std::optional<std::uint32_t> id)
{
    if (m_focusKeyframe == id)
        return;
    m_focusKeyframe = id;
    rebuild();
}

Canvas::Colors Canvas::colors() const
{
    const QPalette& pal = palette();
    Colors c;
    c.background = pal.color(QPalette::Base);
    c.frame = pal.color(QPalette::Mid);
    c.selection = pal.color(QPalette::Highlight);
    c.shapeLine = tone(215, pal);
    c.shapeFill = tone(215, pal, 70);
    c.source = tone(140, pal);
    c.obstacle = tone(0, pal);
    c.densityArea = tone(30, pal);
    return c;
}

void Canvas::changeEvent(QEvent* event)
{
    QGraphicsView::changeEvent(event);
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::StyleChange) {
        setBackgroundBrush(palette().base());
        rebuild();
    }
}

void Canvas::setDestinations(const std::vector<QPointF>& from, const std::vector<QPointF>& to)
{
    m_destFrom = from;
    m_destTo = to;
    if (m_showDestinations)
        rebuild();
}

void Canvas::setLightGizmosVisible(bool visible)
{
    m_lightGizmos.cancel();
    m_lightGizmos.setVisible(visible);
    viewport()->update();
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
    QStringList notes;
    try {
        notes = doc::resolveShape(probe, probe.shapes.size() - 1, m_assetDir).notes;
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
        return std::nullopt;
    }
    push(new doc::AddShape(m_document, shape));
    selectShape(shape.id);
    if (!notes.isEmpty())
        emit importNoted(QFileInfo(path).fileName(), notes);
    return shape.id;
}

void Canvas::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    fitFrame();
}

void Canvas::onChanged(const doc::ChangeEvent& event)
{
    if (event.kind == doc::ItemKind::Settings)
        viewport()->update(); // the light gizmos
    if (event.action == doc::ChangeAction::Reset) {
        m_lightGizmos.cancel();
        m_selected.reset();
        m_picked.set(std::nullopt);
        m_other.reset();
        m_focusKeyframe.reset();
        cancelDraft();
        if (m_activeTool)
            m_activeTool->cancel();
        rebuild();
        fitFrame();
        emit shapeSelected(m_selected);
        return;
    }
    if (event.action == doc::ChangeAction::Removed && m_other && m_other->kind == event.kind &&
        m_other->id == event.id)
        m_other.reset();
    if (event.kind == doc::ItemKind::Shape && event.action == doc::ChangeAction::Removed &&
        m_picked.contains(event.id)) {
        m_picked.remove(event.id);
        if (m_selected == event.id) {
            m_selected = m_picked.primary();
            emit shapeSelected(m_selected);
        }
    }
    rebuild();
}

void Canvas::rebuild()
{
    m_draftItem = nullptr;
    m_bandItem = nullptr;
    m_scene->clear();
    m_paths.clear();
    const doc::Scene& scene = m_document->scene();
    const QPalette& pal = palette();

    const Colors colours = colors();
    setBackgroundBrush(colours.background);

    const doc::Settings& s = scene.settings;
    const double h = s.viewHeight;
    const double w = h * s.width / std::max(1, s.height);
    QPen framePen(colours.frame, 0);
    framePen.setStyle(Qt::DashLine);
    m_scene->addRect(QRectF(s.viewCenterX - w / 2, s.viewCenterY - h / 2, w, h), framePen);

    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const doc::Shape& shape = scene.shapes[i];
        QPainterPath path;
        try {
            if (shape.origin == doc::ShapeOrigin::Drawn && !shape.placement.fit) {
                // Curves as curves (the target is their flattening, too fine to see).
                m_paths.insert(shape.id, placementOf(shape.id).map(painterPath(shape.paths)));
            }
            const doc::ResolvedShape resolved = m_paths.contains(shape.id) ? doc::ResolvedShape{}
                                                                             : doc::resolveShape(scene, i, m_assetDir);
            // A mesh shows its projection onto the drawing plane (its bounds when too large).
            if (resolved.mesh)
                path = projectedMeshPath(*resolved.mesh);
            if (m_paths.contains(shape.id))
                path = m_paths.value(shape.id);
            else if (path.isEmpty())
                path = pathOf(resolved.shape);
        } catch (const doc::DocumentError& e) {
            // Drawn shapes still show their raw outline so a bad path can be fixed by hand.
            if (shape.origin == doc::ShapeOrigin::Drawn)
                path = placementOf(shape.id).map(painterPath(shape.paths));
        }
        m_paths.insert(shape.id, path);
        const bool selected = m_picked.contains(shape.id);
        QColor fill = selected ? colours.selection : colours.shapeFill;
        if (selected)
            fill.setAlpha(110);
        QPen pen(selected ? colours.selection : colours.shapeLine, selected ? 2.0 : 1.0);
        pen.setCosmetic(true);
        auto* item = m_scene->addPath(path, pen, fill);
        item->setToolTip(QString::fromStdString(shape.name));
    }

    drawRegions(pal);

    // Node handles of the selected drawn shape (the node tool draws its own, with curve handles).
    if (m_selected && !m_picked.several() && m_tool != Tool::Nodes) {
        const doc::Shape* shape = scene.findShape(*m_selected);
        if (shape && shape->origin == doc::ShapeOrigin::Drawn) {
            const QTransform t = placementOf(shape->id);
            QPen pen(pal.highlight().color(), 0);
            for (const auto& path : shape->paths.paths) {
                for (const auto& n : path.nodes) {
                    const QPointF at = t.map(QPointF(n.p.x(), n.p.y()));
                    auto* handle = m_scene->addRect(QRectF(-4, -4, 8, 8), pen, pal.base());
                    handle->setFlag(QGraphicsItem::ItemIgnoresTransformations);
                    handle->setPos(at);
                    handle->setZValue(10);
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
        QColor lineColour = colours.densityArea;
        lineColour.setAlpha(90);
        QPen linePen(lineColour, 0);
        m_scene->addPath(lines, linePen)->setZValue(5);
        QPainterPath dots;
        const double r = pixelsToUnits(1.2);
        for (const QPointF& p : m_destTo)
            dots.addEllipse(p, r, r);
        m_scene->addPath(dots, Qt::NoPen, colours.obstacle)->setZValue(6);
    }
    if (!m_draft.empty())
        updateDraft(m_lastDrag);
    if (m_bandStart)
        updateBand(m_lastDrag);
    m_overlay.clear(); // cleared with the scene
    overlayChanged();
}

void Canvas::overlayChanged()
{
    for (QGraphicsItem* item : m_overlay) {
        m_scene->removeItem(item);
        delete item;
    }
    m_overlay.clear();
    if (!m_activeTool)
        return;
    const QList<QGraphicsItem*> before = m_scene->items();
    const QSet<QGraphicsItem*> old(before.begin(), before.end());
    m_activeTool->drawOverlay(m_scene);
    for (QGraphicsItem* item : m_scene->items()) {
        if (!old.contains(item) && !item->parentItem())
            m_overlay.push_back(item);
    }
}

QPointF Canvas::sceneAt(QPointF widgetPos) const
{
    return mapToScene(widgetPos.toPoint());
}

QPointF Canvas::widgetAt(QPointF scenePos) const
{
    return mapFromScene(scenePos);
}

bool Canvas::pushCommand(QUndoCommand* command)
{
    try {
        m_document->undoStack()->push(command);
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
        return false;
    }
    return true;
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
    if (!m_selected || m_picked.several())
        return std::nullopt;
    const doc::Shape* shape = m_document->scene().findShape(*m_selected);
    if (!shape || shape->origin != doc::ShapeOrigin::Drawn)
        return std::nullopt;
    const QTransform t = placementOf(shape->id);
    const double grab = pixelsToUnits(kGrabRadiusPx);
    for (int pi = 0; pi < static_cast<int>(shape->paths.paths.size()); ++pi) {
        const auto& nodes = shape->paths.paths[pi].nodes;
        for (int ni = 0; ni < static_cast<int>(nodes.size()); ++ni) {
            const QPointF at = t.map(QPointF(nodes[ni].p.x(), nodes[ni].p.y()));
            if (std::hypot(at.x() - scenePos.x(), at.y() - scenePos.y()) <= grab)
                return VertexRef{pi, ni};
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
    shape.name = numberedName(m_document->scene(), doc::ItemKind::Shape, name).toStdString(); // "polygon 2"
    shape.origin = doc::ShapeOrigin::Drawn;
    geometry::Shape polygon;
    polygon.parts.push_back(geometry::PolygonWithHoles{ringOf(points, true), {}});
    if (geometry::area(polygon) <= 0.0) {
        emit editRejected(tr("The shape has no area."));
        return;
    }
    shape.paths = geometry::pathsFrom(polygon);
    push(new doc::AddShape(m_document, shape));
    selectShape(shape.id);
}

void Canvas::addDrawnPath(const geometry::BezierPath& path, const QString& name)
{
    doc::Shape shape;
    shape.id = m_document->scene().nextId();
    shape.name = numberedName(m_document->scene(), doc::ItemKind::Shape, name).toStdString();
    shape.origin = doc::ShapeOrigin::Drawn;
    shape.paths.paths.push_back(path);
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
            // The hole turns against the smallest path around its first point, so it cuts under
            // nonzero as under even-odd.
            const double tolerance = geometry::flatnessFor(edited.paths);
            double smallest = std::numeric_limits<double>::infinity();
            std::optional<bool> aroundTurnsLeft;
            for (const auto& path : edited.paths.paths) {
                const geometry::Ring ring{geometry::flatten(path, tolerance)};
                QPolygonF poly;
                for (const auto& q : ring.points)
                    poly << QPointF(q.x(), q.y());
                const double a = geometry::signedArea(ring);
                if (poly.containsPoint(points.front(), Qt::OddEvenFill) && std::abs(a) < smallest) {
                    smallest = std::abs(a);
                    aroundTurnsLeft = a > 0.0;
                }
            }
            if (aroundTurnsLeft) {
                geometry::Shape hole;
                hole.parts.push_back(geometry::PolygonWithHoles{ringOf(points, !*aroundTurnsLeft), {}});
                edited.paths.paths.push_back(geometry::pathsFrom(hole).paths.front());
                try {
                    push(new doc::ReplaceItem(m_document, edited, tr("Edit shape")));
                } catch (const doc::DocumentError& e) {
                    emit editRejected(QString::fromStdString(e.what()));
                }
                return;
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
    } else if ((m_tool == Tool::Obstacle || m_tool == Tool::SourceBall) && m_dragStart) {
        const double r = std::hypot(cursor.x() - m_dragStart->x(), cursor.y() - m_dragStart->y());
        path.addEllipse(*m_dragStart, r, r);
    } else if ((m_tool == Tool::Rectangle || m_tool == Tool::Ellipse || m_tool == Tool::SourceBox) && m_dragStart) {
        const QRectF r = QRectF(*m_dragStart, cursor).normalized();
        if (m_tool != Tool::Ellipse)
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
    if (event->button() == Qt::LeftButton && m_lightGizmos.press(p, pixelsToUnits(1.0))) {
        setFocus(); // a light's gizmo lies over everything: the tools do not see this press
        emit itemSelected(doc::ItemKind::Settings, 0); // the inspector shows the lights' rows
        return;
    }
    if (m_activeTool) {
        setFocus();
        if (m_activeTool->mousePress(event))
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
        m_gesture.end();
        m_pressPos = event->position().toPoint();
        const auto startDrag = [&](Handle handle) {
            repick();
            m_dragHandle = handle;
            m_pressScene = p;
            const Selection sel = *selection();
            m_pressItem = m_document->item(sel.kind, sel.id);
            if (m_selected) {
                m_pressCenter = selectedBounds().center();
                m_pressPlacements.clear();
                for (std::uint32_t id : m_picked.ids())
                    if (const doc::Shape* shape = m_document->scene().findShape(id))
                        m_pressPlacements.emplace_back(id, shape->placement);
            } else {
                m_pressCenter = handlePosition(Handle::Center).value_or(p);
            }
        };
        // The selection's handles come first, then a vertex of the selected drawn shape; Alt+click
        // skips both, since it asks for the item under the selection. Ctrl+click does the same for
        // desktops whose window manager takes Alt+click (it starts moving the window in Openbox,
        // Xfce and KDE).
        const bool alt = event->modifiers() & (Qt::AltModifier | Qt::ControlModifier);
        const QString cycleKey =
            event->modifiers() & Qt::AltModifier ? tr("Alt+click") : alt ? tr("Ctrl+click") : QString();
        if (auto h = alt ? std::nullopt : handleAt(event->position().toPoint())) {
            startDrag(*h);
            return;
        }
        // Shift+click picks shapes: it goes past the selected shape's nodes to what is under them.
        if (auto v = alt || (event->modifiers() & Qt::ShiftModifier) ? std::nullopt : vertexAt(p)) {
            m_dragVertex = v;
            return;
        }
        const std::vector<Selection> stack = itemsAt(p);
        const auto startMove = [&](const std::vector<std::uint32_t>& ids) {
            m_movingShape = true;
            m_dragStart = p;
            m_moveFrom.clear();
            for (std::uint32_t id : ids)
                if (const doc::Shape* shape = m_document->scene().findShape(id))
                    m_moveFrom.emplace_back(id, QPointF(shape->placement.offsetX, shape->placement.offsetY));
        };
        const auto isShape = [](const Selection& s) { return s.kind == doc::ItemKind::Shape; };
        if ((event->modifiers() & Qt::ShiftModifier) && !alt) {
            // Shift+click adds a shape to the selection or takes it out; Shift+drag from empty
            // canvas adds what the band encloses.
            const auto shape = std::find_if(stack.begin(), stack.end(), isShape);
            if (shape != stack.end()) {
                ShapeSelection picked = m_picked;
                picked.toggle(shape->id);
                pickShapes(picked);
            } else {
                m_bandStart = p;
            }
            return;
        }
        if (!alt && m_picked.several()) {
            // A press on any of several selected shapes drags them all.
            const auto picked = std::find_if(stack.begin(), stack.end(), [&](const Selection& s) {
                return isShape(s) && m_picked.contains(s.id);
            });
            if (picked != stack.end()) {
                startMove(m_picked.ids());
                return;
            }
        }
        const auto selected = std::find(stack.begin(), stack.end(), selection());
        std::optional<Selection> hit = stack.empty() ? std::nullopt : std::optional(stack.front());
        m_pendingPick.reset();
        if (alt) {
            // Alt+click: the next item under the pointer after the selected one, round to the top
            // (a source under the shape it emits from).
            if (selected != stack.end())
                hit = std::next(selected) != stack.end() ? *std::next(selected) : stack.front();
        } else if (selected != stack.end() && selected != stack.begin()) {
            // The selection wins over what is drawn on top of it: a drag moves the selected item.
            // A click that does not move picks the topmost item on release.
            m_pendingPick = stack.front();
            hit = *selected;
        }
        if (hit && stack.size() > 1)
            emit message(stackMessage(stack, *hit, cycleKey));
        if (hit && hit == selection())
            repick();
        select(hit);
        if (hit && hit->kind == doc::ItemKind::Shape) {
            startMove({hit->id});
        } else if (hit && handlePosition(Handle::Center)) {
            startDrag(Handle::Center); // the body of a circle/rectangle moves it
        } else if (!hit) {
            m_bandStart = p; // a drag from empty canvas selects the shapes it encloses
        }
        return;
    }
    case Tool::Obstacle:
    case Tool::SourceBall:
    case Tool::SourceBox:
        m_dragStart = p;
        updateDraft(p);
        return;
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
        m_dragStart = snapped(p, std::nullopt);
        updateDraft(*m_dragStart);
        return;
    case Tool::Pen:
    case Tool::Nodes:
    case Tool::Freehand:
        return;
    case Tool::Text: {
        if (m_text.trimmed().isEmpty()) {
            emit editRejected(tr("The text tool needs some text."));
            return;
        }
        doc::Shape shape;
        shape.id = m_document->scene().nextId();
        shape.name = numberedName(m_document->scene(), doc::ItemKind::Shape, tr("text")).toStdString();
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
        finishOneShot(event->modifiers(), tr("Text"));
        return;
    }
    }
}

void Canvas::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF p = mapToScene(event->position().toPoint());
    if (m_lightGizmos.dragging()) {
        m_lightGizmos.move(p);
        viewport()->update();
        return;
    }
    if (m_snapHint && !(event->buttons() & Qt::LeftButton)) {
        m_snapHint.reset(); // a hover after the gesture: the last snap's ring goes
        viewport()->update();
    }
    if (m_pendingPick && (event->buttons() & Qt::LeftButton)) {
        const QPoint moved = event->position().toPoint() - m_pressPos;
        if (moved.manhattanLength() < QApplication::startDragDistance())
            return; // still a click: nothing moves yet
        m_pendingPick.reset(); // a drag: the selection moves
    }
    if (event->buttons() & Qt::MiddleButton) {
        const QPointF delta = event->position() - m_lastDrag;
        m_lastDrag = event->position();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - static_cast<int>(delta.x()));
        verticalScrollBar()->setValue(verticalScrollBar()->value() - static_cast<int>(delta.y()));
        return;
    }
    if (m_activeTool && !(event->buttons() & Qt::MiddleButton) && m_activeTool->mouseMove(event))
        return;
    if (m_dragHandle) {
        dragHandle(p, event->modifiers() & Qt::ShiftModifier);
        return;
    }
    if (m_dragVertex && m_selected) {
        const QPointF local = placementOf(*m_selected).inverted().map(p);
        m_gesture.push(new doc::MoveNode(m_document, *m_selected, m_dragVertex->path, m_dragVertex->node,
                                         geometry::Point(local.x(), local.y())),
                       tr("Move node"));
        return;
    }
    if (m_movingShape && m_dragStart && !m_moveFrom.empty()) {
        const QPointF d = p - *m_dragStart;
        const QString text = m_moveFrom.size() > 1 ? tr("Move shapes") : tr("Move shape");
        for (const auto& [id, from] : m_moveFrom)
            pushSet(doc::ItemKind::Shape, id, doc::shape_fields::offset.info,
                    doc::Components{from.x() + d.x(), from.y() + d.y(), 0.0, 0.0}, text);
        return;
    }
    if (m_bandStart && (event->buttons() & Qt::LeftButton)) {
        m_lastDrag = p;
        updateBand(p);
        return;
    }
    if (m_tool != Tool::Select) {
        m_lastDrag = m_tool == Tool::Rectangle || m_tool == Tool::Ellipse ? snapped(p, std::nullopt) : p;
        if (!m_draft.empty() || m_dragStart)
            updateDraft(m_lastDrag);
    }
}

void Canvas::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_lightGizmos.dragging() && event->button() == Qt::LeftButton) {
        if (const QString refused = m_lightGizmos.release(mapToScene(event->position().toPoint())); !refused.isEmpty())
            emit editRejected(refused);
        viewport()->update();
        return;
    }
    if (m_activeTool && m_activeTool->mouseRelease(event))
        return;
    const QPointF p = mapToScene(event->position().toPoint());
    if (event->button() == Qt::LeftButton && (m_tool == Tool::Rectangle || m_tool == Tool::Ellipse) &&
        m_dragStart) {
        const QRectF r = QRectF(*m_dragStart, snapped(p, std::nullopt)).normalized();
        cancelDraft();
        if (r.width() < pixelsToUnits(3) || r.height() < pixelsToUnits(3))
            return;
        if (m_tool == Tool::Rectangle && m_cornerRadius > 0.0) {
            // Exact quarter-circle arcs at the corners (the radius clamped to half the shorter side).
            addDrawnPath(geometry::roundedRectPath({r.left(), r.top()}, {r.right(), r.bottom()}, m_cornerRadius),
                         tr("rounded rectangle"));
        } else if (m_tool == Tool::Rectangle) {
            addDrawnShape({r.bottomLeft(), r.bottomRight(), r.topRight(), r.topLeft()}, tr("rectangle"));
        } else {
            // Four exact cubic arcs, not a polygon: the outline stays round at any zoom.
            addDrawnPath(geometry::ellipsePath({r.center().x(), r.center().y()}, r.width() / 2, r.height() / 2),
                         tr("ellipse"));
        }
        return;
    }
    if (event->button() == Qt::LeftButton && m_tool == Tool::Obstacle && m_dragStart) {
        const QPointF c = *m_dragStart;
        const double radius = std::hypot(p.x() - c.x(), p.y() - c.y());
        cancelDraft();
        if (radius < pixelsToUnits(3))
            return;
        doc::Obstacle o;
        o.def.id = m_document->scene().nextId();
        o.def.name = tr("circle").toStdString();
        o.def.kind = sim::ObstacleKind::Circle;
        o.def.center = sim::Vec3(c.x(), c.y(), 0.0);
        o.def.radius = radius;
        push(new doc::AddObstacle(m_document, o));
        select(Selection{doc::ItemKind::Obstacle, o.def.id});
        finishOneShot(event->modifiers(), tr("Obstacle"));
        return;
    }
    if (event->button() == Qt::LeftButton && (m_tool == Tool::SourceBall || m_tool == Tool::SourceBox) &&
        m_dragStart) {
        const QPointF c = *m_dragStart;
        cancelDraft();
        const bool ball = m_tool == Tool::SourceBall;
        const double r = std::hypot(p.x() - c.x(), p.y() - c.y());
        if (addSourceRegion(ball ? QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r) : QRectF(c, p).normalized(), ball))
            finishOneShot(event->modifiers(), ball ? tr("Ball source") : tr("Box source"));
        return;
    }
    if (event->button() == Qt::LeftButton) {
        // The end of a drag: its commands are one undo step, and the next drag starts another.
        m_gesture.end();
        if (const auto pick = std::exchange(m_pendingPick, std::nullopt)) {
            // A click on the selection under another item: the item on top is picked.
            m_dragHandle.reset();
            m_movingShape = false;
            m_dragStart.reset();
            select(pick);
            const std::vector<Selection> stack = itemsAt(p);
            if (stack.size() > 1 && std::find(stack.begin(), stack.end(), *pick) != stack.end())
                emit message(stackMessage(stack, *pick, QString()));
        }
        m_dragVertex.reset();
        m_dragHandle.reset();
        m_movingShape = false;
        m_moveFrom.clear();
        if (m_tool == Tool::Select)
            m_dragStart.reset();
        if (const auto start = std::exchange(m_bandStart, std::nullopt)) {
            if (m_bandItem) {
                m_scene->removeItem(m_bandItem);
                delete m_bandItem;
                m_bandItem = nullptr;
            }
            // A band, not a click: the shapes wholly inside it, in document order (Shift: added).
            if ((event->position().toPoint() - m_pressPos).manhattanLength() >= QApplication::startDragDistance()) {
                const QRectF band = QRectF(*start, p).normalized();
                ShapeSelection picked = (event->modifiers() & Qt::ShiftModifier) ? m_picked : ShapeSelection{};
                for (const doc::Shape& shape : m_document->scene().shapes) {
                    const QRectF b = m_paths.value(shape.id).boundingRect();
                    if (!b.isEmpty() && band.contains(b))
                        picked.add(shape.id);
                }
                pickShapes(picked);
                if (picked.several())
                    emit message(tr("%1 shapes selected: drag one to move them all; Path or right-click to combine them")
                                     .arg(picked.size()));
            }
        }
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void Canvas::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (m_activeTool && m_activeTool->mouseDoubleClick(event))
        return;
    if (m_tool != Tool::Select || !m_selected)
        return;
    const doc::Shape* shape = m_document->scene().findShape(*m_selected);
    if (!shape || shape->origin != doc::ShapeOrigin::Drawn)
        return;
    // Insert a node exactly where the nearest segment of the selected drawn shape passes (a de
    // Casteljau split: the curve does not change).
    const QTransform t = placementOf(shape->id);
    const QPointF local = t.inverted().map(mapToScene(event->position().toPoint()));
    double best = pixelsToUnits(kGrabRadiusPx) / std::max(1e-12, shape->placement.scale);
    int bestPath = -1;
    geometry::SegmentHit hit;
    for (int pi = 0; pi < static_cast<int>(shape->paths.paths.size()); ++pi) {
        const geometry::SegmentHit h = geometry::nearestOnPath(shape->paths.paths[pi], {local.x(), local.y()});
        if (h.segment >= 0 && h.distance < best) {
            best = h.distance;
            bestPath = pi;
            hit = h;
        }
    }
    if (bestPath < 0)
        return;
    doc::Shape edited = *shape;
    geometry::splitSegment(edited.paths.paths[bestPath], hit.segment, hit.t);
    try {
        push(new doc::ReplaceItem(m_document, edited, tr("Edit shape")));
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
    }
}

void Canvas::keyPressEvent(QKeyEvent* event)
{
    if (m_activeTool && m_activeTool->keyPress(event))
        return;
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        if (m_tool == Tool::Polygon) {
            finishPolygon(event->modifiers() & Qt::ShiftModifier);
            return;
        }
        break;
    case Qt::Key_Escape:
        // Always back to Select, whatever the tool was doing (a half-drawn polygon is dropped).
        cancelDraft();
        setTool(Tool::Select);
        return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace: {
        if (m_picked.several()) {
            auto macro = std::make_unique<doc::CommandList>(tr("Remove shapes"));
            try {
                for (std::uint32_t id : m_picked.ids())
                    macro->add(std::make_unique<doc::RemoveItem>(m_document, doc::ItemKind::Shape, id));
            } catch (const doc::DocumentError& e) {
                emit editRejected(QString::fromStdString(e.what()));
                return;
            }
            push(macro.release());
            return;
        }
        if (m_other) {
            try {
                push(new doc::RemoveItem(m_document, m_other->kind, m_other->id));
            } catch (const doc::DocumentError& e) {
                emit editRejected(QString::fromStdString(e.what()));
            }
            return;
        }
        if (!m_selected)
            break;
        const QPointF p = mapToScene(viewport()->mapFromGlobal(QCursor::pos()));
        if (auto v = vertexAt(p)) {
            doc::Shape edited = *m_document->scene().findShape(*m_selected);
            auto& nodes = edited.paths.paths[v->path].nodes;
            if (nodes.size() <= 2) {
                emit editRejected(tr("A path needs at least two nodes."));
                return;
            }
            nodes.erase(nodes.begin() + v->node);
            try {
                push(
                    new doc::ReplaceItem(m_document, edited, tr("Edit shape")));
            } catch (const doc::DocumentError& e) {
                emit editRejected(QString::fromStdString(e.what()));
            }
        } else {
            try {
                push(new doc::RemoveItem(m_document, doc::ItemKind::Shape, *m_selected));
            } catch (const doc::DocumentError& e) {
                emit editRejected(QString::fromStdString(e.what()));
            }
        }
        return;
    }
    default:
        break;
    }
    QGraphicsView::keyPressEvent(event);
}

bool Canvas::event(QEvent* event)
{
    // Delete over a vertex of the selected drawn shape removes that vertex: the canvas keeps the
    // key instead of the window's Edit > Delete (which would remove the whole shape).
    if (event->type() == QEvent::ShortcutOverride) {
        const auto* key = static_cast<QKeyEvent*>(event);
        if (m_activeTool && m_activeTool->wantsKey(key)) {
            event->accept();
            return true;
        }
        if ((key->key() == Qt::Key_Delete || key->key() == Qt::Key_Backspace) && m_selected &&
            (m_picked.several() || vertexAt(mapToScene(viewport()->mapFromGlobal(QCursor::pos()))))) {
            event->accept();
            return true;
        }
    }
    return QGraphicsView::event(event);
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
                push(new doc::SetField(m_document, doc::ItemKind::Shape, shape->id, doc::shape_fields::scale.info,
                                       shape->placement.scale * std::pow(1.1, notches)));
            else
                push(new doc::SetField(m_document, doc::ItemKind::Shape, shape->id,
                                       doc::shape_fields::rotation.info,
                                       shape->placement.rotationDegrees + 5.0 * notches));
        } catch (const doc::DocumentError& e) {
            emit editRejected(QString::fromStdString(e.what()));
        }
        return;
    }
    const double factor = std::pow(1.15, notches);
    scale(factor, factor);
}

void Canvas::drawRegions(const QPalette& pal)
{
    const doc::Scene& scene = m_document->scene();
    const Colors colours = colors();

    // Density target areas of the focused keyframe: a thick dashed outline over the shape.
    if (m_focusKeyframe) {
        const doc::Keyframe* k = scene.findKeyframe(*m_focusKeyframe);
        if (k && k->kind == sim::KeyframeKind::Density) {
            QPen pen(colours.densityArea, 3.0);
            pen.setCosmetic(true);
            pen.setStyle(Qt::DashLine);
            for (const doc::DensityArea& area : k->density.areas) {
                QPainterPath outline;
                if (area.kind == doc::AreaKind::Shape) {
                    const auto path = m_paths.constFind(area.shape);
                    if (path == m_paths.constEnd())
                        continue;
                    outline = *path;
                } else {
                    outline = solidOutline(area.center, area.radius,
                                           area.kind == doc::AreaKind::Box ? &area.halfExtents : nullptr);
                }
                QColor fill = colours.densityArea;
                fill.setAlpha(45);
                auto* item = m_scene->addPath(outline, pen, fill);
                item->setZValue(3);
                item->setData(0, QStringLiteral("densityArea"));
                item->setToolTip(tr("density area of %1").arg(QString::fromStdString(k->name)));
            }
        }
    }

    // Obstacles: hatched, so they never read as a target shape.
    for (const doc::Obstacle& o : scene.obstacles) {
        QPainterPath path;
        if (o.def.kind == sim::ObstacleKind::Circle || o.def.kind == sim::ObstacleKind::Sphere
            || o.def.kind == sim::ObstacleKind::Box) {
            path = solidOutline(o.def.center, o.def.radius,
                                o.def.kind == sim::ObstacleKind::Box ? &o.def.halfExtents : nullptr);
        } else if (o.fromShape) {
            path = m_paths.value(*o.fromShape);
        } else {
            path = pathOf(o.def.shape);
        }
        const bool selected = m_other == Selection{doc::ItemKind::Obstacle, o.def.id};
        QPen pen(selected ? colours.selection : colours.obstacle, selected ? 2.5 : 1.5);
        pen.setCosmetic(true);
        QBrush hatch(colours.obstacle, Qt::BDiagPattern);
        hatch.setTransform(QTransform::fromScale(pixelsToUnits(1.0), pixelsToUnits(1.0)));
        auto* item = m_scene->addPath(path, pen, hatch);
        item->setZValue(4);
        item->setData(0, QStringLiteral("obstacle"));
        item->setToolTip(tr("obstacle %1").arg(QString::fromStdString(o.def.name)));
    }

    // Source regions: a dotted outline in their own hue.
    for (const doc::Source& src : scene.sources) {
        bool round = true;
        const auto region = sourceRegion(src, &round);
        const bool selected = m_other == Selection{doc::ItemKind::Source, src.def.id};
        if (!region) {
            if (src.fromShape && m_paths.contains(*src.fromShape))
                drawShapeSource(src, selected);
            continue;
        }
        QPen pen(selected ? colours.selection : colours.source, selected ? 2.0 : 1.5);
        pen.setCosmetic(true);
        pen.setStyle(Qt::DotLine);
        QColor fill = colours.source;
        fill.setAlpha(selected ? 50 : 25);
        QGraphicsItem* item = round ? static_cast<QGraphicsItem*>(m_scene->addEllipse(*region, pen, fill))
                                    : m_scene->addRect(*region, pen, fill);
        item->setZValue(2);
        item->setData(0, QStringLiteral("source"));
        item->setToolTip(tr("source %1").arg(QString::fromStdString(src.def.name)));
    }

    // Handles of the selection (not while editing nodes: the node tool draws its own).
    if (m_tool == Tool::Nodes)
        return;
    QPen handlePen(colours.selection, 0);
    const auto addHandle = [&](QPointF at, bool round) {
        QGraphicsItem* item = round ? static_cast<QGraphicsItem*>(
                                          m_scene->addEllipse(QRectF(-5, -5, 10, 10), handlePen, pal.base()))
                                    : m_scene->addRect(QRectF(-4, -4, 8, 8), handlePen, pal.base());
        item->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        item->setPos(at);
        item->setZValue(11);
    };
    if (m_selected) {
        const QRectF b = selectedBounds();
        if (!b.isEmpty()) {
            QPen boxPen(colours.selection, 0);
            boxPen.setStyle(Qt::DashLine);
            m_scene->addRect(b, boxPen)->setZValue(9);
            const QPointF rotate = *handlePosition(Handle::Rotate);
            m_scene->addLine(QLineF(QPointF(b.center().x(), b.bottom()), rotate), boxPen)->setZValue(9);
            for (Handle h : {Handle::ScaleTopLeft, Handle::ScaleTopRight, Handle::ScaleBottomLeft,
                             Handle::ScaleBottomRight})
                addHandle(*handlePosition(h), false);
            addHandle(rotate, true);
        }
    } else if (m_other) {
        for (Handle h : {Handle::Center, Handle::Size})
            if (const auto at = handlePosition(h))
                addHandle(*at, h == Handle::Center);
    }
}

void Canvas::drawShapeSource(const doc::Source& src, bool selected)
{
    // The shape's outline, dashed in the source hue over the shape's own line: the shape
    // stays pickable by a click inside, the source by Alt+click (or the outliner).
    const Colors colours = colors();
    QPen pen(selected ? colours.selection : colours.source, selected ? 3.0 : 2.0);
    pen.setCosmetic(true);
    pen.setStyle(Qt::DashLine);
    QColor fill = colours.source;
    fill.setAlpha(selected ? 60 : 0);
    auto* item = m_scene->addPath(m_paths.value(*src.fromShape), pen, fill.alpha() ? QBrush(fill) : QBrush());
    item->setZValue(2);
    item->setData(0, QStringLiteral("source"));
    item->setToolTip(tr("source %1 (Alt+click to select it)").arg(QString::fromStdString(src.def.name)));
}

QRectF Canvas::selectedBounds() const
{
    QRectF bounds;
    for (std::uint32_t id : m_picked.ids())
        bounds = bounds.united(m_paths.value(id).boundingRect());
    return bounds;
}

std::optional<QPointF> Canvas::handlePosition(Handle handle) const
{
    const doc::Scene& scene = m_document->scene();
    if (m_selected) {
        const QRectF b = selectedBounds();
        if (b.isEmpty())
            return std::nullopt;
        // Scene y is up: QRectF::top() is the lowest y, bottom() the highest.
        switch (handle) {
        case Handle::ScaleTopLeft:
            return QPointF(b.left(), b.bottom());
        case Handle::ScaleTopRight:
            return QPointF(b.right(), b.bottom());
        case Handle::ScaleBottomLeft:
            return QPointF(b.left(), b.top());
        case Handle::ScaleBottomRight:
            return QPointF(b.right(), b.top());
        case Handle::Rotate:
            return QPointF(b.center().x(), b.bottom() + pixelsToUnits(kRotateHandlePx));
        default:
            return std::nullopt;
        }
    }
    if (!m_other || (handle != Handle::Center && handle != Handle::Size))
        return std::nullopt;
    if (m_other->kind == doc::ItemKind::Source) {
        const doc::Source* src = scene.findSource(m_other->id);
        bool round = true;
        const auto region = src ? sourceRegion(*src, &round) : std::nullopt;
        if (!region)
            return std::nullopt;
        if (handle == Handle::Center)
            return region->center();
        return round ? QPointF(region->right(), region->center().y()) : region->bottomRight();
    }
    if (m_other->kind == doc::ItemKind::Obstacle) {
        const doc::Obstacle* o = scene.findObstacle(m_other->id);
        if (!o || o->def.kind != sim::ObstacleKind::Circle)
            return std::nullopt;
        const QPointF c(o->def.center.x(), o->def.center.y());
        return handle == Handle::Center ? c : c + QPointF(o->def.radius, 0.0);
    }
    return std::nullopt;
}

std::optional<Canvas::Handle> Canvas::handleAt(QPoint widgetPos) const
{
    for (Handle h : {Handle::Rotate, Handle::ScaleTopLeft, Handle::ScaleTopRight, Handle::ScaleBottomLeft,
                     Handle::ScaleBottomRight, Handle::Size, Handle::Center}) {
        const auto at = handlePosition(h);
        if (!at)
            continue;
        const QPoint w = mapFromScene(*at);
        if (std::hypot(w.x() - widgetPos.x(), w.y() - widgetPos.y()) <= kGrabRadiusPx + 1.0)
            return h;
    }
    return std::nullopt;
}

bool Canvas::addSourceRegion(QRectF region, bool round)
{
    if (region.width() < pixelsToUnits(3) || (!round && region.height() < pixelsToUnits(3)))
        return false;
    doc::Source src;
    src.def.id = m_document->scene().nextId();
    src.def.name = (round ? tr("ball") : tr("box")).toStdString();
    src.def.shape = round ? sim::SourceShape::Ball : sim::SourceShape::Rectangle;
    src.def.center = sim::Vec3(region.center().x(), region.center().y(), 0.0);
    src.def.radius = region.width() / 2;
    src.def.halfExtents = sim::Vec3(region.width() / 2, region.height() / 2, 0.0);
    doc::applyBareSourceLook(src);
    push(new doc::AddSource(m_document, src));
    select(Selection{doc::ItemKind::Source, src.def.id});
    return true;
}

QString Canvas::stackMessage(const std::vector<Selection>& stack, const Selection& picked,
                             const QString& cycleKey) const
{
    const doc::Scene& scene = m_document->scene();
    QString what;
    std::string name;
    switch (picked.kind) {
    case doc::ItemKind::Shape:
        what = tr("shape");
        if (const doc::Shape* s = scene.findShape(picked.id))
            name = s->name;
        break;
    case doc::ItemKind::Source:
        what = tr("source");
        if (const doc::Source* s = scene.findSource(picked.id))
            name = s->def.name;
        break;
    case doc::ItemKind::Obstacle:
        what = tr("obstacle");
        if (const doc::Obstacle* o = scene.findObstacle(picked.id))
            name = o->def.name;
        break;
    default:
        break;
    }
    const auto at = std::find(stack.begin(), stack.end(), picked);
    const QString place = tr("%1 of %2 under the pointer \u2014 %3 \u201c%4\u201d")
                              .arg(at - stack.begin() + 1)
                              .arg(stack.size())
                              .arg(what, QString::fromStdString(name));
    return !cycleKey.isEmpty() ? tr("%1: %2").arg(cycleKey, place)
                               : tr("%1 (Alt+click or Ctrl+click: the next)").arg(place);
}

std::optional<Canvas::Selection> Canvas::itemAt(QPointF scenePos) const
{
    const std::vector<Selection> stack = itemsAt(scenePos);
    return stack.empty() ? std::nullopt : std::optional(stack.front());
}

std::vector<Canvas::Selection> Canvas::itemsAt(QPointF scenePos) const
{
    std::vector<Selection> stack;
    const doc::Scene& scene = m_document->scene();
    for (auto it = scene.shapes.rbegin(); it != scene.shapes.rend(); ++it) {
        const auto path = m_paths.constFind(it->id);
        if (path != m_paths.constEnd() && path->contains(scenePos))
            stack.push_back(Selection{doc::ItemKind::Shape, it->id});
    }
    for (auto it = scene.obstacles.rbegin(); it != scene.obstacles.rend(); ++it) {
        const sim::ObstacleDef& d = it->def;
        bool inside = false;
        if (d.kind == sim::ObstacleKind::Circle)
            inside = std::hypot(scenePos.x() - d.center.x(), scenePos.y() - d.center.y()) <= d.radius;
        else if (d.kind == sim::ObstacleKind::Sphere || d.kind == sim::ObstacleKind::Box)
            inside = solidOutline(d.center, d.radius, d.kind == sim::ObstacleKind::Box ? &d.halfExtents : nullptr)
                         .contains(scenePos);
        else if (it->fromShape)
            inside = m_paths.value(*it->fromShape).contains(scenePos);
        else
            inside = pathOf(d.shape).contains(scenePos);
        if (inside)
            stack.push_back(Selection{doc::ItemKind::Obstacle, d.id});
    }
    for (auto it = scene.sources.rbegin(); it != scene.sources.rend(); ++it) {
        bool round = true;
        const auto region = sourceRegion(*it, &round);
        bool inside = false;
        if (region)
            inside = round ? std::hypot(scenePos.x() - region->center().x(), scenePos.y() - region->center().y()) <=
                                 region->width() / 2
                           : region->contains(scenePos);
        else if (it->fromShape)
            inside = m_paths.value(*it->fromShape).contains(scenePos);
        if (inside)
            stack.push_back(Selection{doc::ItemKind::Source, it->def.id});
    }
    return stack;
}

void Canvas::pushSet(doc::ItemKind kind, std::uint32_t id, const doc::FieldInfo& field, const doc::FieldValue& value,
                     const QString& gestureText)
{
    try {
        m_gesture.push(new doc::SetField(m_document, kind, id, field, value, m_gesture.id()), gestureText);
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
    }
}

void Canvas::pushPlacement(std::uint32_t shapeId, const doc::Placement& placement, const QString& gestureText)
{
    const doc::Shape* shape = m_document->scene().findShape(shapeId);
    if (!shape)
        return;
    doc::Shape edited = *shape;
    edited.placement = placement;
    try {
        m_gesture.push(new doc::ReplaceItem(m_document, edited, gestureText, m_gesture.id()), gestureText);
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
    }
}

void Canvas::dragHandle(QPointF p, bool shift)
{
    if (!m_dragHandle)
        return;
    const QPointF c = m_pressCenter;
    if (m_selected) {
        // Placed point = R(rotation) * scale * u + offset. Scaling by k about c maps it to
        // R * (k scale) * u + c + k (offset - c); rotating by t about c to R(rotation + t) * scale * u
        // + c + R(t) (offset - c). Both keep the centre of the bounds where it was at the press, and
        // every selected shape turns or scales about that one centre (a group transform).
        if (m_pressPlacements.empty())
            return;
        const bool rotate = *m_dragHandle == Handle::Rotate;
        double k = 1.0;
        double turn = 0.0; // degrees
        if (rotate) {
            const double r0 = m_pressPlacements.front().second.rotationDegrees;
            const double a0 = std::atan2(m_pressScene.y() - c.y(), m_pressScene.x() - c.x());
            const double a1 = std::atan2(p.y() - c.y(), p.x() - c.x());
            double rotation = r0 + (a1 - a0) * 180.0 / std::numbers::pi;
            if (shift)
                rotation = std::round(rotation / kRotateSnapDegrees) * kRotateSnapDegrees;
            turn = rotation - r0;
        } else {
            const double r0 = std::hypot(m_pressScene.x() - c.x(), m_pressScene.y() - c.y());
            const double r1 = std::hypot(p.x() - c.x(), p.y() - c.y());
            if (!(r0 > 0.0))
                return;
            // One uniform scale: the aspect is always kept.
            k = std::max(r1 / r0, 1e-3);
            if (shift) // steps of 5% of the scale at the press
                k = std::max(0.05, std::round(k * 20.0) / 20.0);
        }
        const double t = turn * std::numbers::pi / 180.0;
        const bool several = m_pressPlacements.size() > 1;
        for (const auto& [id, p0] : m_pressPlacements) {
            const QPointF d(p0.offsetX - c.x(), p0.offsetY - c.y());
            doc::Placement placement = p0;
            QPointF o;
            if (rotate) {
                o = QPointF(c.x() + std::cos(t) * d.x() - std::sin(t) * d.y(),
                            c.y() + std::sin(t) * d.x() + std::cos(t) * d.y());
                placement.rotationDegrees = p0.rotationDegrees + turn;
            } else {
                o = c + k * d;
                placement.scale = p0.scale * k;
            }
            placement.offsetX = o.x();
            placement.offsetY = o.y();
            pushPlacement(id, placement, rotate ? (several ? tr("Rotate shapes") : tr("Rotate shape"))
                                                : (several ? tr("Scale shapes") : tr("Scale shape")));
        }
        return;
    }
    if (!m_other)
        return;
    const QString what = m_other->kind == doc::ItemKind::Source ? tr("source") : tr("obstacle");
    if (*m_dragHandle == Handle::Center) {
        moveSelection(p);
        return;
    }
    // Size handle: the radius, or the half extents of a rectangle source.
    const auto* source = m_pressItem ? std::get_if<doc::Source>(&*m_pressItem) : nullptr;
    if (source && source->def.shape == sim::SourceShape::Rectangle) {
        pushSet(m_other->kind, m_other->id, doc::source_fields::halfExtents.info,
                doc::Components{std::max(std::abs(p.x() - c.x()), 1e-4), std::max(std::abs(p.y() - c.y()), 1e-4),
                                source->def.halfExtents.z(), 0.0},
                tr("Resize %1").arg(what));
    } else {
        const doc::FieldInfo& radius =
            source ? doc::source_fields::radius.info : doc::obstacle_fields::radius.info;
        pushSet(m_other->kind, m_other->id, radius, std::max(std::hypot(p.x() - c.x(), p.y() - c.y()), 1e-4),
                tr("Resize %1").arg(what));
    }
}

void Canvas::moveSelection(QPointF p)
{
    if (!m_other || !m_pressItem)
        return;
    const QString what = m_other->kind == doc::ItemKind::Source ? tr("source") : tr("obstacle");
    const QPointF c = m_pressCenter + (p - m_pressScene);
    if (const auto* source = std::get_if<doc::Source>(&*m_pressItem))
        pushSet(m_other->kind, m_other->id, doc::source_fields::center.info,
                doc::Components{c.x(), c.y(), source->def.center.z(), 0.0}, tr("Move %1").arg(what));
    else
        pushSet(m_other->kind, m_other->id, doc::obstacle_fields::center.info, doc::Components{c.x(), c.y(), 0.0, 0.0},
                tr("Move %1").arg(what));
}

std::optional<std::uint32_t> Canvas::addSourceFromSelectedShape()
{
    if (!m_selected) {
        emit editRejected(tr("Select a shape first: the source emits from it."));
        return std::nullopt;
    }
    const doc::Scene& scene = m_document->scene();
    doc::Source src;
    src.def.id = scene.nextId();
    const doc::Shape* shape = scene.findShape(*m_selected);
    src.def.name = "from " + (shape ? shape->name : tr("shape").toStdString());
    src.def.shape = sim::SourceShape::Points;
    src.fromShape = *m_selected;
    doc::applyBareSourceLook(src, shapeArea(*m_selected));
    push(new doc::AddSource(m_document, src));
    return src.def.id;
}

std::optional<double> Canvas::shapeArea(std::uint32_t id) const
{
    const auto path = m_paths.constFind(id);
    if (path == m_paths.constEnd())
        return std::nullopt;
    // Counted on a grid over the outline's bounds, with the path's own fill rule: glyphs with
    // counters, SVG holes and drawn holes alike, to a percent or so, which is all a default needs.
    constexpr int kGrid = 96;
    const QRectF b = path->boundingRect();
    if (b.isEmpty())
        return std::nullopt;
    int inside = 0;
    for (int y = 0; y < kGrid; ++y)
        for (int x = 0; x < kGrid; ++x)
            inside += path->contains(QPointF(b.left() + (x + 0.5) * b.width() / kGrid,
                                             b.top() + (y + 0.5) * b.height() / kGrid))
                          ? 1
                          : 0;
    if (inside == 0)
        return std::nullopt;
    return b.width() * b.height() * inside / (kGrid * kGrid);
}

bool Canvas::addDensityAreaFromSelectedShape(std::uint32_t keyframe)
{
    const doc::Keyframe* k = m_document->scene().findKeyframe(keyframe);
    if (!m_selected || !k || k->kind != sim::KeyframeKind::Density) {
        emit editRejected(tr("Select a shape and a density keyframe first."));
        return false;
    }
    doc::Keyframe edited = *k;
    auto& areas = edited.density.areas;
    for (const doc::DensityArea& a : areas)
        if (a.shape == *m_selected) {
            emit editRejected(tr("The shape is already a target area of this keyframe."));
            return false;
        }
    // Equal shares: every area gets the same fraction of the selection.
    doc::DensityArea area;
    area.shape = *m_selected;
    areas.push_back(area);
    for (doc::DensityArea& a : areas) {
        a.count = 0;
        a.fraction = 1.0 / static_cast<double>(areas.size());
    }
    try {
        push(new doc::ReplaceItem(m_document, edited, tr("Add density area")));
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

std::optional<std::uint32_t> Canvas::addObstacleFromSelectedShape()
{
    if (!m_selected) {
        emit editRejected(tr("Select a shape first: it becomes the obstacle."));
        return std::nullopt;
    }
    const doc::Scene& scene = m_document->scene();
    doc::Obstacle o;
    o.def.id = scene.nextId();
    const doc::Shape* shape = scene.findShape(*m_selected);
    o.def.name = "obstacle " + (shape ? shape->name : std::string());
    o.def.kind = sim::ObstacleKind::Polygon;
    o.fromShape = *m_selected;
    push(new doc::AddObstacle(m_document, o));
    select(Selection{doc::ItemKind::Obstacle, o.def.id});
    return o.def.id;
}

void Canvas::updateBand(QPointF cursor)
{
    if (!m_bandStart)
        return;
    const QRectF band = QRectF(*m_bandStart, cursor).normalized();
    if (!m_bandItem) {
        QPen pen(palette().highlight().color(), 1.0);
        pen.setCosmetic(true);
        pen.setStyle(Qt::DashLine);
        QColor fill = palette().highlight().color();
        fill.setAlpha(30);
        m_bandItem = m_scene->addRect(band, pen, fill);
        m_bandItem->setZValue(20);
    } else {
        m_bandItem->setRect(band);
    }
}

void Canvas::createPathActions()
{
    const auto make = [this](const char* name, const QString& text, const QKeySequence& key) {
        auto* a = new QAction(text, this);
        a->setObjectName(QString::fromLatin1(name));
        a->setShortcut(key);
        m_pathActions.push_back(a);
        return a;
    };
    // Inkscape's keys for its Path menu.
    using Op = geometry::BooleanOp;
    connect(make("actionPathUnion", tr("&Union"), QKeySequence(Qt::CTRL | Qt::Key_Plus)), &QAction::triggered, this,
            [this] { combineSelected(Op::Union); });
    connect(make("actionPathDifference", tr("&Difference"), QKeySequence(Qt::CTRL | Qt::Key_Minus)),
            &QAction::triggered, this, [this] { combineSelected(Op::Difference); });
    connect(make("actionPathIntersection", tr("&Intersection"), QKeySequence(Qt::CTRL | Qt::Key_Asterisk)),
            &QAction::triggered, this, [this] { combineSelected(Op::Intersection); });
    connect(make("actionPathExclusion", tr("E&xclusion"), QKeySequence(Qt::CTRL | Qt::Key_AsciiCircum)),
            &QAction::triggered, this, [this] { combineSelected(Op::Exclusion); });
    auto* separator = new QAction(this);
    separator->setSeparator(true);
    m_pathActions.push_back(separator);
    connect(make("actionObjectToPath", tr("&Object to Path"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C)),
            &QAction::triggered, this, [this] { convertSelectedToPaths(); });

    const auto align = [this](const char* name, const QString& text, Alignment how) {
        auto* a = new QAction(text, this);
        a->setObjectName(QString::fromLatin1(name));
        connect(a, &QAction::triggered, this, [this, how] { alignSelected(how); });
        m_alignActions.push_back(a);
    };
    align("actionAlignLeft", tr("Align &Left Edges"), Alignment::Left);
    align("actionAlignCentre", tr("Align &Centres Horizontally"), Alignment::Centre);
    align("actionAlignRight", tr("Align &Right Edges"), Alignment::Right);
    align("actionAlignTop", tr("Align &Top Edges"), Alignment::Top);
    align("actionAlignMiddle", tr("Align Centres &Vertically"), Alignment::Middle);
    align("actionAlignBottom", tr("Align &Bottom Edges"), Alignment::Bottom);
    align("actionDistributeHorizontally", tr("Distribute &Horizontally"), Alignment::DistributeHorizontally);
    align("actionDistributeVertically", tr("Distribute V&ertically"), Alignment::DistributeVertically);
}

bool Canvas::alignSelected(Alignment how)
{
    std::vector<std::pair<std::uint32_t, QRectF>> boxes;
    for (std::uint32_t id : m_picked.ids())
        boxes.emplace_back(id, m_paths.value(id).boundingRect());
    const auto moves = alignmentMoves(boxes, how);
    if (moves.empty()) {
        emit message(m_picked.size() < 2 ? tr("Select two or more shapes to align (three to distribute).")
                                         : tr("Nothing to move: the shapes are lined up already."));
        return false;
    }
    auto macro = std::make_unique<doc::CommandList>(tr("Align shapes"));
    try {
        for (const auto& [id, d] : moves) {
            const doc::Shape* shape = m_document->scene().findShape(id);
            macro->add(std::make_unique<doc::SetField>(
                m_document, doc::ItemKind::Shape, id, doc::shape_fields::offset.info,
                doc::Components{shape->placement.offsetX + d.x(), shape->placement.offsetY + d.y(), 0.0, 0.0}));
        }
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
        return false;
    }
    push(macro.release());
    return true;
}

bool Canvas::combineSelected(geometry::BooleanOp op)
{
    try {
        QUndoCommand* command = booleanCommand(m_document, m_assetDir, m_picked.ids(), op);
        const std::uint32_t result = m_picked.ids().front();
        push(command);
        selectShape(result);
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

bool Canvas::convertSelectedToPaths()
{
    try {
        push(objectToPathCommand(m_document, m_assetDir, m_picked.ids()));
    } catch (const doc::DocumentError& e) {
        emit editRejected(QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

QMenu* Canvas::contextMenu() const
{
    return m_contextMenu.data();
}

void Canvas::contextMenuEvent(QContextMenuEvent* event)
{
    // A right-click on a shape outside the selection picks it first, as in vector editors.
    const QPointF p = mapToScene(event->pos());
    if (const auto shape = shapeAt(p); shape && !m_picked.contains(*shape))
        selectShape(shape);
    if (m_contextMenu)
        m_contextMenu->deleteLater();
    m_contextMenu = new QMenu(this);
    m_contextMenu->setAttribute(Qt::WA_DeleteOnClose);
    m_contextMenu->addActions(m_pathActions);
    m_contextMenu->addSeparator();
    m_contextMenu->addMenu(tr("&Align and Distribute"))->addActions(m_alignActions);
    m_contextMenu->popup(event->globalPos());
    event->accept();
}

} // namespace ks::ui
