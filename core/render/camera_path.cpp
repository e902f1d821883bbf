#include "render/camera_path.h"

namespace ks::render {

namespace {

/// Catmull-Rom tangent (units per frame) of member `m` of key i; zero at the ends.
Eigen::Vector3d tangent(std::span<const CameraKey> keys, std::size_t i, Eigen::Vector3d CameraKey::*m)
{
    if (i == 0 || i + 1 == keys.size())
        return Eigen::Vector3d::Zero();
    const double span = static_cast<double>(keys[i + 1].frame - keys[i - 1].frame);
    return (keys[i + 1].*m - keys[i - 1].*m) / span;
}

/// The keys' times and Bézier handles a third of each neighbouring segment long, the value of key
/// i and its tangent (per frame) given by `valueOf(i, value)` and `tangentOf(i, tangent)`.
template <typename Value, typename Tangent>
sim::Animation bezierThrough(std::span<const CameraKey> keys, int components, Value valueOf,
                             Tangent tangentOf)
{
    sim::Animation a;
    a.components = components;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        sim::AnimationKey k;
        k.time = static_cast<double>(keys[i].frame);
        k.interpolation = sim::Interpolation::Bezier;
        valueOf(i, k.value);
        sim::AnimationValue slope{};
        tangentOf(i, slope);
        if (i > 0) {
            const double third = static_cast<double>(keys[i].frame - keys[i - 1].frame) / 3.0;
            k.in.time = -third;
            for (int c = 0; c < components; ++c)
                k.in.value[static_cast<std::size_t>(c)] = -slope[static_cast<std::size_t>(c)] * third;
        }
        if (i + 1 < keys.size()) {
            const double third = static_cast<double>(keys[i + 1].frame - keys[i].frame) / 3.0;
            k.out.time = third;
            for (int c = 0; c < components; ++c)
                k.out.value[static_cast<std::size_t>(c)] = slope[static_cast<std::size_t>(c)] * third;
        }
        a.keys.push_back(k);
    }
    return a;
}

sim::Animation vectorPath(std::span<const CameraKey> keys, Eigen::Vector3d CameraKey::*m)
{
    return bezierThrough(
        keys, 3,
        [&](std::size_t i, sim::AnimationValue& v) {
            for (int c = 0; c < 3; ++c)
                v[static_cast<std::size_t>(c)] = (keys[i].*m)[c];
        },
        [&](std::size_t i, sim::AnimationValue& t) {
            const Eigen::Vector3d d = tangent(keys, i, m);
            for (int c = 0; c < 3; ++c)
                t[static_cast<std::size_t>(c)] = d[c];
        });
}

sim::Animation easedPath(std::span<const CameraKey> keys, double CameraKey::*m)
{
    return bezierThrough(
        keys, 1, [&](std::size_t i, sim::AnimationValue& v) { v[0] = keys[i].*m; },
        [](std::size_t, sim::AnimationValue&) {});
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

CameraMotion cameraMotionOf(std::span<const CameraKey> keys)
{
    if (keys.empty())
        return {};
    return {.position = vectorPath(keys, &CameraKey::position),
            .target = vectorPath(keys, &CameraKey::target),
            .up = vectorPath(keys, &CameraKey::up),
            .fov = easedPath(keys, &CameraKey::fovDegrees),
            .orthoHeight = easedPath(keys, &CameraKey::orthoHeight)};
}

} // namespace ks::render
