#pragma once

#include "canvas_tools/canvas_tool.h"
#include "geometry/bezier_path.h"

#include <QPointF>

#include <vector>

class QPainterPath;

namespace ks::ui {

/// What the freehand tool makes of a stroke (set from the Draw toolbar).
struct FreehandOptions
{
    /// Width of an open stroke, scene units: its outline is the filled shape.
    double width = 0.05;
    /// How far the fitted curve may stray from the (smoothed) stroke, in screen pixels: the fit is
    /// as fine as the hand that drew it, whatever the zoom.
    double tolerancePx = 2.0;
    /// Rounds of smoothing before the fit (geometry::smoothStroke).
    int smoothing = 2;
};

/// Freehand drawing (Inkscape's pencil, Glaxnimate's freehand tool): press and drag to draw; on
/// release the stroke is smoothed, simplified (CGAL's Polyline_simplification_2) and fitted with
/// few cubic Bézier segments (geometry::fitStroke). A stroke that ends near its start (or is
/// released with Shift held) is closed: a region. Otherwise it is a stroke of the set width with
/// round caps and joins, whose outline (Qt's QPainterPathStroker, filled nonzero) is the shape.
/// The start and end of the stroke snap (ToolHost::snapped). One undo step: a new drawn shape,
/// selected. Escape drops a stroke being drawn (a second Escape goes back to Select).
class FreehandTool : public CanvasTool
{
public:
    FreehandTool(ToolHost& host, const FreehandOptions& options) : CanvasTool(host), m_options(options) {}

    bool mousePress(QMouseEvent* event) override;
    bool mouseMove(QMouseEvent* event) override;
    bool mouseRelease(QMouseEvent* event) override;
    bool mouseDoubleClick(QMouseEvent* event) override;
    bool keyPress(QKeyEvent* event) override;
    bool wantsKey(const QKeyEvent* event) const override;
    void drawOverlay(QGraphicsScene* scene) override;
    void cancel() override;

    /// The stroke drawn so far, scene units (tests look at it).
    const std::vector<QPointF>& stroke() const { return m_stroke; }

    /// The area covered by `centre` drawn `width` wide with round caps and joins, as closed Bézier
    /// paths filled nonzero (the stroker's outline: curves stay curves).
    static geometry::BezierShape strokeOutline(const geometry::BezierPath& centre, double width);
    /// A QPainterPath's subpaths as closed Bézier paths (lines as corner segments, cubics as
    /// cubics), with its fill rule.
    static geometry::BezierShape fromPainterPath(const QPainterPath& path);

private:
    void finish(bool forceClosed);

    FreehandOptions m_options;
    std::vector<QPointF> m_stroke; // scene units
    QPointF m_lastWidget;          // where the last point was taken, widget pixels
    bool m_drawing = false;
};

} // namespace ks::ui
