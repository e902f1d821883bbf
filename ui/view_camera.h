#pragma once

#include "render/camera.h"

#include <Eigen/Core>
#include <QPointF>
#include <QRectF>
#include <QSize>

namespace ks::ui {

/// The three axis views (numpad 1, 7 and 3 in Blender): looking down -z, -y and -x.
enum class AxisView
{
    Front,
    Top,
    Side
};

/// The viewport's camera: it orbits a target point. Scene y points up and z toward the viewer;
/// widget y points down; every conversion between the two goes through here so the GL shader, the
/// overlay and mouse handling agree.
///
/// The orientation is a turntable: `yaw` turns around the scene y axis, `pitch` tilts up to +-90
/// degrees (yaw 0, pitch 0 looks down -z with +y up: the 2D view). `viewHeight` is the scene height
/// seen at the target's depth; in perspective the eye stands at the distance where the target plane
/// shows exactly that height, so switching projection keeps the framing of the target plane.
class ViewCamera
{
public:
    QPointF center() const { return {m_target.x(), m_target.y()}; }
    const Eigen::Vector3d& target() const { return m_target; }
    double viewHeight() const { return m_viewHeight; }
    /// Moves the target in x, y; its z stays.
    void setCenter(QPointF center);
    void setTarget(const Eigen::Vector3d& target);
    /// Visible scene height; clamped to a sane positive range so zooming can never produce NaN.
    void setViewHeight(double height);

    double yaw() const { return m_yaw; }     ///< radians
    double pitch() const { return m_pitch; } ///< radians, in [-pi/2, pi/2]
    /// Non-finite angles are ignored; pitch is clamped to +-pi/2, yaw wrapped to (-pi, pi].
    void setOrientation(double yaw, double pitch);
    void setAxisView(AxisView view);
    bool isPerspective() const { return m_perspective; }
    void setPerspective(bool perspective) { m_perspective = perspective; }
    /// Vertical field of view of the perspective projection, degrees in (0, 180).
    double fieldOfView() const { return m_fovDegrees; }
    void setFieldOfView(double degrees);
    /// Yaw 0, pitch 0, orthographic: the 2D view, where the scene's z does not move a particle.
    bool isFrontOrthographic() const { return m_yaw == 0.0 && m_pitch == 0.0 && !m_perspective; }

    /// The camera's axes in scene space: right, up, and back (from the target toward the eye).
    Eigen::Vector3d right() const;
    Eigen::Vector3d up() const;
    Eigen::Vector3d back() const;
    /// Eye to target: where the target plane shows `viewHeight` at the field of view.
    double distance() const;
    Eigen::Vector3d eye() const { return m_target + back() * distance(); }
    /// Scene point to camera space relative to the target: x right, y up, z toward the eye.
    Eigen::Vector3d toView(const Eigen::Vector3d& scene) const;

    /// Scene units per widget pixel at the target's depth for a widget of the given size.
    double unitsPerPixel(QSize widget) const;
    /// Focal length in pixels of the perspective projection for an image `heightPx` tall.
    double focalPixels(double heightPx) const;
    /// Widget pixel (y down, origin top-left) to the point of the target plane (through the target,
    /// facing the camera) under it.
    Eigen::Vector3d widgetToTargetPlane(QPointF pixel, QSize widget) const;
    /// x, y of widgetToTargetPlane: in the 2D view, the scene point under the pixel.
    QPointF widgetToScene(QPointF pixel, QSize widget) const;
    /// Scene point to widget pixel; false when it lies behind a perspective eye (nothing written).
    bool project(const Eigen::Vector3d& scene, QSize widget, QPointF* pixel) const;
    /// The drawing-plane point (x, y, 0) to widget pixel (y down). Behind a perspective eye the result
    /// is meaningless; project() says so.
    QPointF sceneToWidget(QPointF scene, QSize widget) const;

    /// Shift the view by a mouse drag of `pixels` so the target plane follows the cursor.
    void panByPixels(QPointF pixels, QSize widget);
    /// Turn around the target by a mouse drag: the widget's height is half a turn.
    void orbitByPixels(QPointF pixels, QSize widget);
    /// Zoom by `factor` (>1 zooms in) keeping the target-plane point under `pixel` fixed.
    void zoomAt(QPointF pixel, double factor, QSize widget);
    /// Frame `rect` (scene units) with a margin fraction on each side; the orientation stays.
    void fit(const QRectF& rect, QSize widget, double margin = 0.05);
    /// Frame the sphere around the box [lo, hi] from the current direction, with a margin fraction.
    void frameBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, QSize widget, double margin = 0.05);

    /// The 2D export camera showing exactly what the 2D view shows on a `pixels`-sized image.
    render::Camera toRenderCamera(QSize pixels) const;
    /// The 3D render camera seeing what this view sees (same eye, target, up and field of view or
    /// orthographic height) on an image of the view's aspect.
    render::Camera3D toCamera3D() const;

private:
    Eigen::Vector3d m_target{0.0, 0.0, 0.0};
    double m_viewHeight = 2.0;
    double m_yaw = 0.0;
    double m_pitch = 0.0;
    bool m_perspective = false;
    double m_fovDegrees = 40.0;
};

} // namespace ks::ui
