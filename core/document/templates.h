#pragma once

#include "document/scene.h"

#include <QString>
#include <cstdint>
#include <vector>

namespace ks::doc {

/// The starting points File > New offers. Each is a real document built from the model types
/// (no example file is copied); every one passes checkScene and builds with toSceneDef.
enum class TemplateKind
{
    SmokeFormsText,
    SandPoursIntoShape,
    ImageDissolveAndReform,
    MorphAToB,
    MillionParticles,
    Empty
};

/// What the gallery shows of a template.
struct TemplateInfo
{
    TemplateKind kind;
    QString title;       ///< "Smoke forms text"
    QString description; ///< one line for the gallery
    bool asksForText;    ///< the text template asks for its string
    std::uint64_t particles; ///< the count the gallery suggests
};

/// Every template, in the gallery's order (the first is what Enter picks).
std::vector<TemplateInfo> templates();

/// What a template is made with; only the text template reads `text`.
struct TemplateOptions
{
    QString text = QStringLiteral("Hello");
    std::uint64_t particles = 6000;
};

/// The template's scene. Throws DocumentError for an empty text or a count out of range.
Scene makeTemplate(TemplateKind kind, const TemplateOptions& options = {});

/// A ball of smoke in gravity-free air (buoyancy, drag, turbulence) forms `options.text`, holds,
/// releases; an attribute keyframe turns it from grey smoke to a warm colour while it forms.
Scene smokeFormsText(const TemplateOptions& options);
/// Sand falls from a box under gravity and settles into a star, at rest.
Scene sandPoursIntoShape(const TemplateOptions& options);
/// The bundled emblem image (embedded) falls apart under gravity and wind, then reforms with its
/// colours.
Scene imageDissolveAndReform(const TemplateOptions& options);
/// A square of smoke morphs boundary to boundary into a triangle (paper §5), kept near the
/// in-between outline by plausibility.
Scene morphAToB(const TemplateOptions& options);
/// A million particles (the editor-at-scale scene, issue 14): a ball of smoke swirls in one-octave
/// turbulence and gathers into a ring, holds and drifts apart, at 24 fps. Targets are sampled
/// uniformly and assigned at random (blue noise and least travel at a million are many seconds of
/// work at the keyframe's activation; at this density the swarm looks the same).
Scene millionParticles(const TemplateOptions& options);
/// The particle count millionParticles() is made for.
inline constexpr std::uint64_t kMillionParticles = 1'000'000;
/// Default settings, no items.
Scene emptyScene();

/// The text template's keyframes, for the editor and tests: the position keyframe forming the text
/// and the attribute keyframe carrying the colour.
inline constexpr std::uint32_t kTemplateFormKeyframe = 6;
inline constexpr std::uint32_t kTemplateColourKeyframe = 7;

} // namespace ks::doc
