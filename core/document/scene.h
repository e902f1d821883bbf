#pragma once

#include "document/marker.h"
#include "geometry/assignment.h"
#include "geometry/bezier_path.h"
#include "geometry/mesh_sampling.h"
#include "geometry/sampling.h"
#include "geometry/shape.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "sim/force_def.h"
#include "geometry/morph.h"
#include "sim/keyframe_def.h"
#include "sim/obstacle_def.h"
#include "sim/plausibility_def.h"
#include "sim/source_def.h"
#include "sim/animation.h"

#include <QByteArray>
#include <QString>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ks::doc {

/// An item's animated fields (issue 25), by field key (a force's strength, direction): times in frames.
/// A field in here holds this animation instead of its plain value (which then keeps the first
/// key's value, for what reads it without a time); a field not in here is plain, as before.
using Animations = std::map<std::string, sim::Animation>;

/// Where an asset's bytes come from: a file relative to the document, or embedded (base64 in JSON).
struct Asset
{
    QString file;    ///< relative to the document's folder (absolute paths are accepted too)
    QByteArray data; ///< embedded bytes; wins over file when not empty

    bool embedded() const { return !data.isEmpty(); }
    bool operator==(const Asset&) const = default;
};

/// Scene-wide settings. Times are in FRAMES (what the user sees); the scene builder converts them
/// to steps with sim::TimeGrid.
struct Settings
{
    int fps = 30;
    int substeps = 4;
    std::int64_t durationFrames = 240;
    std::uint64_t seed = 1;
    int width = 1280;  ///< output frame, pixels
    int height = 720;
    /// Linear RGBA; alpha 0 is a transparent background.
    std::array<double, 4> background{0.0, 0.0, 0.0, 1.0};
    /// The view rectangle in scene units: centred on (viewCenterX, viewCenterY), viewHeight tall,
    /// as wide as the frame's aspect ratio makes it.
    double viewCenterX = 0.0;
    double viewCenterY = 0.0;
    double viewHeight = 2.0;
    /// Sprite look (render::RenderSettings).
    render::BlendMode blend = render::BlendMode::Additive;
    double softness = 0.6;
    double exposure = 1.0;
    double sizeMultiplier = 1.0;
    double minRadiusPx = 0.75;
    /// The volumetric look (render::Shading, render::Light); additive ignores these.
    render::Shading shading = render::Shading::Additive;
    std::vector<render::Light> lights;
    Eigen::Vector3d ambient{0.0, 0.0, 0.0};
    double absorption = 1.0;
    double phaseG = 0.0;
    double emission = 0.0;
    /// Look effects (render::MotionBlurSettings, DepthOfFieldSettings, GlowSettings); the defaults
    /// are off.
    double motionBlurShutter = 0.0; ///< degrees, 0..720
    int motionBlurSamples = 8;
    double dofFocusDistance = 0.0; ///< scene units; 0 = off
    double dofFStop = 0.0;         ///< 0 = off
    double glowThreshold = 1.0;
    double glowRadius = 0.0; ///< pixels; 0 = off
    double glowIntensity = 0.0;
    /// What each particle is drawn as (render::SpriteSettings): its kind, the picture of an image
    /// sprite, a random turn per particle and a spin.
    render::SpriteKind spriteKind = render::SpriteKind::Disc;
    Asset spriteImage;
    double spriteRotationJitter = 0.0; ///< degrees, 0..180
    double spriteSpin = 0.0;           ///< degrees per second
    /// The render camera in 3D; unset: the 2D camera of the view rectangle (looking down -z). Its
    /// move is its animated fields in `animations` (settings_fields::cameraMotionOf).
    std::optional<render::Camera3D> camera;
    /// Named frames on the timeline's ruler, in increasing frame order (cosmetic).
    std::vector<Marker> markers;
    /// The editor's in/out play range (inclusive frames), both set or both unset (cosmetic).
    std::optional<std::int64_t> playIn;
    std::optional<std::int64_t> playOut;
    Animations animations; ///< look fields (exposure, sizeMultiplier) and the camera's
    /// The soundtrack (issue 28): a sound file relative to the document (empty: none), heard from
    /// frame `audioOffsetFrames` of the shot (negative: its start is cut), at `audioGain`.
    /// Reading a document never decodes it: a missing file is reported where the sound is used.
    QString audioFile;
    std::int64_t audioOffsetFrames = 0;
    double audioGain = 1.0;
    /// The analysis's band cut-offs (audio::AnalysisSettings): low < audioLowHz <= mid < audioHighHz.
    double audioLowHz = 200.0;
    double audioHighHz = 2000.0;

