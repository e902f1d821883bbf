#pragma once

#include "document/change_event.h"
#include "document/scene.h"

#include <QDir>
#include <QFont>
#include <QGraphicsView>
#include <QHash>
#include <QPainterPath>
#include <QPointer>
#include <optional>
#include <vector>

class QGraphicsPathItem;
class QGraphicsRectItem;
class QUndoCommand;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The drawing plane (scene units, y up): shows the frame rectangle and every shape of the
/// document, and creates and edits shapes through document commands.
/// Tools: select/move (drag a shape; Alt+wheel scales, Shift+wheel rotates the selection; drag a
/// vertex of a drawn shape; double-click an edge inserts a vertex; Delete removes the vertex under
/// the cursor), polygon (click vertices, close on the first vertex or Enter; with Shift held at
/// the close, a polygon inside the selected drawn shape becomes a hole), rectangle, ellipse, text.
class Canvas : public QGraphicsView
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
    };

    explicit Canvas(doc::Document* document, QWidget* parent = nullptr);

    void setTool(Tool tool);
    Tool tool() const { return m_tool; }
    /// What the text tool places: the string, a system font family and the cap height in scene units.
    void setTextOptions(const QString& text, const QString& family, double size);
    /// Folder that relative assets resolve against (the document's, or the examples').
    void setAssetDir(const QDir& dir);

    std::optional<std::uint32_t> selectedShape() const { return m_selected; }
    void selectShape(std::optional<std::uint32_t> id);
    /// Sampled destinations and the lines from each particle to its destination (scene units).
    void setDestinations(const std::vector<QPointF>& from, const std::vector<QPointF>& to);
    void setDestinationsVisible(bool visible);
    bool destinationsVisible() const { return m_showDestinations; }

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
    /// A command could not be applied (e.g. an invalid polygon); the message names the field.
    void editRejected(const QString& message);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    struct VertexRef
    {
        int part = -1;
        int ring = -1; // 0 = outer, h + 1 = hole h
        int vertex = -1;
    };
    void rebuild();
    void onChanged(const doc::ChangeEvent& event);
    void finishPolygon(bool asHole);
    void cancelDraft();
    void updateDraft(QPointF cursor);
    void addDrawnShape(const std::vector<QPointF>& points, const QString& name);
    bool push(QUndoCommand* command);
    std::optional<std::uint32_t> shapeAt(QPointF scenePos) const;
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

    std::optional<std::uint32_t> m_selected;
    QHash<std::uint32_t, QPainterPath> m_paths; // placed outline of each shape, scene units

    std::vector<QPointF> m_draft; // polygon tool vertices so far
    QGraphicsPathItem* m_draftItem = nullptr;
    std::optional<QPointF> m_dragStart;
    QPointF m_lastDrag;
    std::optional<VertexRef> m_dragVertex;
    bool m_movingShape = false;
    QPointF m_moveTotal;
    QPointF m_offsetAtPress;

    bool m_showDestinations = false;
    std::vector<QPointF> m_destFrom, m_destTo;
};

} // namespace ks::ui
