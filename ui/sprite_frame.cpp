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
        const SpriteInstance s{view.x[i], view.y[i], view.size[i], view.r[i],
                               view.g[i], view.b[i], view.a[i]};
        if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.radius) || !std::isfinite(s.r) ||
            !std::isfinite(s.g) || !std::isfinite(s.b) || !std::isfinite(s.a) || s.a <= 0.0f)
            continue;
        out->sprites.push_back(s);
    }
    return out;
}

} // namespace ks::ui