    bool operator==(const Settings&) const = default;
};

enum class ShapeOrigin {
    Drawn, ///< Bézier paths drawn in the editor, in scene units before placement
    Text,  ///< glyph outlines of a string in a font
    Svg,   ///< the filled area of an SVG document
    Image, ///< a thresholded image: contours as a shape, pixels as targets with their colours
    Mesh,  ///< a triangle mesh (OBJ, PLY, STL, OFF): a 3D target, on its surface or in its volume
};

/// Text origin: importers::TextDef without the platform parts.
struct TextOrigin
{
    QString text;
    QString fontFamily = QStringLiteral("DejaVu Sans");
    Asset fontFile;          ///< optional .ttf/.otf; overrides fontFamily when set
    double pixelSize = 100.0; ///< em size in import units (placement scales it)
    int weight = 400;
    bool italic = false;

    bool operator==(const TextOrigin&) const = default;
};

enum class ImageChannel { Alpha, Luminance, Darkness }; ///< importers::ImageChannel

/// Image origin: importers::ImageTargetDef without the placement.
struct ImageOrigin
{
    ImageChannel channel = ImageChannel::Alpha;
    double threshold = 0.5;
    int stride = 1;            ///< every stride-th pixel when count is 0
    std::uint64_t count = 0;   ///< exactly this many inside pixels (0: by stride)
    std::uint64_t seed = 0;

    bool operator==(const ImageOrigin&) const = default;
};

/// Mesh origin: how the mesh is filled and the parts of its placement beyond the plane's. The mesh
/// is first turned by rotationXDegrees about x, then rotationYDegrees about y (about its bounding
/// box centre); then the shape's Placement applies to x and y as for any shape (the fit sees the
/// xy bounds), its fit and scale scaling z too, a fit also centring z on 0; last z moves by offsetZ.
struct MeshOrigin
{
    geometry::MeshFill fill = geometry::MeshFill::Surface;
    double rotationXDegrees = 0.0;
    double rotationYDegrees = 0.0;
    double offsetZ = 0.0;
    QString format; ///< with embedded data: obj, ply, stl or off (a file's comes from its name)

    bool operator==(const MeshOrigin&) const = default;
};

/// A planar shape's optional depth: with `depth` > 0 a position keyframe onto the shape forms the
/// solid it sweeps from z - depth / 2 to z + depth / 2 about the keyframe's target z (geometry::
/// extrude), filled by `fill`. Depth is in scene units, after the placement. Sources, obstacles,
/// density areas and morphs see the flat shape.
struct Extrusion
{
    double depth = 0.0; ///< 0: flat (a shape in the plane)
    geometry::MeshFill fill = geometry::MeshFill::Volume;

    bool operator==(const Extrusion&) const = default;
};

/// The imported shape, in import units, is first fitted into `fit` (when set, uniform scale,
/// centred, `fitMargin` kept free), then scaled by `scale`, rotated by `rotationDegrees`
/// (counter-clockwise, y up) about the origin and moved by (offsetX, offsetY).
struct Placement
{
    std::optional<geometry::Bounds> fit;
    double fitMargin = 0.0;
    double scale = 1.0;
    double rotationDegrees = 0.0;
    double offsetX = 0.0;
    double offsetY = 0.0;

    bool operator==(const Placement&) const = default;
};

