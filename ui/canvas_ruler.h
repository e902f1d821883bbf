#pragma once

#include <QPointer>
#include <QWidget>

#include <optional>

namespace ks::ui {

class Canvas;

/// A thin ruler along the top (Qt::Horizontal) or left (Qt::Vertical) edge of the canvas, in
/// scene units with ticks at 1, 2 or 5 times a power of ten, at least kMinTickPx apart. Dragging
/// out of it onto the canvas places a guide (a horizontal one from the top ruler, a vertical one
/// from the left, as in Inkscape); released back over the ruler, nothing. A right-click clears
/// the guides of its orientation. With Select, a guide on the canvas is dragged to move it, or
/// back onto a ruler to remove it (a press within kGrabPx of it; the guide wins over the shapes
/// under it, as in Inkscape). It sits in the canvas's viewport margin and follows the view.
class CanvasRuler : public QWidget
{
    Q_OBJECT
public:
    static constexpr int kThickness = 18;
    static constexpr int kMinTickPx = 60;
    static constexpr int kGrabPx = 3;

    CanvasRuler(Canvas* canvas, Qt::Orientation orientation);
    Qt::Orientation orientation() const { return m_orientation; }
    /// The scene step between labelled ticks at `unitsPerPixel` (1, 2 or 5 times 10^k).
    static double tickStep(double unitsPerPixel);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void place();
    /// A placed guide grabbed on the canvas (Select tool): the viewport's mouse events while moving it.
    bool moveGuide(QEvent* event);
    /// The guide the pointer at `globalPos` would place (nothing: not over the canvas's viewport).
    std::optional<double> guideAt(QPointF globalPos) const;

    QPointer<Canvas> m_canvas;
    Qt::Orientation m_orientation;
    bool m_dragging = false; // a new guide out of the ruler, or a placed one being moved
};

} // namespace ks::ui
