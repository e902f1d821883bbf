#pragma once

#include "geometry/shape.h"

#include <QByteArray>
#include <QString>
#include <array>
#include <cstdint>
#include <vector>

namespace ks::importers {

/// Which pixel value decides "inside": alpha (transparent PNGs), luminance (light on dark) or
/// darkness = 1 - luminance composited over white (dark logo on white paper).
enum class ImageChannel
{
    Alpha,
    Luminance,
    Darkness
};

struct ImageTargetDef
{
    QString file{};    ///< image path (any format Qt reads); used when data is empty
    QByteArray data{}; ///< encoded image bytes (win over file)
    ImageChannel channel = ImageChannel::Alpha;
    double threshold = 0.5;       ///< a pixel is inside when its channel value >= threshold (0..1]
    int stride = 1;               ///< imageTargets: every stride-th pixel in x and y (when count == 0)
    std::size_t count = 0;        ///< imageTargets: exactly this many inside pixels, picked at random
    std::uint64_t seed = 0;       ///< for the pick by count
    geometry::Bounds sceneRect{}; ///< fit the image rectangle into it (empty: pixel units, y up)
    double margin = 0.0;          ///< kept free inside sceneRect
};

/// One target per sampled pixel (the paper's image morph): position and the pixel's colour.
struct ImageTargets
{
    std::vector<geometry::Point> positions;
    std::vector<std::array<float, 4>> colours; ///< straight (non-premultiplied) RGBA in [0, 1]
    int width = 0;
    int height = 0;
    double pixelSize = 1.0; ///< scene size of one pixel
};

/// Pixel centres of the inside pixels, y up, fitted with the whole image rectangle into sceneRect,
/// in row-major order (top row first). Throws ImportError naming the file for unreadable images,
/// bad parameters, no inside pixel, or a count above the number of inside pixels.
ImageTargets imageTargets(const ImageTargetDef& def);

/// The thresholded image's contours (marching squares through pixel centres, 8-connected inside
/// pixels) as a validated shape, in the same frame as imageTargets(def).
geometry::Shape imageShape(const ImageTargetDef& def);

} // namespace ks::importers
