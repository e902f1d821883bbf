#include "geometry/color_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ks::geometry {
namespace {

std::array<double, 4> unit(const std::array<std::uint8_t, 4>& px)
{
    return {px[0] / 255.0, px[1] / 255.0, px[2] / 255.0, px[3] / 255.0};
}

} // namespace

std::array<double, 4> colorAt(const ColorRaster& r, const Point& p)
{
    const auto& m = r.toPixel;
    const double u = m[0] * p.x() + m[1] * p.y() + m[2];
    const double v = m[3] * p.x() + m[4] * p.y() + m[5];
    if (!std::isfinite(u) || !std::isfinite(v))
        return unit(r.fallback);
    const long ci = static_cast<long>(std::floor(std::clamp(u, -1e9, 1e9)));
    const long cj = static_cast<long>(std::floor(std::clamp(v, -1e9, 1e9)));
    for (long reach = 1; reach <= 64; reach *= 4) {
        int bestAlpha = 0;
        long bestDist = std::numeric_limits<long>::max();
        const std::array<std::uint8_t, 4>* best = nullptr;
        for (long j = std::max(cj - reach, 0L); j <= std::min(cj + reach, long(r.height) - 1); ++j) {
            for (long i = std::max(ci - reach, 0L); i <= std::min(ci + reach, long(r.width) - 1); ++i) {
                const auto& px = r.pixels[static_cast<std::size_t>(j * r.width + i)];
                const long dist = (i - ci) * (i - ci) + (j - cj) * (j - cj);
                if (px[3] > bestAlpha || (px[3] == bestAlpha && px[3] > 0 && dist < bestDist)) {
                    bestAlpha = px[3];
                    bestDist = dist;
                    best = &px;
                }
            }
        }
        if (best)
            return unit(*best);
    }
    return unit(r.fallback);
}

} // namespace ks::geometry
