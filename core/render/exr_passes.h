#pragma once

#include "render/camera.h"
#include "render/particle_view.h"
#include "render/render_settings.h"

#include <vector>

namespace ks::render {

/// The compositing passes an EXR frame carries beside the beauty (encodeExr):
/// * depth (`Z`): the camera distance of the nearest particle whose sprite covers the pixel
///   centre: the distance from the eye for a perspective camera, the depth along the view for an
///   orthographic one, and -z for the flat 2D view (its plane z = 0 at 0); kNoDepth where none;
/// * motion (`Vector`): the coverage-weighted screen motion of the particles over the pixel, in
///   pixels per frame, x right and y up (Blender's convention): where each particle's position
///   plus one frame of its velocity lands in the next frame's camera, minus where it is now;
/// * emission (`Emit`): the light the particles give, premultiplied linear RGB of the particle
///   layer before the background (what additive smoke is made of).
/// Sprites have the renderer's footprint (radius, minimum radius, softness); the pass is drawn in
/// particle order on one thread, so it is the same for any thread count.
struct ExrPasses
{
    static constexpr float kNoDepth = 1e10f;
    int width = 0;
    int height = 0;
    std::vector<float> depth;    ///< width * height
    std::vector<float> motion;   ///< width * height * 2
    std::vector<float> emission; ///< width * height * 3

    /// The passes of `particles` seen by `camera` at this frame and `next` one frame later
    /// (fps frames a second), with `look`'s sprite sizes; `layer` is the renderer's particle layer
    /// (SplatRenderer::accumulation(), width * height * 4 floats) for the emission.
    static ExrPasses compute(const ParticleView& particles, const Camera& camera, const Camera& next,
                             const RenderSettings& look, double fps, const std::vector<float>& layer);
};

} // namespace ks::render
