#pragma once

#include "render/look_effects.h"

#include <QString>

#include <array>

namespace ks::render {

/// How sprites combine. Additive suits emissive smoke (overlaps get brighter); Alpha is the
/// "over" operator for solid particles, drawn back to front (ascending z, then id).
enum class BlendMode { Additive, Alpha };

/// Everything about a frame's look that is not the camera. Colours are linear RGB in [0, 1].
struct RenderSettings
{
    /// Linear RGBA with straight alpha; alpha 0 gives a transparent PNG.
    std::array<float, 4> background{0.0f, 0.0f, 0.0f, 1.0f};
    BlendMode blend = BlendMode::Additive;
    /// Fraction of the sprite radius over which it fades to nothing (0 = hard anti-aliased disc).
    float softness = 0.6f;
    /// Multiplies every particle colour before blending.
    float exposure = 1.0f;
    /// Multiplies every particle radius.
    float sizeMultiplier = 1.0f;
    /// Sprites are never smaller than this radius in pixels, so tiny particles stay visible.
    float minRadiusPx = 0.75f;
    /// Worker threads; 0 picks the hardware concurrency. The image is identical for any value.
    int threads = 0;
    /// Look effects (issue 24); their defaults change nothing.
    MotionBlurSettings motionBlur;
    DepthOfFieldSettings depthOfField;
    GlowSettings glow;

    bool transparent() const { return background[3] < 1.0f; }
    /// Empty when usable, else a message naming the offending field.
    QString validate() const;
};

} // namespace ks::render
