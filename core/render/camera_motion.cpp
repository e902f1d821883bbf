#include "render/camera_motion.h"

namespace ks::render {

namespace {

Eigen::Vector3d vectorAt(const sim::Animation& a, double frame)
{
    const sim::AnimationValue v = a.evaluate(frame);
    return {v[0], v[1], v[2]};
}

} // namespace

Camera3D CameraMotion::at(const Camera3D& base, double frame) const
{
    Camera3D camera = base;
    if (position)
        camera.position = vectorAt(*position, frame);
    if (target)
        camera.target = vectorAt(*target, frame);
    if (up)
        camera.up = vectorAt(*up, frame);
    if (fov)
        camera.fovDegrees = fov->evaluate1(frame);
    if (orthoHeight)
        camera.orthoHeight = orthoHeight->evaluate1(frame);
    return camera;
}

} // namespace ks::render
