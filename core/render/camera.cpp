#include "render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks::render {

Camera Camera::fitting(double minX, double minY, double maxX, double maxY, int width, int height,
                       double margin)
{
    Camera camera;
    camera.width = width;
    camera.height = height;
    camera.centerX = 0.5 * (minX + maxX);
    camera.centerY = 0.5 * (minY + maxY);
    const double spanX = std::max(maxX - minX, 0.0);
    const double spanY = std::max(maxY - minY, 0.0);
    const double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
    const double usable = std::clamp(1.0 - 2.0 * margin, 0.05, 1.0);
    // The visible height must hold spanY, and spanX once converted through the aspect ratio.
    double visible = std::max(spanY, aspect > 0.0 ? spanX / aspect : spanX) / usable;
    if (!(visible > 0.0) || !std::isfinite(visible))
        visible = 1.0;
    camera.visibleHeight = visible;
    return camera;
}

QString Camera::validate() const
{
    if (width < 1 || width > kMaxSide)
        return QStringLiteral("camera.width: %1 is outside 1..%2").arg(width).arg(kMaxSide);
    if (height < 1 || height > kMaxSide)
        return QStringLiteral("camera.height: %1 is outside 1..%2").arg(height).arg(kMaxSide);
    if (!std::isfinite(centerX) || !std::isfinite(centerY))
        return QStringLiteral("camera.center: must be finite");
    if (!(visibleHeight > 0.0) || !std::isfinite(visibleHeight))
        return QStringLiteral("camera.visibleHeight: must be a positive finite number");
    if (view3d)
        if (const QString problem = view3d->validate(); !problem.isEmpty())
            return QStringLiteral("camera.") + problem;
    return {};
}

QString Camera3D::validate() const
{
    if (!position.allFinite())
        return QStringLiteral("position: must be finite");
    if (!target.allFinite())
        return QStringLiteral("target: must be finite");
    if (!up.allFinite())
        return QStringLiteral("up: must be finite");
    const Eigen::Vector3d forward = target - position;
    if (!(forward.norm() > 0.0))
        return QStringLiteral("target: must differ from the position");
    // Sine of the angle between up and the view direction; below 1e-6 the roll is undefined.
    if (!(up.norm() > 0.0) || !(forward.normalized().cross(up.normalized()).norm() > 1e-6))
        return QStringLiteral("up: must not be zero or parallel to the view direction");
    if (!(fovDegrees > 0.0 && fovDegrees < 180.0))
        return QStringLiteral("fov: must lie in (0, 180) degrees");
    if (!(orthoHeight > 0.0) || !std::isfinite(orthoHeight))
        return QStringLiteral("orthoHeight: must be a positive finite number");
    return {};
}

Projector::Projector(const Camera3D& camera, int width, int height)
    : eye(camera.position), perspective(camera.projection == Projection::Perspective), halfWidth(0.5 * width),
      halfHeight(0.5 * height)
{
    const Eigen::Vector3d toTarget = camera.target - camera.position;
    forward = toTarget.normalized();
    right = forward.cross(camera.up).normalized();
    up = right.cross(forward);
    focalPx = 0.5 * height / std::tan(camera.fovDegrees * std::numbers::pi / 360.0);
    pixelsPerUnit = height / camera.orthoHeight;
    nearDepth = 1e-3 * toTarget.norm();
}

bool Projector::toPixel(const Eigen::Vector3d& p, double* px, double* py, double* scale) const
{
    const Eigen::Vector3d d = p - eye;
    const double x = d.dot(right);
    const double y = d.dot(up);
    if (perspective) {
        const double z = d.dot(forward);
        if (!(z > nearDepth))
            return false;
        *scale = focalPx / z;
    } else {
        *scale = pixelsPerUnit;
    }
    *px = halfWidth + x * *scale;
    *py = halfHeight - y * *scale;
    return true;
}

} // namespace ks::render
