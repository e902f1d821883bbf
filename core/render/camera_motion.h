#pragma once

#include "render/camera.h"
#include "sim/animation.h"

#include <optional>

namespace ks::render {

/// A camera move (issue 25): the camera's animated fields, each an ordinary sim::Animation with
/// times in frames (the document's settings.camera.position, .target, .up, .fov, .orthoHeight
/// holding `{ "keys": [...] }`). A field left unset keeps the base camera's value; the projection is
/// never animated.
struct CameraMotion
{
    std::optional<sim::Animation> position; ///< 3 components
    std::optional<sim::Animation> target;   ///< 3 components
    std::optional<sim::Animation> up;       ///< 3 components
    std::optional<sim::Animation> fov;      ///< degrees
    std::optional<sim::Animation> orthoHeight;

    bool operator==(const CameraMotion&) const = default;

    bool empty() const { return !position && !target && !up && !fov && !orthoHeight; }
    /// `base` with every animated field evaluated at `frame` (fractional between frames).
    Camera3D at(const Camera3D& base, double frame) const;
};

} // namespace ks::render