/// A target shape with a stable id, a name and its origin. Only the fields of its origin are used.
struct Shape
{
    std::uint32_t id = 0;
    std::string name;
    ShapeOrigin origin = ShapeOrigin::Drawn;
    geometry::BezierShape paths; ///< Drawn: the paths and their fill rule
    TextOrigin text;          ///< Text
    Asset asset;              ///< Svg, Image, Mesh: the file or embedded bytes
    bool outlineStrokes = true; ///< Svg: strokes count as area (else stroke-only elements are left out)
    double svgMinOpacity = 0.0; ///< Svg: fills and strokes drawn less opaque than this are left out
    ImageOrigin image;        ///< Image
    MeshOrigin mesh;          ///< Mesh
    Extrusion extrusion;      ///< Drawn, Text, Svg
    Placement placement;

    bool operator==(const Shape&) const = default;
};

/// A particle source. `def` is the engine's SourceDef in scene units; its startStep is unused
/// (0) because the document keeps the time in frames. With `fromShape` set the source emits one
/// particle per point of that shape (image pixels with their colours, or `def.count` points
/// sampled inside any other shape) and def.shape is Points.
struct Source
{
    sim::SourceDef def;
    double startFrame = 0.0;
    std::optional<std::uint32_t> fromShape;
    Animations animations; ///< not read by the engine yet (issue 25)

    bool operator==(const Source&) const = default;
};

/// A force: the engine's ForceDef with its time window in frames (windowStart/End unused).
struct Force
{
    sim::ForceDef def;
    double startFrame = 0.0;
    std::optional<double> endFrame; ///< none: forever
    Animations animations; ///< strength, direction, falloff, frequency, speed

    bool operator==(const Force&) const = default;
};

enum class TargetKind {
    Points,   ///< explicit points (optionally coloured)
    Snapshot, ///< where the selected particles were at `snapshotFrame` (dissolve and reform)
    Shape,    ///< a uniform sample inside shape `shape` (paper §5, boundary keyframe)
    Image,    ///< the pixels of image shape `shape`, with their colours
};

/// Where a position keyframe sends its particles; shapes are referenced by id.
struct Target
{
    TargetKind kind = TargetKind::Shape;
    std::vector<sim::Vec3> points;
    std::vector<sim::Vec4> colors;
    sim::PointPairing pairing = sim::PointPairing::InOrder;
    double snapshotFrame = 0.0;
    std::uint32_t shape = 0;
    double z = 0.0;
    geometry::SamplingMethod sampling = geometry::SamplingMethod::UniformRandom;
    geometry::AssignmentMethod assignment = geometry::AssignmentMethod::Random;
    /// Shape targets: morph boundary to boundary from this shape (placed like any shape) to
    /// `shape` (paper §5); becomes sim::TargetDef::morphSource.
    std::optional<std::uint32_t> morphFrom;
    geometry::MorphDef morph; ///< with morphFrom
    /// Shape targets on an SVG shape: each particle takes the colour the SVG is drawn with at its
    /// destination (becomes sim::TargetDef::shapeColors). Off by default.
    bool colorsFromShape = false;

    bool operator==(const Target&) const = default;
};

/// Stay formed for `durationFrames` after arrival (sim::HoldDef in frames).
struct Hold
{
    double durationFrames = 0.0;
    double stiffness = 200.0;
    double jitter = 0.0;

    bool operator==(const Hold&) const = default;
};

enum class AreaKind {
    Shape,  ///< shape `shape`: a plane shape at depth z, or a closed mesh shape's volume
    Box,    ///< the axis-aligned box |p - center| <= halfExtents per axis
    Sphere, ///< the ball of `radius` around `center`
};

/// One target area of a density keyframe: a shape referenced by id, or a box or sphere.
struct DensityArea
{
    std::uint32_t shape = 0; ///< Shape
    double z = 0.0;          ///< Shape, in the plane
    std::uint64_t count = 0;
    double fraction = 0.0;
    AreaKind kind = AreaKind::Shape;
    sim::Vec3 center{0.0, 0.0, 0.0};      ///< Box, Sphere
    sim::Vec3 halfExtents{0.5, 0.5, 0.5}; ///< Box
    double radius = 0.5;                  ///< Sphere

    bool operator==(const DensityArea&) const = default;
};

