#include "view_camera.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks::ui {

namespace {
constexpr double kMinViewHeight = 1e-6;
constexpr double kMaxViewHeight = 1e9;
constexpr double kMinFov = 1.0;
constexpr double kMaxFov = 179.0;
/// Closer to a perspective eye than this fraction of the target distance, a point is not drawn.
constexpr double kNearFraction = 1e-3;
} // namespace

void ViewCamera::setCenter(QPointF center)
{
    m_target.x() = center.x();
    m_target.y() = center.y();
}

void ViewCamera::setTarget(const Eigen::Vector3d& target)
{
    if (target.allFinite())
        m_target = target;
}

void ViewCamera::setViewHeight(double height)
{
    if (!std::isfinite(height))
        return;
    m_viewHeight = std::clamp(height, kMinViewHeight, kMaxViewHeight);
}

void ViewCamera::setOrientation(double yaw, double pitch)
{
    if (!std::isfinite(yaw) || !std::isfinite(pitch))
        return;
    m_yaw = std::remainder(yaw, 2.0 * std::numbers::pi);
    m_pitch = std::clamp(pitch, -std::numbers::pi / 2.0, std::numbers::pi / 2.0);
}

void ViewCamera::setAxisView(AxisView view)
{
    switch (view) {
    case AxisView::Front:
        setOrientation(0.0, 0.0);
        break;
    case AxisView::Top:
        setOrientation(0.0, std::numbers::pi / 2.0);
        break;
    case AxisView::Side:
        setOrientation(std::numbers::pi / 2.0, 0.0);
        break;
    }
}

void ViewCamera::setFieldOfView(double degrees)
{
    if (std::isfinite(degrees))
        m_fovDegrees = std::clamp(degrees, kMinFov, kMaxFov);
}

Eigen::Vector3d ViewCamera::right() const
{
    return {std::cos(m_yaw), 0.0, -std::sin(m_yaw)};
}

Eigen::Vector3d ViewCamera::back() const
{
    return {std::sin(m_yaw) * std::cos(m_pitch), std::sin(m_pitch), std::cos(m_yaw) * std::cos(m_pitch)};
}

Eigen::Vector3d ViewCamera::up() const
{
    return back().cross(right());
}

double ViewCamera::distance() const
{
    return m_viewHeight / (2.0 * std::tan(m_fovDegrees * std::numbers::pi / 360.0));
}

Eigen::Vector3d ViewCamera::toView(const Eigen::Vector3d& scene) const
{
    const Eigen::Vector3d d = scene - m_target;
    return {d.dot(right()), d.dot(up()), d.dot(back())};
}

double ViewCamera::unitsPerPixel(QSize widget) const
{
    return m_viewHeight / std::max(1, widget.height());
}

double ViewCamera::focalPixels(double heightPx) const
{
    return 0.5 * heightPx / std::tan(m_fovDegrees * std::numbers::pi / 360.0);
}

Eigen::Vector3d ViewCamera::widgetToTargetPlane(QPointF pixel, QSize widget) const
{
    const double upp = unitsPerPixel(widget);
    const double across = (pixel.x() - widget.width() * 0.5) * upp;
    const double upward = -(pixel.y() - widget.height() * 0.5) * upp;
    return m_target + right() * across + up() * upward;
}

QPointF ViewCamera::widgetToScene(QPointF pixel, QSize widget) const
{
    const Eigen::Vector3d p = widgetToTargetPlane(pixel, widget);
    return {p.x(), p.y()};
}

bool ViewCamera::project(const Eigen::Vector3d& scene, QSize widget, QPointF* pixel) const
{
    const Eigen::Vector3d v = toView(scene);
    if (!m_perspective) {
        const double upp = unitsPerPixel(widget);
        *pixel = {widget.width() * 0.5 + v.x() / upp, widget.height() * 0.5 - v.y() / upp};
        return true;
    }
    const double depth = distance() - v.z();
    if (!(depth > kNearFraction * distance()))
        return false;
    const double scale = focalPixels(std::max(1, widget.height())) / depth;
    *pixel = {widget.width() * 0.5 + v.x() * scale, widget.height() * 0.5 - v.y() * scale};
    return true;
}

QPointF ViewCamera::sceneToWidget(QPointF scene, QSize widget) const
{
    QPointF pixel;
    project({scene.x(), scene.y(), 0.0}, widget, &pixel);
    return pixel;
}

void ViewCamera::panByPixels(QPointF pixels, QSize widget)
{
    const double upp = unitsPerPixel(widget);
    m_target += right() * (-pixels.x() * upp) + up() * (pixels.y() * upp);
}

void ViewCamera::orbitByPixels(QPointF pixels, QSize widget)
{
    const double perPixel = std::numbers::pi / std::max(1, widget.height());
    setOrientation(m_yaw - pixels.x() * perPixel, m_pitch + pixels.y() * perPixel);
}

void ViewCamera::zoomAt(QPointF pixel, double factor, QSize widget)
{
    if (!(factor > 0.0) || !std::isfinite(factor))
        return;
    const Eigen::Vector3d before = widgetToTargetPlane(pixel, widget);
    setViewHeight(m_viewHeight / factor);
    const Eigen::Vector3d after = widgetToTargetPlane(pixel, widget);
    m_target += before - after;
}

void ViewCamera::fit(const QRectF& rect, QSize widget, double margin)
{
    if (!rect.isValid() || widget.isEmpty())
        return;
    const double aspect = static_cast<double>(widget.width()) / widget.height();
    const double height = std::max(rect.height(), rect.width() / aspect);
    m_target = {rect.center().x(), rect.center().y(), 0.0};
    setViewHeight(height * (1.0 + 2.0 * margin));
}

void ViewCamera::frameBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, QSize widget, double margin)
{
    if (!lo.allFinite() || !hi.allFinite() || (hi - lo).minCoeff() < 0.0 || widget.isEmpty())
        return;
    const double radius = std::max(0.5 * (hi - lo).norm(), kMinViewHeight);
    const double aspect = static_cast<double>(widget.width()) / widget.height();
    const double halfTan = std::tan(m_fovDegrees * std::numbers::pi / 360.0);
    double height = 0.0;
    if (m_perspective) {
        // The sphere fits the narrower of the two half angles.
        const double half = std::min(std::atan(halfTan), std::atan(halfTan * aspect));
        height = 2.0 * (radius / std::sin(half)) * halfTan;
    } else {
        height = 2.0 * radius * std::max(1.0, 1.0 / aspect);
    }
    m_target = 0.5 * (lo + hi);
    setViewHeight(height * (1.0 + 2.0 * margin));
}

render::Camera3D ViewCamera::toCamera3D() const
{
    render::Camera3D camera;
    camera.position = eye();
    camera.target = m_target;
    camera.up = up();
    camera.projection = m_perspective ? render::Projection::Perspective : render::Projection::Orthographic;
    camera.fovDegrees = m_fovDegrees;
    camera.orthoHeight = m_viewHeight;
    return camera;
}

render::Camera ViewCamera::toRenderCamera(QSize pixels) const
{
    render::Camera camera;
    camera.centerX = m_target.x();
    camera.centerY = m_target.y();
    camera.visibleHeight = m_viewHeight;
    camera.width = pixels.width();
    camera.height = pixels.height();
    return camera;
}

} // namespace ks::ui
