#include "sprite_frame.h"

#include "render/particle_view.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ks::ui {

std::shared_ptr<SpriteFrame> SpriteFrame::fromView(const render::ParticleView& view, std::int64_t frame,
                                                   bool backToFront)
{
    auto out = std::make_shared<SpriteFrame>();
    out->frame = frame;
    if (!view.complete())
        return out;
    std::vector<std::uint32_t> order(view.count);
    std::iota(order.begin(), order.end(), 0u);
    if (backToFront) {
        std::stable_sort(order.begin(), order.end(), [&](std::uint32_t l, std::uint32_t r) {
            const float zl = view.z && std::isfinite(view.z[l]) ? view.z[l] : 0.0f;
            const float zr = view.z && std::isfinite(view.z[r]) ? view.z[r] : 0.0f;
            if (zl != zr)
                return zl < zr;
            return view.idAt(l) < view.idAt(r);
        });
    }
    out->sprites.reserve(view.count);
    for (std::uint32_t i : order) {
        // A non-finite z is drawn at 0, as the 2D renderer ignores z and the ordering above treats it.
        const float z = view.z && std::isfinite(view.z[i]) ? view.z[i] : 0.0f;
        const SpriteInstance s{view.x[i], view.y[i], z,         view.size[i],
                               view.r[i], view.g[i], view.b[i], view.a[i]};
        if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.radius) || !std::isfinite(s.r) ||
            !std::isfinite(s.g) || !std::isfinite(s.b) || !std::isfinite(s.a) || s.a <= 0.0f)
            continue;
        out->sprites.push_back(s);
    }
    return out;
}

std::vector<SpriteInstance> inViewDepthOrder(const std::vector<SpriteInstance>& sprites, double backX,
                                             double backY, double backZ)
{
    std::vector<double> depth(sprites.size());
    for (std::size_t i = 0; i < sprites.size(); ++i)
        depth[i] = sprites[i].x * backX + sprites[i].y * backY + sprites[i].z * backZ;
    std::vector<std::uint32_t> order(sprites.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t l, std::uint32_t r) { return depth[l] < depth[r]; });
    std::vector<SpriteInstance> out;
    out.reserve(sprites.size());
    for (std::uint32_t i : order)
        out.push_back(sprites[i]);
    return out;
}

} // namespace ks::ui
