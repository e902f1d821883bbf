#pragma once

#include "document/change_event.h"
#include "document/document.h"
#include "document/fields/field.h"
#include "document/scene.h"
#include "canvas_tools/canvas_tool.h"
#include "canvas_tools/shape_alignment.h"
#include "canvas_tools/shape_selection.h"
#include "light_gizmos.h"
#include "geometry/path_booleans.h"
#include "canvas_tools/freehand_tool.h"
#include "canvas_tools/snapper.h"
#include "undo_gesture.h"

#include <QDir>
#include <QFont>
#include <QGraphicsView>
#include <QHash>
#include <QPainterPath>
#include <QPointer>
#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QContextMenuEvent;
class QGraphicsPathItem;
class QMenu;
class QGraphicsRectItem;
class QUndoCommand;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The drawing plane (scene units, y up): shows the frame rectangle, every shape, the source
/// regions (ball/disk circles, rectangles), the obstacles (hatched) and the target areas of the
/// focused density keyframe, and edits them through document commands, one undo step per drag.
/// Tools: select/move (drag a shape, a source region or an obstacle; the selected shape has corner
/// handles that scale about its centre and a handle above it that rotates, Shift in 15° steps; a
/// selected source or circle obstacle has a centre and a size handle; Alt+wheel scales, Shift+wheel
/// rotates the selection; drag a vertex of a drawn shape; double-click an edge inserts a vertex;
/// Delete removes the vertex under the cursor or the selected item), polygon (click vertices, close
/// on the first vertex or Enter; with Shift held at the close, a polygon inside the selected drawn
/// shape becomes a hole), rectangle, ellipse, text, obstacle (drag a circle from its centre), ball
/// source (drag from its centre), box source (drag its rectangle). A source that emits from a shape
/// is drawn as that shape's outline in the source hue; Alt+click picks the next item under the
/// cursor (the source under its shape; Ctrl+click too, where the window manager takes Alt+click).
/// The selection wins over what is drawn on top of it: its handles first, then its body (a press
/// that never becomes a drag picks the topmost item). The one-shot tools (text, obstacle, ball and
/// box source) hand back to Select after placing, unless Shift is held; Escape always does.
/// Drawn shapes are Bézier paths, drawn as curves. The pen and node tools are classes of their own
/// (canvas_tools/); while one is active the canvas hands it the mouse and key events and draws its
/// overlay (the ToolHost it implements is all a tool sees of the canvas). So is the freehand tool.
/// Snapping goes through one Snapper (grid, other shapes' nodes, the frame, guides dragged from
/// the CanvasRulers in the viewport margins); the pen, node, rectangle, ellipse and freehand tools
/// all ask it (ToolHost::snapped).
class Canvas : public QGraphicsView, private ToolHost
{
    Q_OBJECT
public:
    enum class Tool
    {
        Select,
        Polygon,
        Rectangle,
        Ellipse,
        Text,
        Obstacle,
        SourceBall, ///< drag from the centre: a ball source of that radius
        SourceBox,  ///< drag a rectangle: a box (flat rectangle) source filling it
        Pen,        ///< Bézier pen (canvas_tools/pen_tool.h)
        Nodes,      ///< node editing of the selected drawn shape (canvas_tools/node_tool.h)
        Freehand,   ///< freehand strokes (canvas_tools/freehand_tool.h)
    };
    /// What the select tool picked: a shape, a source region or an obstacle.
    struct Selection
    {
        doc::ItemKind kind = doc::ItemKind::Shape;
        std::uint32_t id = 0;
        friend bool operator==(const Selection&, const Selection&) = default;
    };
    /// The handles of the selection, in scene units (tests drag them).
    enum class Handle
    {
        ScaleTopLeft,
        ScaleTopRight,
        ScaleBottomLeft,
        ScaleBottomRight,
        Rotate,
        Center, ///< source region / circle obstacle: move
        Size,   ///< source region / circle obstacle: radius or half extents
    };

    explicit Canvas(doc::Document* document, QWidget* parent = nullptr);

