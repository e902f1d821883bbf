#pragma once

#include "render/lights.h"

#include <QPointF>
#include <QString>
#include <cstddef>
#include <optional>

class QPainter;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The volumetric look's lights (settings.look.lights) on the canvas, the z = 0 drawing plane: a
/// point light as a bulb at its position's (x, y), a directional light as an arrow showing the way
/// its light travels, coming in from outside the view rectangle toward its centre. Dragging a bulb
/// moves the light's x and y (z kept); dragging an arrow's head turns its direction in the canvas
/// plane (its z kept, the direction of unit length). The document changes once, on release: one
/// doc::ChangeLights undo step per drag.
class LightGizmos
{
public:
    explicit LightGizmos(doc::Document* document) : m_document(document) {}

    void setVisible(bool visible) { m_visible = visible; }
    bool visible() const { return m_visible; }

    /// Light `index`'s handle in scene units (the bulb, the arrow's head), as drawn now; empty when
    /// it has none (no such light, gizmos hidden, a directional light along z).
    std::optional<QPointF> handle(std::size_t index) const;
    /// A directional light's arrow tail (the point it turns about).
    std::optional<QPointF> arrowTail(std::size_t index) const;

    /// Draws the gizmos in scene units; `unitsPerPixel` keeps them the same size on screen.
    void draw(QPainter& painter, double unitsPerPixel) const;

    /// A left press at `scene`: true when it grabbed a gizmo (the canvas does nothing else with it).
    bool press(QPointF scene, double unitsPerPixel);
    bool dragging() const { return m_drag.has_value(); }
    /// The drag follows the pointer (drawn, the document not yet changed).
    void move(QPointF scene);
    /// Ends the drag: the moved light is pushed as one undo step. Returns the refusal in words
    /// (empty when the document took it or nothing moved).
    QString release(QPointF scene);
    void cancel() { m_drag.reset(); }

    /// The handle's grab radius and the bulb's radius, in pixels.
    static constexpr double kGrabPx = 10.0;
    /// A directional arrow's length as a fraction of the view height.
    static constexpr double kArrowLength = 0.22;

private:
    struct Drag
    {
        std::size_t index = 0;
        render::Light before;
        QPointF pressed;
        QPointF tail; // a directional light's, fixed while it turns
        render::Light now;
    };
    /// The light as drawn: the dragged one follows the pointer.
    render::Light shown(std::size_t index) const;
    std::optional<QPointF> handleOf(const render::Light& light, std::optional<QPointF> fixedTail) const;
    std::optional<QPointF> tailOf(const render::Light& light) const;
    render::Light dragged(QPointF scene) const;

    doc::Document* m_document;
    bool m_visible = true;
    std::optional<Drag> m_drag;
};

} // namespace ks::ui
