#pragma once

#include <cstddef>
#include <cstdint>

namespace ks::sim {
class ParticleBuffer;
}

namespace ks::render {

class ShutterSamples;

/// A read-only look at particle arrays (structure of arrays, one entry per particle), so the
/// renderer and the exporters need nothing from the simulator but plain floats. Scene space is
/// y-up with z toward the viewer; `size` is the radius in scene units; colours are linear.
/// Required: x, y, size, r, g, b, a. Optional (may be null): z (0), id (the index), vx/vy/vz (0),
/// shutter (set by MotionBlur::expand: the renderer draws every particle at each of its instants).
struct ParticleView
{
    const float* x = nullptr;
    const float* y = nullptr;
    const float* z = nullptr;
    const float* r = nullptr;
    const float* g = nullptr;
    const float* b = nullptr;
    const float* a = nullptr;
    const float* size = nullptr;
    const std::uint32_t* id = nullptr;
    const float* vx = nullptr;
    const float* vy = nullptr;
    const float* vz = nullptr;
    const ShutterSamples* shutter = nullptr;
    std::size_t count = 0;

    /// True when every required array is present (or there are no particles).
    bool complete() const { return count == 0 || (x && y && r && g && b && a && size); }
    std::uint32_t idAt(std::size_t i) const { return id ? id[i] : static_cast<std::uint32_t>(i); }

    /// A view of every particle of the engine's buffer; valid while the buffer is not resized.
    static ParticleView fromBuffer(const sim::ParticleBuffer& buffer);
};

} // namespace ks::render