    void setTool(Tool tool);
    Tool tool() const { return m_tool; }
    /// The active tool object of the pen and node tools (nullptr for the others).
    CanvasTool* activeTool() const { return m_activeTool.get(); }
    /// What the text tool places: the string, a system font family and the cap height in scene units.
    void setTextOptions(const QString& text, const QString& family, double size);
    /// What the freehand tool makes of a stroke (its width, fit tolerance, smoothing).
    void setFreehandOptions(const FreehandOptions& options);
    const FreehandOptions& freehandOptions() const { return m_freehand; }
    /// Corner radius of the rectangle tool, scene units: above 0 the corners are exact circular
    /// arcs (geometry::roundedRectPath), clamped to half the shorter side.
    void setCornerRadius(double radius) { m_cornerRadius = std::max(0.0, radius); }
    double cornerRadius() const { return m_cornerRadius; }
    /// Snapping of the drawing tools to the grid, nodes, the frame and guides (Snapper); the grid
    /// is drawn while it is on.
    void setSnapping(bool on);
    bool snapping() const { return m_snapper.enabled(); }
    const Snapper& snapper() const { return m_snapper; }
    void setGridSpacing(double spacing);
    /// Guides (view state, not saved: see Snapper's Guide). A preview is drawn while a guide is
    /// being dragged from a ruler.
    void addGuide(const Guide& guide);
    void clearGuides(Qt::Orientation orientation);
    void removeGuide(std::size_t index);
    void setGuidePreview(std::optional<Guide> guide);
    /// Folder that relative assets resolve against (the document's, or the examples').
    void setAssetDir(const QDir& dir);

    /// The primary selected shape (the first picked; its handles, the inspector's).
    std::optional<std::uint32_t> selectedShape() const { return m_selected; }
    void selectShape(std::optional<std::uint32_t> id);
    /// Every selected shape, the primary first, then in the order they were picked (Shift+click,
    /// the rubber band in document order).
    const std::vector<std::uint32_t>& selectedShapes() const { return m_picked.ids(); }
    void selectShapes(const std::vector<std::uint32_t>& ids);
    /// The Path menu's actions (Union, Difference, Intersection, Exclusion, Object to Path), also
    /// the right-click menu's; the window puts them in its menu bar.
    QList<QAction*> pathActions() const { return m_pathActions; }
    /// Align and distribute the selected shapes (a submenu of Path and of the right-click menu).
    QList<QAction*> alignActions() const { return m_alignActions; }
    /// Lines the selected shapes up (or spaces them evenly), one undo step; false when nothing moves.
    bool alignSelected(Alignment how);
    /// The right-click menu while it is open (tests click its actions), else nullptr.
    QMenu* contextMenu() const;
    /// Path > Union / Difference / ... on the selected shapes, one undo step; false (editRejected)
    /// when it cannot apply.
    bool combineSelected(geometry::BooleanOp op);
    /// Path > Object to Path on the selected shapes, one undo step.
    bool convertSelectedToPaths();
    std::optional<Selection> selection() const;
    /// Selects a source region, an obstacle or a shape (nothing: clears the selection).
    void select(std::optional<Selection> item);
    /// Where a handle of the current selection is (scene units), if it has that handle.
    std::optional<QPointF> handlePosition(Handle handle) const;
    /// The density keyframe whose target areas are outlined (nothing: none).
    void setFocusKeyframe(std::optional<std::uint32_t> id);
    /// Adds a source that emits from the selected shape (Points, one particle per sample); its id.
    std::optional<std::uint32_t> addSourceFromSelectedShape();
    /// Adds the selected shape as a target area of density keyframe `keyframe`.
    bool addDensityAreaFromSelectedShape(std::uint32_t keyframe);
    /// The area shape `id` covers as placed (square scene units, measured on its outline); nothing
    /// for an unknown or empty shape.
    std::optional<double> shapeArea(std::uint32_t id) const;
    /// Makes the selected shape a polygon obstacle; its id.
    std::optional<std::uint32_t> addObstacleFromSelectedShape();
    /// Colours the canvas draws with, derived from the widget palette (light and dark read alike).
    struct Colors
    {
        QColor background, frame, shapeFill, shapeLine, selection, source, obstacle, densityArea;
    };
    Colors colors() const;
    /// Sampled destinations and the lines from each particle to its destination (scene units).
    void setDestinations(const std::vector<QPointF>& from, const std::vector<QPointF>& to);
    void setDestinationsVisible(bool visible);
    bool destinationsVisible() const { return m_showDestinations; }
    /// The look's lights as draggable gizmos (View > Light Gizmos; LightGizmos).
    void setLightGizmosVisible(bool visible);
    const LightGizmos& lightGizmos() const { return m_lightGizmos; }

