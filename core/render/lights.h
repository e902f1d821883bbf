#pragma once

#include <Eigen/Core>

namespace ks::render {

/// How a frame's particles become light. Additive: each sprite adds its colour (emissive smoke,
/// today's look). Volumetric: each particle is a little volume of density (its opacity) that
/// scatters light of its colour; lights are attenuated through the cloud (self-shadowing) and the
/// particles are composited toward the camera in depth order with "over".
enum class Shading { Additive, Volumetric };

enum class LightKind { Directional, Point };

/// One light of the volumetric look. Directional: parallel light travelling along `direction`
/// (need not be unit length; the sun shining down is [0, -1, 0]). Point: light spreading from
/// `position`, falling off with the square of the distance (`intensity` is what arrives at one
/// scene unit). Colours are linear RGB.
struct Light
{
    LightKind kind = LightKind::Directional;
    Eigen::Vector3d direction{-1.0, -1.0, -1.0};
    Eigen::Vector3d position{0.0, 0.0, 3.0};
    Eigen::Vector3d color{1.0, 1.0, 1.0};
    double intensity = 1.0;

    bool operator==(const Light&) const = default;
};

/// More lights than this are refused: each light costs a sort and a pass over the particles.
constexpr int kMaxLights = 16;

} // namespace ks::render
