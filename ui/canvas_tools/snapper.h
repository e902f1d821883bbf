#pragma once

#include "document/scene.h"

#include <QPointF>
#include <QTransform>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace ks::ui {

/// A guide dragged from a ruler: a vertical line at x = position or a horizontal one at
/// y = position, scene units. Guides belong to the view (the canvas), not to the document: they
/// are drawing aids of one editing session, like the zoom, and never change what a file renders.
struct Guide
{
    Qt::Orientation orientation = Qt::Horizontal;
    double position = 0.0;
    bool operator==(const Guide&) const = default;
};

/// The one place the drawing tools snap through (pen, node editing, rectangle, ellipse,
/// freehand). While enabled, a point goes, in this order of preference:
///   1. onto the nearest node of another drawn shape, or the export frame's corners or centre,
///      within the snap radius (both coordinates);
///   2. otherwise, each coordinate on its own, onto the nearest guide or frame edge or centre line
///      within the radius;
///   3. otherwise onto the grid (multiples of the grid spacing): with snapping on, a point always
///      lands on something.
class Snapper
{
public:
    enum class Kind
    {
        None,
        Grid,
        Node,
        Frame,
        Guide,
    };
    struct Result
    {
        QPointF point;
        Kind x = Kind::None; ///< what the x coordinate snapped to
        Kind y = Kind::None;
    };
    /// Shape-local to scene for a drawn shape (the canvas's placement).
    using PlacementOf = std::function<QTransform(std::uint32_t)>;

    /// Snap radius in screen pixels.
    static constexpr double kRadiusPx = 8.0;

    bool enabled() const { return m_enabled; }
    void setEnabled(bool on) { m_enabled = on; }
    /// Grid spacing, scene units (default a tenth of a unit: twenty cells up the default frame).
    double gridSpacing() const { return m_grid; }
    void setGridSpacing(double spacing);

    const std::vector<Guide>& guides() const { return m_guides; }
    void addGuide(const Guide& guide) { m_guides.push_back(guide); }
    void clearGuides(Qt::Orientation orientation);
    void removeGuide(std::size_t index);

    /// `p` snapped within `radius` scene units; the nodes of `exceptShape` (the shape being
    /// edited) are not targets. With snapping off, `p` itself.
    Result snap(QPointF p, const doc::Scene& scene, const PlacementOf& placement, double radius,
                std::optional<std::uint32_t> exceptShape = std::nullopt) const;

private:
    bool m_enabled = false;
    double m_grid = 0.1;
    std::vector<Guide> m_guides;
};

} // namespace ks::ui