    /// Scene point (y up) under a widget pixel, and back: what tests click on.
    QPointF toScene(QPoint widgetPos) const;
    QPoint toWidget(QPointF scenePoint) const;
    /// Frames the document's view rectangle.
    void fitFrame();
    /// Adds an SVG or image shape from `path`, fitted into the middle 80% of the frame; returns
    /// its id, or nothing (with editRejected) when the importer refuses the file.
    std::optional<std::uint32_t> importFile(doc::ShapeOrigin origin, const QString& path);

signals:
    void shapeSelected(std::optional<std::uint32_t> id);
    /// A source region or an obstacle was picked (shapes come with shapeSelected).
    void itemSelected(ks::doc::ItemKind kind, std::uint32_t id);
    /// A command could not be applied (e.g. an invalid polygon); the message names the field.
    void editRejected(const QString& message);
    /// The tool changed (a one-shot tool handing back to Select, Escape, setTool).
    void toolChanged(ks::ui::Canvas::Tool tool);
    /// Something the status bar should say: which of the items under the pointer Alt+click picked,
    /// a tool going back to Select.
    void message(const QString& text);
    /// An imported file was added with what its importer left out (SVG notes: embedded pictures
    /// ignored, area cut off at the viewBox, ...), one line each; not sent when there are none.
    void importNoted(const QString& file, const QStringList& notes);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    bool event(QEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;

private:
    struct VertexRef
    {
        int path = -1;
        int node = -1;
    };
    // ToolHost
    doc::Document* document() const override { return m_document; }
    QPointF sceneAt(QPointF widgetPos) const override;
    QPointF widgetAt(QPointF scenePos) const override;
    double unitsPerPixel() const override { return pixelsToUnits(1.0); }
    std::optional<std::uint32_t> selectedShapeId() const override { return m_selected; }
    void selectShapeId(std::optional<std::uint32_t> id) override { selectShape(id); }
    std::optional<std::uint32_t> shapeUnder(QPointF scenePos) const override { return shapeAt(scenePos); }
    QTransform placementTransform(std::uint32_t shapeId) const override { return placementOf(shapeId); }
    bool pushCommand(QUndoCommand* command) override;
    void reject(const QString& text) override { emit editRejected(text); }
    void say(const QString& text) override { emit message(text); }
    void overlayChanged() override;
    void toolFinished() override { setTool(Tool::Select); }
    QPalette toolPalette() const override { return palette(); }
    QPointF snapped(QPointF scenePos, std::optional<std::uint32_t> exceptShape) const override;

    void rebuild();
    void repick();
    void onChanged(const doc::ChangeEvent& event);
    void finishPolygon(bool asHole);
    /// After a one-shot tool (text, obstacle, ball and box source) placed `what`: back to Select
    /// unless Shift is held.
    void finishOneShot(Qt::KeyboardModifiers modifiers, const QString& what);
    void cancelDraft();
    void updateDraft(QPointF cursor);
    void addDrawnShape(const std::vector<QPointF>& points, const QString& name);
    void addDrawnPath(const geometry::BezierPath& path, const QString& name);
    bool push(QUndoCommand* command);
    std::optional<std::uint32_t> shapeAt(QPointF scenePos) const;
    std::optional<Selection> itemAt(QPointF scenePos) const;
    /// Everything under the point, topmost first (shapes, obstacles, sources).
    std::vector<Selection> itemsAt(QPointF scenePos) const;
    /// "Alt+click: 2 of 3 under the pointer — source “ball”" (cycleKey "Alt+click"), or, for a
    /// plain click (cycleKey empty), where the pick is and how to get the next.
    QString stackMessage(const std::vector<Selection>& stack, const Selection& picked, const QString& cycleKey) const;
    bool addSourceRegion(QRectF region, bool round);
    void drawShapeSource(const doc::Source& src, bool selected);
    std::optional<Handle> handleAt(QPoint widgetPos) const;
    void dragHandle(QPointF scenePos, bool shift);
    void moveSelection(QPointF scenePos);
    void pushPlacement(std::uint32_t shapeId, const doc::Placement& placement, const QString& gestureText);
    /// Picks these shapes (the first primary), clearing any source or obstacle pick.
    void pickShapes(const ShapeSelection& picked);
    void createPathActions();
    void updateBand(QPointF cursor);
    void pushSet(doc::ItemKind kind, std::uint32_t id, const doc::FieldInfo& field, const doc::FieldValue& value,
                 const QString& gestureText);
    QRectF selectedBounds() const;
    void drawRegions(const QPalette& pal);
    std::optional<VertexRef> vertexAt(QPointF scenePos) const;
    /// Shape-local (before placement) <-> scene, for drawn shapes with no fit rectangle.
    QTransform placementOf(std::uint32_t shapeId) const;
    double pixelsToUnits(double pixels) const;

    doc::Document* m_document;
    QGraphicsScene* m_scene;
    QDir m_assetDir;
    Tool m_tool = Tool::Select;
    QString m_text = QStringLiteral("Howdy");
    QString m_family = QStringLiteral("DejaVu Sans");
    double m_textSize = 0.6;

    std::optional<std::uint32_t> m_selected; // == m_picked.primary()
    ShapeSelection m_picked;
    /// Rubber band of the select tool: where the press on empty canvas was, and its rectangle.
    std::optional<QPointF> m_bandStart;
    QGraphicsRectItem* m_bandItem = nullptr;
    /// The offsets of the moved shapes at the press (the selection, or the one shape dragged).
    std::vector<std::pair<std::uint32_t, QPointF>> m_moveFrom;
    /// The placements of the selected shapes at a scale/rotate handle's press.
    std::vector<std::pair<std::uint32_t, doc::Placement>> m_pressPlacements;
    QList<QAction*> m_pathActions;
    QList<QAction*> m_alignActions;
    QPointer<QMenu> m_contextMenu;
    QHash<std::uint32_t, QPainterPath> m_paths; // placed outline of each shape, scene units

    std::vector<QPointF> m_draft; // polygon tool vertices so far
    QGraphicsPathItem* m_draftItem = nullptr;
    std::optional<QPointF> m_dragStart;
    QPointF m_lastDrag;
    std::optional<VertexRef> m_dragVertex;
    bool m_movingShape = false;
    std::optional<Selection> m_other; // selected source region or obstacle (m_selected is empty then)
    // A press on the selection under another item: the topmost item, picked on release unless the
    // pointer moved far enough to make it a drag of the selection.
    std::optional<Selection> m_pendingPick;
    QPoint m_pressPos; // widget pixel of the last Select press
    std::optional<std::uint32_t> m_focusKeyframe;
    std::optional<Handle> m_dragHandle;
    QPointF m_pressScene;
    QPointF m_pressCenter; // bounds centre of the selection at the press
    std::optional<doc::Item> m_pressItem; // the dragged item as it was at the press
    UndoGesture m_gesture;

    FreehandOptions m_freehand;
    double m_cornerRadius = 0.0;
    Snapper m_snapper;
    std::optional<Guide> m_guidePreview;
    mutable std::optional<QPointF> m_snapHint; // the last snap onto a node, the frame or a guide

    std::unique_ptr<CanvasTool> m_activeTool;
    std::vector<QGraphicsItem*> m_overlay; // the active tool's items in the scene

    bool m_showDestinations = false;
    LightGizmos m_lightGizmos;
    std::vector<QPointF> m_destFrom, m_destTo;
};

} // namespace ks::ui
