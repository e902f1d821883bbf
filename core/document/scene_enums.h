#pragma once

#include "document/json_reading.h"
#include "document/scene.h"

namespace ks::doc {

// The JSON spellings of every enum of the format, shared by SceneReader and SceneWriter.

inline EnumNames<render::BlendMode> blendNames()
{
    static constexpr std::pair<const char*, render::BlendMode> kNames[] = {{"additive", render::BlendMode::Additive}, {"alpha", render::BlendMode::Alpha}};
    return kNames;
}

inline EnumNames<render::Shading> shadingNames()
{
    static constexpr std::pair<const char*, render::Shading> kNames[] = {{"additive", render::Shading::Additive}, {"volumetric", render::Shading::Volumetric}};
    return kNames;
}

inline EnumNames<render::SpriteKind> spriteKindNames()
{
    static constexpr std::pair<const char*, render::SpriteKind> kNames[] = {{"disc", render::SpriteKind::Disc}, {"gaussian", render::SpriteKind::Gaussian}, {"image", render::SpriteKind::Image}};
    return kNames;
}

inline EnumNames<render::LightKind> lightKindNames()
{
    static constexpr std::pair<const char*, render::LightKind> kNames[] = {{"directional", render::LightKind::Directional}, {"point", render::LightKind::Point}};
    return kNames;
}

inline EnumNames<render::Projection> projectionNames()
{
    static constexpr std::pair<const char*, render::Projection> kNames[] = {{"perspective", render::Projection::Perspective}, {"orthographic", render::Projection::Orthographic}};
    return kNames;
}

inline EnumNames<sim::SourceShape> sourceShapeNames()
{
    static constexpr std::pair<const char*, sim::SourceShape> kNames[] = {{"ball", sim::SourceShape::Ball}, {"disk", sim::SourceShape::Disk},
            {"rectangle", sim::SourceShape::Rectangle}, {"points", sim::SourceShape::Points}};
    return kNames;
}

inline EnumNames<sim::EmissionMode> emissionNames()
{
    static constexpr std::pair<const char*, sim::EmissionMode> kNames[] = {{"allAtStart", sim::EmissionMode::AllAtStart}, {"rate", sim::EmissionMode::Rate}};
    return kNames;
}

inline EnumNames<sim::ForceKind> forceKindNames()
{
    static constexpr std::pair<const char*, sim::ForceKind> kNames[] = {{"gravity", sim::ForceKind::Gravity}, {"wind", sim::ForceKind::Wind}, {"drag", sim::ForceKind::Drag},
            {"turbulence", sim::ForceKind::Turbulence}, {"vortex", sim::ForceKind::Vortex},
            {"attractor", sim::ForceKind::Attractor}, {"buoyancy", sim::ForceKind::Buoyancy}};
    return kNames;
}

/// A key's interpolation in an animation (document/animation_json.h).
inline EnumNames<sim::Interpolation> interpolationNames()
{
    static constexpr std::pair<const char*, sim::Interpolation> kNames[] = {
        {"constant", sim::Interpolation::Constant}, {"linear", sim::Interpolation::Linear},
        {"bezier", sim::Interpolation::Bezier}};
    return kNames;
}

inline EnumNames<sim::RegionKind> regionKindNames()
{
    static constexpr std::pair<const char*, sim::RegionKind> kNames[] = {{"everywhere", sim::RegionKind::Everywhere}, {"sphere", sim::RegionKind::Sphere},
            {"box", sim::RegionKind::Box}};
    return kNames;
}

inline EnumNames<ShapeOrigin> originNames()
{
    static constexpr std::pair<const char*, ShapeOrigin> kNames[] = {{"drawn", ShapeOrigin::Drawn}, {"text", ShapeOrigin::Text}, {"svg", ShapeOrigin::Svg},
            {"image", ShapeOrigin::Image}, {"mesh", ShapeOrigin::Mesh}};
    return kNames;
}

inline EnumNames<geometry::MeshFill> meshFillNames()
{
    static constexpr std::pair<const char*, geometry::MeshFill> kNames[] = {{"surface", geometry::MeshFill::Surface},
            {"volume", geometry::MeshFill::Volume}};
    return kNames;
}

inline EnumNames<geometry::FillRule> fillRuleNames()
{
    static constexpr std::pair<const char*, geometry::FillRule> kNames[] = {{"nonzero", geometry::FillRule::NonZero},
            {"evenOdd", geometry::FillRule::EvenOdd}};
    return kNames;
}

inline EnumNames<ImageChannel> channelNames()
{
    static constexpr std::pair<const char*, ImageChannel> kNames[] = {{"alpha", ImageChannel::Alpha}, {"luminance", ImageChannel::Luminance},
            {"darkness", ImageChannel::Darkness}};
    return kNames;
}

inline EnumNames<sim::KeyframeKind> keyframeKindNames()
{
    static constexpr std::pair<const char*, sim::KeyframeKind> kNames[] = {{"position", sim::KeyframeKind::Position}, {"attribute", sim::KeyframeKind::Attribute},
            {"density", sim::KeyframeKind::Density}};
    return kNames;
}

inline EnumNames<sim::SelectionMode> selectionModeNames()
{
    static constexpr std::pair<const char*, sim::SelectionMode> kNames[] = {{"all", sim::SelectionMode::All}, {"fraction", sim::SelectionMode::Fraction},
            {"count", sim::SelectionMode::Count}, {"idRange", sim::SelectionMode::IdRange},
            {"region", sim::SelectionMode::Region}, {"group", sim::SelectionMode::Group}};
    return kNames;
}

inline EnumNames<sim::WeightFunction> weightNames()
{
    static constexpr std::pair<const char*, sim::WeightFunction> kNames[] = {{"linear", sim::WeightFunction::Linear}, {"easeInOut", sim::WeightFunction::EaseInOut},
            {"constant", sim::WeightFunction::Constant}, {"curve", sim::WeightFunction::Curve}};
    return kNames;
}

/// An attribute keyframe's easing (sim/easing.h).
inline EnumNames<sim::EasingCurve> easingCurveNames()
{
    static constexpr std::pair<const char*, sim::EasingCurve> kNames[] = {
        {"linear", sim::EasingCurve::Linear}, {"easeIn", sim::EasingCurve::EaseIn},
        {"easeOut", sim::EasingCurve::EaseOut}, {"easeInOut", sim::EasingCurve::EaseInOut},
        {"hold", sim::EasingCurve::Hold}, {"bezier", sim::EasingCurve::Bezier}};
    return kNames;
}

inline EnumNames<TargetKind> targetKindNames()
{
    static constexpr std::pair<const char*, TargetKind> kNames[] = {{"points", TargetKind::Points}, {"snapshot", TargetKind::Snapshot}, {"shape", TargetKind::Shape},
            {"image", TargetKind::Image}};
    return kNames;
}

inline EnumNames<sim::PointPairing> pairingNames()
{
    static constexpr std::pair<const char*, sim::PointPairing> kNames[] = {{"inOrder", sim::PointPairing::InOrder}, {"assign", sim::PointPairing::Assign}};
    return kNames;
}

inline EnumNames<geometry::SamplingMethod> samplingNames()
{
    static constexpr std::pair<const char*, geometry::SamplingMethod> kNames[] = {{"uniformRandom", geometry::SamplingMethod::UniformRandom},
            {"blueNoise", geometry::SamplingMethod::BlueNoise}};
    return kNames;
}

inline EnumNames<geometry::AssignmentMethod> assignmentNames()
{
    static constexpr std::pair<const char*, geometry::AssignmentMethod> kNames[] = {
        {"random", geometry::AssignmentMethod::Random}, {"leastTravel", geometry::AssignmentMethod::LeastTravel}};
    return kNames;
}

inline EnumNames<AreaKind> areaKindNames()
{
    static constexpr std::pair<const char*, AreaKind> kNames[] = {
        {"shape", AreaKind::Shape}, {"box", AreaKind::Box}, {"sphere", AreaKind::Sphere}};
    return kNames;
}

inline EnumNames<sim::DensityMethod> densityMethodNames()
{
    static constexpr std::pair<const char*, sim::DensityMethod> kNames[] = {{"centerOfMass", sim::DensityMethod::CenterOfMass},
            {"randomDestination", sim::DensityMethod::RandomDestination}};
    return kNames;
}

inline EnumNames<sim::ObstacleKind> obstacleKindNames()
{
    static constexpr std::pair<const char*, sim::ObstacleKind> kNames[] = {{"circle", sim::ObstacleKind::Circle},
                                                                          {"polygon", sim::ObstacleKind::Polygon},
                                                                          {"sphere", sim::ObstacleKind::Sphere},
                                                                          {"box", sim::ObstacleKind::Box},
                                                                          {"mesh", sim::ObstacleKind::Mesh}};
    return kNames;
}

/// The JSON spelling of `value` in `names`.
template <typename E>
QString enumName(EnumNames<E> names, E value)
{
    for (const auto& [text, v] : names)
        if (v == value)
            return QLatin1String(text);
    return {};
}

} // namespace ks::doc
