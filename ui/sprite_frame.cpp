#include "sprite_frame.h"

#include "render/particle_view.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ks::ui {

namespace {

/// Writes the sprite of particle i to `out`; false when it is not drawn (non-finite, or fully
/// transparent), and then `out` may be overwritten by the next one.
bool spriteOf(const render::ParticleView& view, std::size_t i, SpriteInstance* out, SpriteMotion* motion)
{
    *motion = {view.idAt(i), view.vx ? view.vx[i] : 0.0f, view.vy ? view.vy[i] : 0.0f, view.vz ? view.vz[i] : 0.0f};
    // A non-finite z is drawn at 0, as the 2D renderer ignores z and the depth order treats it.
    const float z = view.z && std::isfinite(view.z[i]) ? view.z[i] : 0.0f;
    *out = {view.x[i], view.y[i], z, view.size[i], view.r[i], view.g[i], view.b[i], view.a[i]};
    return std::isfinite(out->x) && std::isfinite(out->y) && std::isfinite(out->radius) && std::isfinite(out->r) &&
           std::isfinite(out->g) && std::isfinite(out->b) && std::isfinite(out->a) && out->a > 0.0f;
}

} // namespace

std::shared_ptr<SpriteFrame> SpriteFrame::fromView(const render::ParticleView& view, std::int64_t frame,
                                                   bool backToFront)
{
    auto out = std::make_shared<SpriteFrame>();
    out->fill(view, frame, backToFront);
    return out;
}

void SpriteFrame::fill(const render::ParticleView& view, std::int64_t frameNumber, bool backToFront)
{
    frame = frameNumber;
    focusFrom.clear();
    focusTo.clear();
    diagnostics.clear();
    if (!view.complete()) {
        sprites.clear();
        motion.clear();
        return;
    }
    // Written by index into storage of the full count: a reused frame of the same size is not
    // initialised again, and a dropped particle costs no branch; the tail is cut at the end.
    sprites.resize(view.count);
    motion.resize(view.count);
    SpriteInstance* out = sprites.data();
    SpriteMotion* moving = motion.data();
    std::size_t kept = 0;
    if (!backToFront) {
        for (std::size_t i = 0; i < view.count; ++i)
            kept += spriteOf(view, i, out + kept, moving + kept) ? 1 : 0;
    } else {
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
            kept += spriteOf(view, i, out + kept, moving + kept) ? 1 : 0;
    }
    sprites.resize(kept);
    motion.resize(kept);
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
