#include "view_camera.h"

#include <algorithm>
#include <cmath>

namespace ks::ui {

namespace {
constexpr double kMinViewHeight = 1e-6;
constexpr double kMaxViewHeight = 1e9;
} // namespace

void ViewCamera::setViewHeight(double height)
{
    if (!std::isfinite(height))
        return;
    m_viewHeight = std::clamp(height, kMinViewHeight, kMaxViewHeight);
}

double ViewCamera::unitsPerPixel(QSize widget) const
{
    return m_viewHeight / std::max(1, widget.height());
}

QPointF ViewCamera::widgetToScene(QPointF pixel, QSize widget) const
{
    const double upp = unitsPerPixel(widget);
    return {m_center.x() + (pixel.x() - widget.width() * 0.5) * upp,
            m_center.y() - (pixel.y() - widget.height() * 0.5) * upp};
}

QPointF ViewCamera::sceneToWidget(QPointF scene, QSize widget) const
{
    const double upp = unitsPerPixel(widget);
    return {widget.width() * 0.5 + (scene.x() - m_center.x()) / upp,
            widget.height() * 0.5 - (scene.y() - m_center.y()) / upp};
}

void ViewCamera::panByPixels(QPointF pixels, QSize widget)
{
    const double upp = unitsPerPixel(widget);
    m_center += QPointF(-pixels.x() * upp, pixels.y() * upp);
}

void ViewCamera::zoomAt(QPointF pixel, double factor, QSize widget)
{
    if (!(factor > 0.0) || !std::isfinite(factor))
        return;
    const QPointF before = widgetToScene(pixel, widget);
    setViewHeight(m_viewHeight / factor);
    const QPointF after = widgetToScene(pixel, widget);
    m_center += before - after;
}

void ViewCamera::fit(const QRectF& rect, QSize widget, double margin)
{
    if (!rect.isValid() || widget.isEmpty())
        return;
    const double aspect = static_cast<double>(widget.width()) / widget.height();
    const double height = std::max(rect.height(), rect.width() / aspect);
    m_center = rect.center();
    setViewHeight(height * (1.0 + 2.0 * margin));
}

render::Camera ViewCamera::toRenderCamera(QSize pixels) const
{
    render::Camera camera;
    camera.centerX = m_center.x();
    camera.centerY = m_center.y();
    camera.visibleHeight = m_viewHeight;
    camera.width = pixels.width();
    camera.height = pixels.height();
    return camera;
}

} // namespace ks::ui
