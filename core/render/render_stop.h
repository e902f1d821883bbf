#pragma once

#include <cstddef>
#include <functional>
#include <stop_token>

namespace ks::render {

/// Lets a render in flight be abandoned: the editor's final-look preview (ui/frame_preview.h)
/// stops the one the playhead or an edit has left behind. LookRenderer, SplatRenderer and the
/// passes they run (the light attenuation maps, the bands, glow) ask requested() at coarse
/// points, between passes and between chunks of bands or of kParticlesPerPoint particles, never per
/// particle, and a render that sees a stop returns no picture, never a half-drawn one.
/// The default one never stops and asks nothing: ExportJob and the command line pass it, so their
/// frames are the same bytes as without it.
class RenderStop
{
public:
    /// Particles visited between two stop points of a pass over the particles.
    static constexpr std::size_t kParticlesPerPoint = std::size_t{1} << 16;

    RenderStop() = default;
    /// Stops once `token`'s source is asked to; `atPoint` (tests) runs at every stop point, on
    /// the rendering thread that reached it, before the check (render threads call it at once).
    explicit RenderStop(std::stop_token token, std::function<void()> atPoint = {});

    /// A stop point: true once a stop was requested (and from then on).
    bool requested() const;
    /// What a stopped render leaves in its error message.
    static const char* message() { return "render cancelled"; }

private:
    std::stop_token m_token;
    std::function<void()> m_atPoint;
};

} // namespace ks::render
