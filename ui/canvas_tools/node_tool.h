#pragma once

#include "canvas_tools/canvas_tool.h"
#include "document/scene.h"
#include "undo_gesture.h"

#include <QPoint>
#include <QRectF>

#include <optional>
#include <set>
#include <utility>

namespace ks::ui {

/// Node editing on the selected drawn shape (Inkscape's node tool): click a node to select it
/// (Shift adds or removes), drag on empty canvas for a rubber band (Shift adds); drag selected
/// nodes to move them with their handles, drag a handle to bend a segment (a smooth node keeps its
/// handles in line, Alt breaks them); double-click on a segment inserts a node exactly there (de
/// Casteljau, the curve unchanged); Delete or Backspace removes the selected nodes; S makes them
/// smooth, C makes them corners; Shift+B opens a closed path at the selected node, Shift+J closes
/// an open one (Inkscape's Break and Join); Escape clears the node selection, then goes back to Select. A
/// click on another shape selects it. Every gesture is one undo step.
class NodeTool : public CanvasTool
{
public:
    explicit NodeTool(ToolHost& host);

    bool mousePress(QMouseEvent* event) override;
    bool mouseMove(QMouseEvent* event) override;
    bool mouseRelease(QMouseEvent* event) override;
    bool mouseDoubleClick(QMouseEvent* event) override;
    bool keyPress(QKeyEvent* event) override;
    bool wantsKey(const QKeyEvent* event) const override;
    void drawOverlay(QGraphicsScene* scene) override;
    void cancel() override;

    using NodeRef = std::pair<int, int>; ///< path index, node index
    const std::set<NodeRef>& selectedNodes() const { return m_nodes; }

private:
    enum class Side { In, Out };
    enum class Drag { None, Nodes, Handle, Band };
    /// The selected shape when it is drawn (else nothing).
    const doc::Shape* shape() const;
    std::optional<NodeRef> nodeAt(QPointF widgetPos) const;
    std::optional<std::pair<NodeRef, Side>> handleAt(QPointF widgetPos) const;
    QPointF toLocal(QPointF scenePos) const;
    void replace(const doc::Shape& edited, const QString& text, bool gesture);
    void removeSelected();
    void setSmooth(bool smooth);
    /// Shift+B opens (breaks) each closed path at its first selected node, the curve unchanged;
    /// Shift+J closes (joins) the open paths of the selected nodes, merging ends on one point.
    void breakOrJoin(bool join);

    std::set<NodeRef> m_nodes;
    Drag m_drag = Drag::None;
    std::optional<doc::Shape> m_before; // the shape at the press
    QPointF m_pressLocal;
    QPointF m_pressScene;
    QPoint m_pressPos;
    NodeRef m_handleNode{-1, -1};
    Side m_handleSide = Side::Out;
    bool m_handleSmooth = false;
    QRectF m_band; // scene units
    bool m_bandAdds = false;
    UndoGesture m_gesture;
};

} // namespace ks::ui
