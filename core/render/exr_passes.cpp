#include "render/exr_passes.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ks::render {

namespace {

float clampUnit(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

/// A camera's mapping of scene points to pixels, 2D or 3D.
struct Mapping
{
    explicit Mapping(const Camera& c) : camera(c)
    {
        if (c.view3d && c.view3d->validate().isEmpty())
            projector.emplace(*c.view3d, c.width, c.height);
    }
    /// Pixel, pixels per unit and camera distance; false behind the eye.
    bool map(const Eigen::Vector3d& p, double& px, double& py, double& scale, double& distance) const
    {
        if (projector) {
            if (!projector->toPixel(p, &px, &py, &scale))
                return false;
            distance = projector->perspective ? (p - projector->eye).norm() : projector->depth(p);
            return true;
        }
        px = camera.toPixelX(p.x());
        py = camera.toPixelY(p.y());
        scale = camera.pixelsPerUnit();
        distance = -p.z();
        return true;
    }
    const Camera& camera;
    std::optional<Projector> projector;
};

} // namespace

ExrPasses ExrPasses::compute(const ParticleView& p, const Camera& camera, const Camera& next,
                             const RenderSettings& look, double fps, const std::vector<float>& layer)
{
    ExrPasses out;
    out.width = camera.width;
    out.height = camera.height;
    const std::size_t pixels = static_cast<std::size_t>(camera.width) * camera.height;
    out.depth.assign(pixels, kNoDepth);
    out.motion.assign(pixels * 2, 0.0f);
    out.emission.assign(pixels * 3, 0.0f);
    for (std::size_t i = 0; i < pixels && i * 4 + 3 < layer.size(); ++i)
        for (int c = 0; c < 3; ++c)
            out.emission[i * 3 + c] = layer[i * 4 + c];

    std::vector<float> weight(pixels, 0.0f); // sum of coverage, for the motion's average
    const Mapping now(camera), later(next);
    const double frameSeconds = fps > 0.0 ? 1.0 / fps : 0.0;
    for (std::size_t i = 0; i < p.count; ++i) {
        const Eigen::Vector3d at(p.x[i], p.y[i], p.z ? p.z[i] : 0.0f);
        const Eigen::Vector3d v(p.vx ? p.vx[i] : 0.0f, p.vy ? p.vy[i] : 0.0f, p.vz ? p.vz[i] : 0.0f);
        const float alpha = clampUnit(p.a[i]);
        if (!at.allFinite() || !std::isfinite(p.size[i]) || !std::isfinite(p.a[i]) || alpha <= 0.0f)
            continue;
        double px = 0, py = 0, scale = 0, distance = 0;
        if (!now.map(at, px, py, scale, distance))
            continue;
        double mx = 0.0, my = 0.0;
        double nx = 0, ny = 0, nscale = 0, ndistance = 0;
        if (v.allFinite() && later.map(at + v * frameSeconds, nx, ny, nscale, ndistance)) {
            mx = nx - px;
            my = -(ny - py); // y up
        }
        const double radius = std::max(std::fabs(static_cast<double>(p.size[i])) * scale *
                                           static_cast<double>(look.sizeMultiplier),
                                       static_cast<double>(look.minRadiusPx));
        if (!std::isfinite(radius))
            continue;
        const double extent = radius + 0.5;
        const double invFade = 1.0 / (static_cast<double>(look.softness) * radius + 1.0);
        const int x0 = std::max(0, static_cast<int>(std::floor(px - extent)));
        const int x1 = std::min(camera.width - 1, static_cast<int>(std::ceil(px + extent)));
        const int y0 = std::max(0, static_cast<int>(std::floor(py - extent)));
        const int y1 = std::min(camera.height - 1, static_cast<int>(std::ceil(py + extent)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double dx = x + 0.5 - px, dy = y + 0.5 - py;
                const double d = std::sqrt(dx * dx + dy * dy);
                if (!(d < extent))
                    continue;
                const double t = std::clamp((extent - d) * invFade, 0.0, 1.0);
                const float w = static_cast<float>(t * t * (3.0 - 2.0 * t)) * alpha;
                const std::size_t k = static_cast<std::size_t>(y) * camera.width + x;
                out.depth[k] = std::min(out.depth[k], static_cast<float>(distance));
                weight[k] += w;
                out.motion[k * 2] += w * static_cast<float>(mx);
                out.motion[k * 2 + 1] += w * static_cast<float>(my);
            }
    }
    for (std::size_t k = 0; k < pixels; ++k)
        if (weight[k] > 0.0f) {
            out.motion[k * 2] /= weight[k];
            out.motion[k * 2 + 1] /= weight[k];
        }
    return out;
}

} // namespace ks::render
