#pragma once

#include "render/look_effects.h"
#include "render/lights.h"
#include "render/sprite.h"

#include <QString>

#include <array>
#include <vector>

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
    /// Volumetric look (render/volumetric_shading.h); Additive ignores the fields below it.
    Shading shading = Shading::Additive;
    std::vector<Light> lights;
    /// Light that reaches every particle unshadowed, linear RGB.
    std::array<float, 3> ambient{0.0f, 0.0f, 0.0f};
    /// How strongly particles dim the light passing through them (0: no shadows).
    float absorption = 1.0f;
    /// Henyey-Greenstein asymmetry in (-1, 1): 0 scatters evenly, > 0 forward (bright when the
    /// camera looks into the light), < 0 back toward the light.
    float phaseG = 0.0f;
    /// Light a particle gives off by itself, as a multiple of its colour.
    float emission = 0.0f;
    /// Texels per side of each light's attenuation map (a point light has six faces this size).
    int attenuationMapSize = 512;
    /// Worker threads; 0 picks the hardware concurrency. The image is identical for any value.
    int threads = 0;
    /// Look effects (issue 24); their defaults change nothing.
    MotionBlurSettings motionBlur;
    DepthOfFieldSettings depthOfField;
    GlowSettings glow;
    /// What each particle is drawn as (render/sprite.h); the default is the soft disc.
    SpriteSettings sprite;

    bool transparent() const { return background[3] < 1.0f; }
    /// Empty when usable, else a message naming the offending field.
    QString validate() const;
    /// The volumetric fields' part of validate().
    QString validateVolumetric() const;
};

} // namespace ks::render
