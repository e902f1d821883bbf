#pragma once

#include "render/depth_of_field.h"
#include "render/export_job.h"
#include "render/motion_blur.h"
#include "render/render_stop.h"
#include "render/splat_renderer.h"

#include <QImage>
#include <QString>
#include <cstdint>

namespace ks::render {

/// One frame of an export's look: the particle effects (motion blur, depth of field) and then the
/// splat renderer, with the look and camera `def` has at `frame` (ExportDef::renderAt, cameraAt).
/// The one way a frame's picture is made: ExportJob draws every frame with it and the editor's
/// final-look preview (ui/frame_preview.h) draws the playhead's, so both show the same pixels.
/// Keep one per thread of frames: it reuses its buffers from frame to frame.
class LookRenderer
{
public:
    /// The frame's picture as SplatRenderer::render gives it; a null image and *error on a bad
    /// camera or look, or when the frame's sprites do not fit in memory. Once `stop` is requested
    /// (the editor's preview moved on) the render ends at its next stop point (between the effects,
    /// inside the light maps, the binning, the bands and glow) with a null image and
    /// RenderStop::message(): never a half-drawn picture. ExportJob passes none.
    QImage render(const ExportDef& def, const ParticleView& particles, std::int64_t frame, QString* error,
                  const RenderStop& stop = {});

    /// The renderer of the last frame (its linear frame and accumulation, for the EXR passes).
    const SplatRenderer& splat() const { return m_splat; }

private:
    SplatRenderer m_splat;
    MotionBlur m_motionBlur;
    DepthOfField m_depthOfField;
};

} // namespace ks::render
