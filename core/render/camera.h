#pragma once

#include <QString>

namespace ks::render {

/// Maps the y-up scene plane onto a y-down image: the image shows `visibleHeight` scene units
/// vertically around (centerX, centerY), with square pixels. Never mirrored: scene +x is image
/// right, scene +y is image up.
struct Camera
{
    double centerX = 0.0;
    double centerY = 0.0;
    double visibleHeight = 2.0; ///< scene units spanned by the image height
    int width = 1280;           ///< output pixels
    int height = 720;

    /// Largest accepted output side; beyond it a frame would not fit an RGBA float buffer sanely.
    static constexpr int kMaxSide = 16384;

    double pixelsPerUnit() const { return static_cast<double>(height) / visibleHeight; }
    /// Continuous pixel coordinates: pixel (i, j) covers [i, i+1) x [j, j+1), its centre is +0.5.
    double toPixelX(double x) const { return (x - centerX) * pixelsPerUnit() + 0.5 * width; }
    double toPixelY(double y) const { return 0.5 * height - (y - centerY) * pixelsPerUnit(); }

    /// The camera that shows the scene rectangle [minX, maxX] x [minY, maxY] whole, centred, with
    /// `margin` (a fraction of the image, e.g. 0.05) left free on the tighter side.
    static Camera fitting(double minX, double minY, double maxX, double maxY, int width, int height,
                          double margin = 0.05);

    /// Empty when usable, else a message naming the offending field.
    QString validate() const;
};

} // namespace ks::render
