#pragma once

#include "canvas_tools/canvas_tool.h"
#include "geometry/bezier_path.h"

#include <QPoint>

namespace ks::ui {

/// The Bézier pen (Illustrator / Inkscape conventions): a click places a corner node; a drag
/// places a smooth node whose out handle follows the pointer and whose in handle mirrors it; Alt
/// held while dragging moves the out handle alone (a broken handle, a cusp); Shift keeps a new
/// node, or a handle, on 45° steps from the previous node (its node). A click on the first node
/// closes the path (a drag there shapes its in handle, with Alt leaving its out handle as it was);
/// Enter or a double-click finishes an open path; Backspace takes the last node back; Escape
/// drops the path (a second Escape goes back to Select). Finishing is one undo step: a new drawn
/// shape with the path, nonzero fill, in scene units, selected.
class PenTool : public CanvasTool
{
public:
    explicit PenTool(ToolHost& host) : CanvasTool(host) {}

    bool mousePress(QMouseEvent* event) override;
    bool mouseMove(QMouseEvent* event) override;
    bool mouseRelease(QMouseEvent* event) override;
    bool mouseDoubleClick(QMouseEvent* event) override;
    bool keyPress(QKeyEvent* event) override;
    bool wantsKey(const QKeyEvent* event) const override;
    void drawOverlay(QGraphicsScene* scene) override;
    void cancel() override;

    /// The path drawn so far (tests look at it).
    const geometry::BezierPath& draft() const { return m_path; }

private:
    enum class Drag { None, NewNode, Closing };
    void finish(bool closed);
    /// `p` moved onto the nearest 45° ray from `from`.
    static QPointF constrained(QPointF from, QPointF p);

    geometry::BezierPath m_path; // open while drawing, scene units
    Drag m_drag = Drag::None;
    QPoint m_pressPos;
    bool m_dragged = false;
    QPointF m_cursor;
    bool m_hasCursor = false;
};

} // namespace ks::ui
