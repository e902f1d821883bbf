#pragma once

// The camera of a key list (render::CameraKey, documents and caches before issue 25) as Keyswarm
// evaluated it then (render::cameraAt, kept here as the reference the migration into
// per-field animations must reproduce): a Catmull-Rom Hermite curve for position, target and up,
// a smoothstep for the lens.

#include "render/camera_path.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ks::test {

inline render::Camera3D legacyCameraAt(const render::Camera3D& base,
                                       const std::vector<render::CameraKey>& keys, double frame)
{
    const auto withKey = [&](const render::CameraKey& key) {
        render::Camera3D camera = base;
        camera.position = key.position;
        camera.target = key.target;
        camera.up = key.up;
        camera.fovDegrees = key.fovDegrees;
        camera.orthoHeight = key.orthoHeight;
        return camera;
    };
    if (frame <= static_cast<double>(keys.front().frame))
        return withKey(keys.front());
    if (frame >= static_cast<double>(keys.back().frame))
        return withKey(keys.back());
    const auto next =
        std::upper_bound(keys.begin(), keys.end(), frame, [](double f, const render::CameraKey& k) {
            return f < static_cast<double>(k.frame);
        });
    const auto i = static_cast<std::size_t>(next - keys.begin()) - 1;
    const render::CameraKey& a = keys[i];
    const render::CameraKey& b = keys[i + 1];
    const auto tangent = [&](std::size_t j, Eigen::Vector3d render::CameraKey::*m) -> Eigen::Vector3d {
        if (j == 0 || j + 1 == keys.size())
            return Eigen::Vector3d::Zero();
        return (keys[j + 1].*m - keys[j - 1].*m) / static_cast<double>(keys[j + 1].frame - keys[j - 1].frame);
    };
    const double length = static_cast<double>(b.frame - a.frame);
    const double s = (frame - static_cast<double>(a.frame)) / length;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    const auto curve = [&](Eigen::Vector3d render::CameraKey::*m) -> Eigen::Vector3d {
        return h00 * a.*m + h10 * length * tangent(i, m) + h01 * b.*m + h11 * length * tangent(i + 1, m);
    };
    render::Camera3D camera = base;
    camera.position = curve(&render::CameraKey::position);
    camera.target = curve(&render::CameraKey::target);
    camera.up = curve(&render::CameraKey::up);
    camera.fovDegrees = a.fovDegrees + (b.fovDegrees - a.fovDegrees) * h01;
    camera.orthoHeight = a.orthoHeight + (b.orthoHeight - a.orthoHeight) * h01;
    return camera;
}

/// The largest difference between two cameras' fields.
inline double cameraDistance(const render::Camera3D& a, const render::Camera3D& b)
{
    return std::max({(a.position - b.position).norm(), (a.target - b.target).norm(), (a.up - b.up).norm(),
                     std::abs(a.fovDegrees - b.fovDegrees), std::abs(a.orthoHeight - b.orthoHeight)});
}

} // namespace ks::test
