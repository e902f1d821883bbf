#include "render/motion_blur.h"

#include <vector>

namespace ks::render {

namespace {

/// Maps scene points seen by camera `from` to where camera `to` sees them at the same pixel and
/// depth (the scale of a changed field of view or orthographic height included).
Eigen::Affine3d cameraMap(const Camera3D& from, const Camera3D& to, int width, int height)
{
    const Projector a(from, width, height);
    const Projector b(to, width, height);
    const double lateral = a.perspective ? b.focalPx / a.focalPx : b.pixelsPerUnit / a.pixelsPerUnit;
    const Eigen::Matrix3d linear = (b.right * a.right.transpose() + b.up * a.up.transpose()) / lateral +
                                   b.forward * a.forward.transpose();
    Eigen::Affine3d map = Eigen::Affine3d::Identity();
    map.linear() = linear;
    map.translation() = b.eye - linear * a.eye;
    return map;
}

} // namespace

double MotionBlur::sampleOffset(int k, int n, double shutterDegrees)
{
    const double open = shutterDegrees / 360.0; // frames
    return (static_cast<double>(k) / static_cast<double>(n - 1) - 0.5) * open;
}

ParticleView MotionBlur::expand(const ParticleView& p, const MotionBlurSettings& settings, double fps,
                                double frame, const Camera& camera, const CameraAt& cameraAt)
{
    if (!settings.enabled() || p.count == 0 || !(fps > 0.0))
        return p;
    const int samples = settings.samples;
    std::vector<double> seconds(static_cast<std::size_t>(samples));
    for (int k = 0; k < samples; ++k)
        seconds[static_cast<std::size_t>(k)] = sampleOffset(k, samples, settings.shutterDegrees) / fps;
    m_shutter = ShutterSamples(std::move(seconds));
    // The camera of every instant here, once (cameraAt need not be thread-safe).
    if (camera.view3d && cameraAt) {
        for (int k = 0; k < samples; ++k) {
            const std::optional<Camera3D> at = cameraAt(frame + sampleOffset(k, samples, settings.shutterDegrees));
            if (at && *at != *camera.view3d && at->validate().isEmpty())
                m_shutter.setCameraMap(k, cameraMap(*at, *camera.view3d, camera.width, camera.height));
        }
    }
    ParticleView out = p;
    out.shutter = &m_shutter;
    return out;
}

} // namespace ks::render
