#include "render/look_renderer.h"

#include <algorithm>
#include <new>
#include <thread>

namespace ks::render {

QImage LookRenderer::render(const ExportDef& def, const ParticleView& particles, std::int64_t frame,
                            QString* error)
{
    const RenderSettings look = def.renderAt(frame);
    m_splat.setSettings(look);
    const Camera frameCamera = def.cameraAt(frame);
    ParticleView drawn = particles;
    try {
        const int threads = def.render.threads > 0
                                ? def.render.threads
                                : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        drawn = m_motionBlur.expand(
            particles, def.render.motionBlur, def.fps, static_cast<double>(frame), frameCamera,
            [&def](double t) { return def.cameraAtTime(t).view3d; }, threads);
        drawn = m_depthOfField.apply(drawn, look.depthOfField, frameCamera, look);
    } catch (const std::bad_alloc&) {
        if (error)
            *error = QStringLiteral("frame %1: out of memory for the motion blur samples").arg(frame);
        return {};
    }
    return m_splat.render(drawn, frameCamera, error);
}

} // namespace ks::render
