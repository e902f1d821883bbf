#include "render/camera.h"

#include <algorithm>
#include <cmath>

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
    return {};
}

} // namespace ks::render
