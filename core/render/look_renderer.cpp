#include "render/look_renderer.h"

#include <new>

namespace ks::render {

QImage LookRenderer::render(const ExportDef& def, const ParticleView& particles, std::int64_t frame,
                            QString* error, const RenderStop& stop)
{
    const RenderSettings look = def.renderAt(frame);
    m_splat.setSettings(look);
    const Camera frameCamera = def.cameraAt(frame);
    try {
        ParticleView drawn = m_motionBlur.expand(particles, def.render.motionBlur, def.fps, static_cast<double>(frame),
                                                 frameCamera, [&def](double t) { return def.cameraAtTime(t).view3d; });
        if (stop.requested()) {
            if (error)
                *error = QString::fromLatin1(RenderStop::message());
            return {};
        }
        drawn = m_depthOfField.apply(drawn, look.depthOfField, frameCamera, look);
        return m_splat.render(drawn, frameCamera, error, stop);
    } catch (const std::bad_alloc&) {
        if (error)
            *error = QStringLiteral("frame %1: out of memory for the frame's sprites").arg(frame);
        return {};
    }
}

} // namespace ks::render
