#pragma once

#include "render/camera.h"
#include "render/camera_motion.h"

#include <Eigen/Core>
#include <cstdint>
#include <span>

namespace ks::render {

/// One key of the camera move of documents and caches written before issue 25 (the document's
/// `settings.camera.keys`, a manifest's `cameraKeys`): where the camera is at one frame.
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

/// The camera move of `keys` (in increasing frame order, at least one) as per-field Bézier
/// animations that give the same camera as the old key list at every time:
/// * position, target and up followed a cubic Hermite curve through the keys, a key's tangent the
///   Catmull-Rom one (the difference of its neighbours over their frame distance), zero at the
///   first and last key. Such a segment is the Bézier whose handles are a third of the segment long
///   in frames and tangent × that length in value: its frame is linear in the curve's parameter, so
///   the curve is the Hermite one exactly (up to rounding);
/// * field of view and orthographic height eased from key to key (smoothstep): the same with flat
///   handles;
/// * before the first key and after the last the camera holds still, as every animation does.
CameraMotion cameraMotionOf(std::span<const CameraKey> keys);

} // namespace ks::render
