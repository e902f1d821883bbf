#pragma once

#include "render/camera.h"

#include <QPointF>
#include <QRectF>
#include <QSize>

namespace ks::ui {

/// The viewport's 2D camera: which scene point sits at the centre and how many scene units fit the
/// view height. Scene y points up, widget y points down; every conversion between the two goes
/// through here so the GL shader, the overlay and mouse handling agree.
class ViewCamera
{
public:
    QPointF center() const { return m_center; }
    double viewHeight() const { return m_viewHeight; }
    void setCenter(QPointF center) { m_center = center; }
    /// Visible scene height; clamped to a sane positive range so zooming can never produce NaN.
    void setViewHeight(double height);

    /// Scene units per widget pixel for a widget of the given size.
    double unitsPerPixel(QSize widget) const;
    /// Widget pixel (y down, origin top-left) to scene point (y up).
    QPointF widgetToScene(QPointF pixel, QSize widget) const;
    /// Scene point (y up) to widget pixel (y down).
    QPointF sceneToWidget(QPointF scene, QSize widget) const;

    /// Shift the view by a mouse drag of `pixels` so the scene follows the cursor.
    void panByPixels(QPointF pixels, QSize widget);
    /// Zoom by `factor` (>1 zooms in) keeping the scene point under `pixel` fixed.
    void zoomAt(QPointF pixel, double factor, QSize widget);
    /// Frame `rect` (scene units) with a margin fraction on each side.
    void fit(const QRectF& rect, QSize widget, double margin = 0.05);

    /// The export camera showing exactly what this view shows on a `pixels`-sized image.
    render::Camera toRenderCamera(QSize pixels) const;

private:
    QPointF m_center{0.0, 0.0};
    double m_viewHeight = 2.0;
};

} // namespace ks::ui
