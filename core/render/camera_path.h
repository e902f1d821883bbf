#pragma once

#include "render/camera.h"

#include <Eigen/Core>
#include <cstdint>
#include <span>

namespace ks::render {

/// Where a keyframed camera is at one frame. The projection is the camera's own (Camera3D), the
/// same for every key: a key carries both the field of view and the orthographic height.
struct CameraKey
{
    std::int64_t frame = 0;
    Eigen::Vector3d position{0.0, 0.0, 5.0};
    Eigen::Vector3d target{0.0, 0.0, 0.0};
    Eigen::Vector3d up{0.0, 1.0, 0.0};
    double fovDegrees = 40.0;
    double orthoHeight = 2.0;

    bool operator==(const CameraKey&) const = default;

    /// The key of `camera` (its projection aside) at `frame`.
    static CameraKey of(const Camera3D& camera, std::int64_t frame);
};

/// The camera at `frame` of a camera keyed by `keys` (in increasing frame order, at most one per
/// frame), with `base`'s projection:
/// * position, target and up follow a cubic Hermite curve through the keys, a key's tangent the
///   Catmull-Rom one (the difference of its neighbours over their frame distance), zero at the first
///   and last key, so the move eases in and out and passes each key without a kink;
/// * field of view and orthographic height ease from key to key (smoothstep), never beyond either;
/// * before the first key and after the last the camera holds still; at a key's frame it is exactly
///   that key. Without keys it is `base`.
Camera3D cameraAt(const Camera3D& base, std::span<const CameraKey> keys, double frame);

} // namespace ks::render