struct Density
{
    std::vector<DensityArea> areas;
    sim::DensityMethod method = sim::DensityMethod::CenterOfMass;
    int maxDepth = 24;

    bool operator==(const Density&) const = default;
};

/// A keyframe of any kind, times in frames. Attribute keyframes may take per-particle colours
/// from an image shape (`colorsFromImage`), e.g. the image morph's colour change back.
struct Keyframe
{
    std::uint32_t id = 0;
    std::string name;
    sim::KeyframeKind kind = sim::KeyframeKind::Position;
    bool enabled = true;
    double activation = 0.0; ///< frames
    double arrival = 1.0;    ///< frames, > activation
    sim::WeightDef weight;
    double rMin = 0.0;
    bool arriveAtRest = false; ///< position and density keyframes: also meet zero velocity at arrival
    sim::SelectionDef selection; ///< its region is in scene units, group a source id
    Target target;
    Hold hold;
    sim::ReleaseDef release;
    sim::AttributeDef attributes;
    std::optional<std::uint32_t> colorsFromImage;
    Density density;
    /// Position and density keyframes (paper §6). window and cadence are in STEPS, not frames.
    sim::PlausibilityDef plausibility;
    Animations animations; ///< attribute targets: attributes.color, .opacity, .size, .velocity

    bool operator==(const Keyframe&) const = default;
};

/// A solid the particles bounce off, which also defines plausibility's viability test hc. `def` is
/// the engine's ObstacleDef in scene units. A Polygon obstacle takes its area from shape
/// `fromShape` (a drawn shape, an SVG, text; placed like any shape) and def.shape stays empty in
/// the document; a Mesh obstacle takes its closed mesh from the mesh shape `fromShape` (def.mesh
/// stays empty); a Circle, Sphere or Box needs no shape (def.center, def.radius, def.halfExtents).
struct Obstacle
{
    sim::ObstacleDef def;
    std::optional<std::uint32_t> fromShape;

    bool operator==(const Obstacle&) const = default;
};

/// What `keyswarm render` and the editor's export dialog produce by default.
struct ExportSettings
{
    bool png = true;
    bool ply = false;
    bool csv = false;
    bool exr = false;              ///< linear half-float RGBA OpenEXR frames
    bool vdb = false;              ///< an OpenVDB fog volume per frame
    std::optional<double> voxelSize; ///< the volume's voxel edge in scene units; none: one pixel
    QString video;                 ///< "" none, else a file name ending .mp4 or .gif
    std::optional<std::int64_t> firstFrame; ///< none: 0
    std::optional<std::int64_t> lastFrame;  ///< none: durationFrames - 1

    bool operator==(const ExportSettings&) const = default;
};

/// The whole project: plain values, items reached by their stable ids.
struct Scene
{
    Settings settings;
    std::vector<Source> sources;
    std::vector<Force> forces;
    std::vector<Shape> shapes;
    std::vector<Keyframe> keyframes;
    std::vector<Obstacle> obstacles;
    ExportSettings exportSettings;

    Shape* findShape(std::uint32_t id);
    const Shape* findShape(std::uint32_t id) const;
    Source* findSource(std::uint32_t id);
    const Source* findSource(std::uint32_t id) const;
    Force* findForce(std::uint32_t id);
    const Force* findForce(std::uint32_t id) const;
    Keyframe* findKeyframe(std::uint32_t id);
    const Keyframe* findKeyframe(std::uint32_t id) const;
    Obstacle* findObstacle(std::uint32_t id);
    const Obstacle* findObstacle(std::uint32_t id) const;
    /// An id no item of any kind uses yet (ids are unique across kinds, which keeps ChangeEvents
    /// and selections unambiguous).
    std::uint32_t nextId() const;

    bool operator==(const Scene&) const = default;
};

/// The camera of a scene's frame (view rectangle + frame size).
render::Camera cameraOf(const Settings& settings);
/// The render settings of a scene's look (threads left at 0: the caller decides).
render::RenderSettings renderSettingsOf(const Settings& settings);


} // namespace ks::doc
