#pragma once

#include "sim/plausibility_def.h"

#include <QPointF>
#include <cstdint>
#include <memory>
#include <vector>

namespace ks::render {
struct ParticleView;
}

namespace ks::ui {

/// One particle as the viewport draws it. Interleaved (unlike the simulator's SoA) because it is
/// uploaded as a single instanced vertex buffer: one 32-byte record per instance.
struct SpriteInstance
{
    float x = 0.0f;      ///< scene units, y up
    float y = 0.0f;      ///< scene units, y up
    float z = 0.0f;      ///< scene units, toward the front view's viewer
    float radius = 0.0f; ///< sprite radius in scene units (the particle's size)
    float r = 1.0f;      ///< linear colour
    float g = 1.0f;
    float b = 1.0f;
    float a = 1.0f; ///< straight (not premultiplied) opacity
};

/// What the final-look preview needs of a particle beyond its sprite (ui/frame_preview.h): its id
/// (the depth order's tie-break and the sprite's random rotation) and its velocity (motion blur),
/// parallel to SpriteFrame::sprites.
struct SpriteMotion
{
    std::uint32_t id = 0;
    float vx = 0.0f, vy = 0.0f, vz = 0.0f; ///< scene units per second
};

/// The particles at one frame, ready to draw. Immutable once published, so the simulation thread
/// and the UI thread share it through a shared_ptr without locks.
struct SpriteFrame
{
    std::int64_t frame = -1;
    std::vector<SpriteInstance> sprites;
    std::vector<SpriteMotion> motion; ///< one per sprite
    /// The focus keyframe's selected particles (where they are) and their destinations, for the
    /// canvas's destinations overlay; empty unless a focus keyframe is set and active.
    std::vector<QPointF> focusFrom, focusTo;
    /// Every keyframe's plausibility and smoothness figures at this frame (World::keyframeDiagnostics).
    std::vector<sim::KeyframeDiagnostics> diagnostics;

    /// Copies a particle view. Non-finite particles are dropped (the CPU renderer skips them too).
    /// `backToFront` orders by ascending z then id, the draw order of alpha blending.
    static std::shared_ptr<SpriteFrame> fromView(const render::ParticleView& view, std::int64_t frame,
                                                 bool backToFront);
    /// fromView() into this frame, reusing its storage (SpriteFramePool): every member is
    /// overwritten, whatever the frame held before.
    void fill(const render::ParticleView& view, std::int64_t frameNumber, bool backToFront);
};

/// `sprites` ordered far to near along a view whose back axis (from the target toward the eye) is
/// `back`: the draw order of alpha blending in a turned view. Stable: equal depths keep their order.
std::vector<SpriteInstance> inViewDepthOrder(const std::vector<SpriteInstance>& sprites, double backX,
                                             double backY, double backZ);
/// inViewDepthOrder() written to `out` (room for sprites.size()), e.g. a mapped GL buffer.
void writeInViewDepthOrder(const std::vector<SpriteInstance>& sprites, double backX, double backY, double backZ,
                           SpriteInstance* out);

using SpriteFramePtr = std::shared_ptr<const SpriteFrame>;

} // namespace ks::ui
