#include "document/scene.h"

#include <algorithm>

namespace ks::doc {

namespace {

template <typename T>
T* findById(std::vector<T>& items, std::uint32_t id)
{
    for (auto& item : items)
        if (item.id == id)
            return &item;
    return nullptr;
}

template <typename T>
T* findByDefId(std::vector<T>& items, std::uint32_t id)
{
    for (auto& item : items)
        if (item.def.id == id)
            return &item;
    return nullptr;
}

} // namespace

Shape* Scene::findShape(std::uint32_t id) { return findById(shapes, id); }
const Shape* Scene::findShape(std::uint32_t id) const { return findById(const_cast<std::vector<Shape>&>(shapes), id); }
Keyframe* Scene::findKeyframe(std::uint32_t id) { return findById(keyframes, id); }
const Keyframe* Scene::findKeyframe(std::uint32_t id) const
{
    return findById(const_cast<std::vector<Keyframe>&>(keyframes), id);
}
Source* Scene::findSource(std::uint32_t id) { return findByDefId(sources, id); }
const Source* Scene::findSource(std::uint32_t id) const
{
    return findByDefId(const_cast<std::vector<Source>&>(sources), id);
}
Force* Scene::findForce(std::uint32_t id) { return findByDefId(forces, id); }
const Force* Scene::findForce(std::uint32_t id) const { return findByDefId(const_cast<std::vector<Force>&>(forces), id); }
Obstacle* Scene::findObstacle(std::uint32_t id) { return findByDefId(obstacles, id); }
const Obstacle* Scene::findObstacle(std::uint32_t id) const
{
    return findByDefId(const_cast<std::vector<Obstacle>&>(obstacles), id);
}

std::uint32_t Scene::nextId() const
{
    std::uint32_t next = 1;
    for (const auto& s : sources)
        next = std::max(next, s.def.id + 1);
    for (const auto& f : forces)
        next = std::max(next, f.def.id + 1);
    for (const auto& s : shapes)
        next = std::max(next, s.id + 1);
    for (const auto& k : keyframes)
        next = std::max(next, k.id + 1);
    for (const auto& o : obstacles)
        next = std::max(next, o.def.id + 1);
    return next;
}

render::Camera cameraOf(const Settings& settings)
{
    render::Camera camera;
    camera.centerX = settings.viewCenterX;
    camera.centerY = settings.viewCenterY;
    camera.visibleHeight = settings.viewHeight;
    camera.width = settings.width;
    camera.height = settings.height;
    camera.view3d = settings.camera;
    return camera;
}

render::RenderSettings renderSettingsOf(const Settings& settings)
{
    render::RenderSettings r;
    for (int i = 0; i < 4; ++i)
        r.background[static_cast<std::size_t>(i)] = static_cast<float>(settings.background[static_cast<std::size_t>(i)]);
    r.blend = settings.blend;
    r.softness = static_cast<float>(settings.softness);
    r.exposure = static_cast<float>(settings.exposure);
    r.sizeMultiplier = static_cast<float>(settings.sizeMultiplier);
    r.minRadiusPx = static_cast<float>(settings.minRadiusPx);
    r.shading = settings.shading;
    r.lights = settings.lights;
    for (int c = 0; c < 3; ++c)
        r.ambient[static_cast<std::size_t>(c)] = static_cast<float>(settings.ambient[c]);
    r.absorption = static_cast<float>(settings.absorption);
    r.phaseG = static_cast<float>(settings.phaseG);
    r.emission = static_cast<float>(settings.emission);
    r.motionBlur.shutterDegrees = static_cast<float>(settings.motionBlurShutter);
    r.motionBlur.samples = settings.motionBlurSamples;
    r.depthOfField.focusDistance = static_cast<float>(settings.dofFocusDistance);
    r.depthOfField.fStop = static_cast<float>(settings.dofFStop);
    r.glow.threshold = static_cast<float>(settings.glowThreshold);
    r.glow.radius = static_cast<float>(settings.glowRadius);
    r.glow.intensity = static_cast<float>(settings.glowIntensity);
    // The picture of an image sprite is decoded by loadSpriteImage (document/sprite_asset.h).
    r.sprite.kind = settings.spriteKind;
    r.sprite.rotationJitter = static_cast<float>(settings.spriteRotationJitter);
    r.sprite.spin = static_cast<float>(settings.spriteSpin);
    r.sprite.seed = settings.seed;
    return r;
}

} // namespace ks::doc
