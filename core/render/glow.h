#pragma once

#include "render/look_effects.h"
#include "render/render_stop.h"

#include <vector>

namespace ks::render {

/// Bloom on a premultiplied linear RGBA float frame, before the display transform: what each
/// colour channel has above `threshold` is blurred with a separable Gaussian (sigma = radius / 3,
/// cut at `radius` pixels, edges clamped) and added back `intensity` times; alpha grows to cover
/// the glow (a + (1 - a) min(1, brightest glow channel)), so a transparent frame keeps it.
/// Every output pixel sums its taps in one fixed order: the same bits for any thread count.
class Glow
{
public:
    /// `rgba` is width * height * 4 floats, row-major. False when `stop` was requested (asked
    /// before each pass and every kRowsPerPoint rows of it): `rgba` is then partly glowing.
    bool apply(float* rgba, int width, int height, const GlowSettings& settings, int threads,
               const RenderStop& stop = {});
    static constexpr int kRowsPerPoint = 64;

private:
    std::vector<float> m_bright, m_blurred;
};

} // namespace ks::render
