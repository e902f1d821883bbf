#include "sprite_frame.h"

#include "render/particle_view.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ks::ui {

namespace {

/// The sprite of particle i, or false when it is not drawn (non-finite, or fully transparent).
bool spriteOf(const render::ParticleView& view, std::size_t i, SpriteInstance* out)
{
    // A non-finite z is drawn at 0, as the 2D renderer ignores z and the depth order treats it.
    const float z = view.z && std::isfinite(view.z[i]) ? view.z[i] : 0.0f;
    const SpriteInstance s{view.x[i], view.y[i], z, view.size[i], view.r[i], view.g[i], view.b[i], view.a[i]};
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.radius) || !std::isfinite(s.r) ||
        !std::isfinite(s.g) || !std::isfinite(s.b) || !std::isfinite(s.a) || s.a <= 0.0f)
        return false;
    *out = s;
    return true;
}

} // namespace

std::shared_ptr<SpriteFrame> SpriteFrame::fromView(const render::ParticleView& view, std::int64_t frame,
                                                   bool backToFront)
{
    auto out = std::make_shared<SpriteFrame>();
    out->fill(view, frame, backToFront);
    return out;
}

void SpriteFrame::clear()
{
    frame = -1;
    sprites.clear();
    focusFrom.clear();
    focusTo.clear();
    diagnostics.clear();
}

void SpriteFrame::fill(const render::ParticleView& view, std::int64_t frameNumber, bool backToFront)
{
    clear();
    frame = frameNumber;
    if (!view.complete())
        return;
    sprites.reserve(view.count);
    SpriteInstance s;
    if (!backToFront) {
        for (std::size_t i = 0; i < view.count; ++i)
            if (spriteOf(view, i, &s))
                sprites.push_back(s);
        return;
    }
    std::vector<std::uint32_t> order(view.count);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t l, std::uint32_t r) {
        const float zl = view.z && std::isfinite(view.z[l]) ? view.z[l] : 0.0f;
        const float zr = view.z && std::isfinite(view.z[r]) ? view.z[r] : 0.0f;
        if (zl != zr)
            return zl < zr;
        return view.idAt(l) < view.idAt(r);
    });
    for (std::uint32_t i : order)
        if (spriteOf(view, i, &s))
            sprites.push_back(s);
}

std::vector<SpriteInstance> inViewDepthOrder(const std::vector<SpriteInstance>& sprites, double backX,
                                             double backY, double backZ)
{
    std::vector<SpriteInstance> out(sprites.size());
    writeInViewDepthOrder(sprites, backX, backY, backZ, out.data());
    return out;
}

void writeInViewDepthOrder(const std::vector<SpriteInstance>& sprites, double backX, double backY, double backZ,
                           SpriteInstance* out)
{
    std::vector<double> depth(sprites.size());
    for (std::size_t i = 0; i < sprites.size(); ++i)
        depth[i] = sprites[i].x * backX + sprites[i].y * backY + sprites[i].z * backZ;
    std::vector<std::uint32_t> order(sprites.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t l, std::uint32_t r) { return depth[l] < depth[r]; });
    for (std::uint32_t i : order)
        *out++ = sprites[i];
}

} // namespace ks::ui
