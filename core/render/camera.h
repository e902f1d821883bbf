#pragma once

#include <Eigen/Core>
#include <QString>
#include <optional>

namespace ks::render {

enum class Projection
{
    Perspective,
    Orthographic
};

/// A camera in 3D: the eye at `position` looks at `target`; `up` picks the roll (it need not be
/// square to the view direction, only not parallel to it). Perspective: `fovDegrees` is the vertical
/// field of view; orthographic: `orthoHeight` scene units span the image height. The image is never
/// mirrored: camera right is image right, camera up is image up.
struct Camera3D
{
    Eigen::Vector3d position{0.0, 0.0, 5.0};
    Eigen::Vector3d target{0.0, 0.0, 0.0};
    Eigen::Vector3d up{0.0, 1.0, 0.0};
    Projection projection = Projection::Perspective;
    double fovDegrees = 40.0;
    double orthoHeight = 2.0;

    bool operator==(const Camera3D&) const = default;

    /// Empty when usable, else "field: reason" with the field one of position, target, up, fov,
    /// orthoHeight (position equal to target, up parallel to the view direction, fov outside (0, 180)).
    QString validate() const;
};

/// A Camera3D resolved for projecting: an orthonormal frame and the scale at which scene units
/// become pixels on a `height`-pixel image.
struct Projector
{
    Eigen::Vector3d eye, right, up, forward; ///< forward: from the eye toward the target
    bool perspective = true;
    double focalPx = 1.0;       ///< perspective: pixels per scene unit at depth 1
    double pixelsPerUnit = 1.0; ///< orthographic
    double nearDepth = 0.0;     ///< perspective: nearer than this a particle is not drawn
    double halfWidth = 0.0, halfHeight = 0.0;

    /// Requires camera.validate() to be empty.
    Projector(const Camera3D& camera, int width, int height);
    /// Depth along `forward` (larger is farther) of a scene point.
    double depth(const Eigen::Vector3d& p) const { return (p - eye).dot(forward); }
    /// Continuous pixel of a scene point and the pixels per scene unit there (radius scale); false
    /// when it is behind a perspective eye or nearer than nearDepth.
    bool toPixel(const Eigen::Vector3d& p, double* px, double* py, double* scale) const;
};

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
    /// Set: the image is this 3D camera's view and the 2D mapping above is not used.
    std::optional<Camera3D> view3d;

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
