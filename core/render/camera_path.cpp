#include "render/camera_path.h"

#include <algorithm>

namespace ks::render {

namespace {

Camera3D withKey(Camera3D camera, const CameraKey& key)
{
    camera.position = key.position;
    camera.target = key.target;
    camera.up = key.up;
    camera.fovDegrees = key.fovDegrees;
    camera.orthoHeight = key.orthoHeight;
    return camera;
}

/// Catmull-Rom tangent (units per frame) of member `m` of key i; zero at the ends.
Eigen::Vector3d tangent(std::span<const CameraKey> keys, std::size_t i, Eigen::Vector3d CameraKey::*m)
{
    if (i == 0 || i + 1 == keys.size())
        return Eigen::Vector3d::Zero();
    const double span = static_cast<double>(keys[i + 1].frame - keys[i - 1].frame);
    return (keys[i + 1].*m - keys[i - 1].*m) / span;
}

} // namespace

CameraKey CameraKey::of(const Camera3D& camera, std::int64_t frame)
{
    return {.frame = frame,
            .position = camera.position,
            .target = camera.target,
            .up = camera.up,
            .fovDegrees = camera.fovDegrees,
            .orthoHeight = camera.orthoHeight};
}

Camera3D cameraAt(const Camera3D& base, std::span<const CameraKey> keys, double frame)
{
    if (keys.empty())
        return base;
    if (frame <= static_cast<double>(keys.front().frame))
        return withKey(base, keys.front());
    if (frame >= static_cast<double>(keys.back().frame))
        return withKey(base, keys.back());
    // The segment [keys[i], keys[i + 1]) holding the frame.
    const auto next = std::upper_bound(keys.begin(), keys.end(), frame,
                                       [](double f, const CameraKey& k) { return f < static_cast<double>(k.frame); });
    const auto i = static_cast<std::size_t>(next - keys.begin()) - 1;
    const CameraKey& a = keys[i];
    const CameraKey& b = keys[i + 1];
    if (frame == static_cast<double>(a.frame))
        return withKey(base, a);
    const double length = static_cast<double>(b.frame - a.frame);
    const double s = (frame - static_cast<double>(a.frame)) / length;
    const double s2 = s * s;
    const double s3 = s2 * s;
    const double h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    const double h10 = s3 - 2.0 * s2 + s;
    const double h01 = -2.0 * s3 + 3.0 * s2;
    const double h11 = s3 - s2;
    const auto curve = [&](Eigen::Vector3d CameraKey::*m) -> Eigen::Vector3d {
        return h00 * a.*m + h10 * length * tangent(keys, i, m) + h01 * b.*m + h11 * length * tangent(keys, i + 1, m);
    };
    const auto ease = [h01](double from, double to) { return from + (to - from) * h01; };
    Camera3D camera = base;
    camera.position = curve(&CameraKey::position);
    camera.target = curve(&CameraKey::target);
    camera.up = curve(&CameraKey::up);
    camera.fovDegrees = ease(a.fovDegrees, b.fovDegrees);
    camera.orthoHeight = ease(a.orthoHeight, b.orthoHeight);
    return camera;
}

} // namespace ks::render
