#pragma once

#include "geometry/shape.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ks::geometry {

/// An RGBA picture laid over the plane (an SVG's own rendering): where a target's particles take
/// their colours from. Plain data, so the engine can hold it without Qt.
struct ColorRaster
{
    int width = 0;
    int height = 0;
    /// Row-major from the top row, straight (not premultiplied) RGBA, 8 bits each.
    std::vector<std::array<std::uint8_t, 4>> pixels;
    /// Scene point (x, y) to pixel coordinates: u = m[0] x + m[1] y + m[2], v = m[3] x + m[4] y + m[5];
    /// pixel (i, j) covers [i, i + 1) x [j, j + 1).
    std::array<double, 6> toPixel{1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    /// What a point far from every painted pixel takes: the mean colour of the painted ones.
    std::array<std::uint8_t, 4> fallback{0, 0, 0, 0};

    bool empty() const { return pixels.empty(); }
    bool operator==(const ColorRaster&) const = default;
};

/// The colour at `p` in [0, 1] (value / 255, no transfer curve, as image targets take theirs):
/// the most opaque of p's pixel and its 8 neighbours, p's own pixel first among equals. So a point
/// on an anti-aliased outline takes the fill's own colour and opacity and a translucent fill keeps
/// its alpha (next to an opaque fill, for one pixel, it takes that one's). When none of them is
/// painted, the search widens to 4, 16 and 64 pixels, then gives `fallback`.
std::array<double, 4> colorAt(const ColorRaster& raster, const Point& p);

} // namespace ks::geometry
