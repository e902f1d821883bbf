#include "item_adder.h"

#include "document/bare_source.h"
#include "document/commands/item_commands.h"
#include "document/commands/set_field_command.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"
#include "number_format.h"

#include <QAction>
#include <QMenu>
#include <QToolBar>
#include <QUndoStack>
#include <QWidget>
#include <algorithm>
#include <cmath>

namespace ks::ui {

namespace {

constexpr double kTravelFrames = 60.0; // a new keyframe's activation -> arrival
constexpr double kHoldFrames = 30.0;
constexpr double kBlendFrames = 30.0; // a new attribute keyframe's blend

sim::Vec3 viewCenter(const doc::Scene& scene)
{
    return {scene.settings.viewCenterX, scene.settings.viewCenterY, 0.0};
}

/// A tenth of the view's height: new regions and obstacles are about that big.
double unit(const doc::Scene& scene)
{
    return 0.1 * scene.settings.viewHeight;
}

QString forceName(sim::ForceKind kind)
{
    switch (kind) {
    case sim::ForceKind::Gravity:
        return QObject::tr("gravity");
    case sim::ForceKind::Wind:
        return QObject::tr("wind");
    case sim::ForceKind::Drag:
        return QObject::tr("drag");
    case sim::ForceKind::Turbulence:
        return QObject::tr("turbulence");
    case sim::ForceKind::Vortex:
        return QObject::tr("vortex");
    case sim::ForceKind::Attractor:
        return QObject::tr("attractor");
    case sim::ForceKind::Buoyancy:
        return QObject::tr("buoyancy");
    }
    return {};
}

QString attributeName(AttributeChoice choice)
{
    switch (choice) {
    case AttributeChoice::Color:
        return QObject::tr("colour");
    case AttributeChoice::Opacity:
        return QObject::tr("opacity");
    case AttributeChoice::Size:
        return QObject::tr("size");
    case AttributeChoice::Velocity:
        return QObject::tr("velocity");
    }
    return {};
}

std::string shapeName(const doc::Scene& scene, std::uint32_t id)
{
    const doc::Shape* s = scene.findShape(id);
    return s && !s->name.empty() ? s->name : "shape " + std::to_string(id);
}

} // namespace

std::optional<std::int64_t> pushExtendingScene(doc::Document* document, const doc::Item& item,
                                               const QString& text)
{
    std::int64_t needed = 0;
    if (const auto* k = std::get_if<doc::Keyframe>(&item)) {
        const bool holds = k->kind != sim::KeyframeKind::Attribute;
        needed =
            static_cast<std::int64_t>(std::ceil(k->arrival + (holds ? k->hold.durationFrames : 0.0))) + 1;
    }
    QUndoStack* undo = document->undoStack();
    if (needed <= document->scene().settings.durationFrames) {
        undo->push(new doc::AddItem(document, item, text));
        return std::nullopt;
    }
    // The item keeps its full travel and hold; the scene grows in the same undo step instead of the
    // arrival being squeezed onto the last frame. Checked first, so a refusal pushes nothing.
    auto* extend = new doc::SetField(document, doc::ItemKind::Settings, 0,
                                     doc::settings_fields::durationFrames.info, needed);
    undo->beginMacro(QObject::tr("%1 (scene extended to %2 frames)").arg(text, formatFrames(needed)));
    undo->push(extend);
    try {
        undo->push(new doc::AddItem(document, item, text));
    } catch (const doc::DocumentError&) {
        undo->endMacro();
        undo->undo();
        throw;
    }
    undo->endMacro();
    return needed;
}

ItemAdder::ItemAdder(doc::Document* document, AddContext context, QWidget* window)
    : QObject(window), m_document(document), m_context(std::move(context)), m_window(window)
{
    createActions(window);
}

void ItemAdder::createActions(QWidget* window)
{
    const auto make = [window](const char* name, const QString& text, auto slot) {
        auto* a = new QAction(text, window);
        a->setObjectName(QString::fromLatin1(name));
        QObject::connect(a, &QAction::triggered, window, slot);
        return a;
    };
    make("actionAddSourceBall", tr("Add &Ball Source"), [this] { addSource(sim::SourceShape::Ball); });
    make("actionAddSourceBox", tr("Add Bo&x Source"), [this] { addSource(sim::SourceShape::Rectangle); });
    make("actionAddSourceDisk", tr("Add &Disk Source"), [this] { addSource(sim::SourceShape::Disk); });
    make("actionAddSourceFromShape", tr("Add Source from &Shape"), [this] { addSourceFromShape(); });
    const std::pair<const char*, sim::ForceKind> forces[] = {
        {"actionAddGravity", sim::ForceKind::Gravity},  {"actionAddWind", sim::ForceKind::Wind},
        {"actionAddDrag", sim::ForceKind::Drag},        {"actionAddTurbulence", sim::ForceKind::Turbulence},
        {"actionAddVortex", sim::ForceKind::Vortex},    {"actionAddAttractor", sim::ForceKind::Attractor},
        {"actionAddBuoyancy", sim::ForceKind::Buoyancy}};
    for (const auto& [name, kind] : forces) {
        const QString label = forceName(kind);
        make(name, label.left(1).toUpper() + label.mid(1), [this, kind = kind] { addForce(kind); });
    }
    make("actionAddPositionKeyframe", tr("&Position Keyframe (selected shape)"),
         [this] { addPositionKeyframe(); });
    make("actionAddColorKeyframe", tr("&Colour Keyframe"),
         [this] { addAttributeKeyframe(AttributeChoice::Color); });
    make("actionAddOpacityKeyframe", tr("&Opacity Keyframe"),
         [this] { addAttributeKeyframe(AttributeChoice::Opacity); });
    make("actionAddSizeKeyframe", tr("Si&ze Keyframe"),
         [this] { addAttributeKeyframe(AttributeChoice::Size); });
    make("actionAddVelocityKeyframe", tr("&Velocity Keyframe"),
         [this] { addAttributeKeyframe(AttributeChoice::Velocity); });
    make("actionAddDensityKeyframe", tr("De&nsity Keyframe (selected shape)"),
         [this] { addDensityKeyframe(); });
    make("actionAddCircleObstacle", tr("&Circle Obstacle"), [this] { addCircleObstacle(); });
    make("actionAddPolygonObstacle", tr("&Polygon Obstacle (selected shape)"),
         [this] { addPolygonObstacle(); });
    make("actionAddSphereObstacle", tr("&Sphere Obstacle"), [this] { addSphereObstacle(); });
    make("actionAddBoxObstacle", tr("&Box Obstacle"), [this] { addBoxObstacle(); });
    make("actionAddMeshObstacle", tr("&Mesh Obstacle (selected mesh shape)"), [this] { addMeshObstacle(); });
}

QMenu* ItemAdder::createMenu(QWidget* parent)
{
    const auto act = [this](const char* name) {
        return m_window->findChild<QAction*>(QString::fromLatin1(name));
    };
    auto* menu = new QMenu(tr("&Add"), parent);
    menu->setObjectName(QStringLiteral("addMenu"));
    QMenu* sources = menu->addMenu(tr("&Source"));
    for (const char* n :
         {"actionAddSourceBall", "actionAddSourceBox", "actionAddSourceDisk", "actionAddSourceFromShape"})
        sources->addAction(act(n));
    QMenu* forces = menu->addMenu(tr("&Force"));
    for (const char* n : {"actionAddGravity", "actionAddWind", "actionAddDrag", "actionAddTurbulence",
                          "actionAddVortex", "actionAddAttractor", "actionAddBuoyancy"})
        forces->addAction(act(n));
    QMenu* keyframes = menu->addMenu(tr("&Keyframe"));
    keyframes->addAction(act("actionAddPositionKeyframe"));
    keyframes->addSeparator();
    for (const char* n : {"actionAddColorKeyframe", "actionAddOpacityKeyframe", "actionAddSizeKeyframe",
                          "actionAddVelocityKeyframe"})
        keyframes->addAction(act(n));
    keyframes->addSeparator();
    keyframes->addAction(act("actionAddDensityKeyframe"));
    QMenu* obstacles = menu->addMenu(tr("&Obstacle"));
    obstacles->addAction(act("actionAddCircleObstacle"));
    obstacles->addAction(act("actionAddPolygonObstacle"));
    obstacles->addSeparator();
    for (const char* n : {"actionAddSphereObstacle", "actionAddBoxObstacle", "actionAddMeshObstacle"})
        obstacles->addAction(act(n));
    return menu;
}

QToolBar* ItemAdder::createToolBar(QWidget* parent)
{
    auto* bar = new QToolBar(tr("Add"), parent);
    bar->setObjectName(QStringLiteral("AddToolBar"));
    for (const char* n : {"actionAddSourceBall", "actionAddSourceBox", "actionAddTurbulence", "actionAddDrag",
                          "actionAddPositionKeyframe", "actionAddColorKeyframe"})
        bar->addAction(m_window->findChild<QAction*>(QString::fromLatin1(n)));
    // Short on the button, whole in the menu and the tooltip: the row has File, Playback and Add.
    m_window->findChild<QAction*>(QStringLiteral("actionAddPositionKeyframe"))->setIconText(tr("Position Keyframe"));
    return bar;
}

std::optional<std::uint32_t> ItemAdder::push(const doc::Item& item, const QString& text)
{
    try {
        if (const auto extended = pushExtendingScene(m_document, item, text))
            emit message(
                tr("%1: the scene was extended to %2 frames so it arrives and holds. Ctrl+Z undoes both.")
                    .arg(text, formatFrames(*extended)));
        else
            emit message(text);
    } catch (const doc::DocumentError& e) {
        emit message(tr("Cannot add: %1").arg(doc::describeError(m_document->scene(), e)));
        return std::nullopt;
    }
    emit added(doc::kindOf(item), doc::idOf(item));
    return doc::idOf(item);
}

std::optional<std::uint32_t> ItemAdder::requireShape(const QString& what)
{
    const auto shape = m_context.selectedShape();
    if (!shape || !m_document->scene().findShape(*shape)) {
        emit message(tr("Select a shape on the canvas first: %1.").arg(what));
        return std::nullopt;
    }
    return shape;
}

std::optional<std::uint32_t> ItemAdder::addSource(sim::SourceShape shape)
{
    const doc::Scene& scene = m_document->scene();
    doc::Source s;
    s.def.id = scene.nextId();
    s.def.shape = shape;
    s.def.center = viewCenter(scene);
    s.def.radius = 2.0 * unit(scene);
    s.def.halfExtents = sim::Vec3(3.0 * unit(scene), 1.5 * unit(scene), 0.0);
    doc::applyBareSourceLook(s);
    // The whole shot: a source added at frame 114 still emits at frame 0 (its Start moves it later).
    s.startFrame = 0.0;
    const char* name = shape == sim::SourceShape::Rectangle ? "box source"
                       : shape == sim::SourceShape::Disk    ? "disk source"
                                                            : "ball source";
    s.def.name = name;
    return push(s, tr("Add %1").arg(QLatin1String(name)));
}

std::optional<std::uint32_t> ItemAdder::addSourceFromShape()
{
    const auto shape = requireShape(tr("the source fills it"));
    if (!shape)
        return std::nullopt;
    const doc::Scene& scene = m_document->scene();
    doc::Source s;
    s.def.id = scene.nextId();
    s.def.shape = sim::SourceShape::Points;
    s.def.name = "source from " + shapeName(scene, *shape);
    s.fromShape = *shape;
    doc::applyBareSourceLook(s, m_context.shapeArea ? m_context.shapeArea(*shape) : std::nullopt);
    s.startFrame = 0.0;
    return push(s, tr("Add %1").arg(QString::fromStdString(s.def.name)));
}

std::optional<std::uint32_t> ItemAdder::addForce(sim::ForceKind kind)
{
    const doc::Scene& scene = m_document->scene();
    doc::Force f;
    f.def.id = scene.nextId();
    f.def.kind = kind;
    f.def.name = forceName(kind).toStdString();
    // The whole shot (frame 0, no end), as a force in a template: keyframes start at the playhead.
    f.startFrame = 0.0;
    f.endFrame.reset();
    switch (kind) {
    case sim::ForceKind::Gravity:
        break; // 1 down
    case sim::ForceKind::Wind:
        f.def.strength = 0.5;
        f.def.direction = sim::Vec3(1.0, 0.0, 0.0);
        break;
    case sim::ForceKind::Drag:
        break; // 0.5/s, still air
    case sim::ForceKind::Turbulence:
        f.def.strength = 1.0;
        f.def.frequency = 2.0;
        f.def.octaves = 2;
        f.def.speed = 0.4;
        break;
    case sim::ForceKind::Vortex:
    case sim::ForceKind::Attractor:
        f.def.center = viewCenter(scene);
        f.def.falloff = unit(scene);
        f.def.strength = 0.5;
        break;
    case sim::ForceKind::Buoyancy:
        f.def.strength = 0.25;
        f.def.direction = sim::Vec3(0.0, 1.0, 0.0);
        f.def.decay = 2.0;
        break;
    }
    return push(f, tr("Add %1").arg(forceName(kind)));
}

std::optional<std::uint32_t> ItemAdder::addPositionKeyframe()
{
    const auto shape = requireShape(tr("the keyframe forms it"));
    if (!shape)
        return std::nullopt;
    const doc::Scene& scene = m_document->scene();
    doc::Keyframe k;
    k.id = scene.nextId();
    k.name = "form " + shapeName(scene, *shape);
    k.kind = sim::KeyframeKind::Position;
    k.activation = std::max(0, m_context.currentFrame());
    k.arrival = k.activation + kTravelFrames;
    k.rMin = 0.2;
    k.hold.durationFrames = kHoldFrames;
    k.target.kind = doc::TargetKind::Shape;
    k.target.shape = *shape;
    k.target.sampling = geometry::SamplingMethod::BlueNoise;
    k.target.assignment = geometry::AssignmentMethod::LeastTravel;
    return push(k, tr("Add %1").arg(QString::fromStdString(k.name)));
}

std::optional<std::uint32_t> ItemAdder::addAttributeKeyframe(AttributeChoice choice)
{
    const doc::Scene& scene = m_document->scene();
    doc::Keyframe k;
    k.id = scene.nextId();
    k.name = attributeName(choice).toStdString();
    k.kind = sim::KeyframeKind::Attribute;
    k.activation = std::max(0, m_context.currentFrame());
    k.arrival = k.activation + kBlendFrames;
    switch (choice) {
    case AttributeChoice::Color: {
        // A colour keyframe changes the hue, not the opacity: its alpha is the first source's, so
        // faint smoke does not turn into a solid disc that shows the colour only at its rim.
        const double alpha = scene.sources.empty() ? doc::kBareSourceOpacity : scene.sources.front().def.color.w();
        k.attributes.color = sim::Vec4(1.0, 0.45, 0.1, alpha);
        break;
    }
    case AttributeChoice::Opacity:
        k.attributes.opacity = 0.5;
        break;
    case AttributeChoice::Size:
        k.attributes.size = 0.05 * unit(scene);
        break;
    case AttributeChoice::Velocity:
        k.attributes.velocity = sim::Vec3(0.0, 0.0, 0.0);
        break;
    }
    return push(k, tr("Add %1 keyframe").arg(attributeName(choice)));
}

std::optional<std::uint32_t> ItemAdder::addDensityKeyframe()
{
    const auto shape = requireShape(tr("it is the target area"));
    if (!shape)
        return std::nullopt;
    const doc::Scene& scene = m_document->scene();
    doc::Keyframe k;
    k.id = scene.nextId();
    k.name = "fill " + shapeName(scene, *shape);
    k.kind = sim::KeyframeKind::Density;
    k.activation = std::max(0, m_context.currentFrame());
    k.arrival = k.activation + kTravelFrames;
    k.hold.durationFrames = kHoldFrames;
    doc::DensityArea area;
    area.shape = *shape;
    area.fraction = 1.0;
    k.density.areas.push_back(area);
    return push(k, tr("Add %1").arg(QString::fromStdString(k.name)));
}

std::optional<std::uint32_t> ItemAdder::addCircleObstacle()
{
    const doc::Scene& scene = m_document->scene();
    doc::Obstacle o;
    o.def.id = scene.nextId();
    o.def.name = "circle obstacle";
    o.def.kind = sim::ObstacleKind::Circle;
    o.def.center = viewCenter(scene);
    o.def.radius = unit(scene);
    return push(o, tr("Add circle obstacle"));
}

std::optional<std::uint32_t> ItemAdder::addPolygonObstacle()
{
    const auto shape = requireShape(tr("the obstacle takes its outline"));
    if (!shape)
        return std::nullopt;
    const doc::Scene& scene = m_document->scene();
    doc::Obstacle o;
    o.def.id = scene.nextId();
    o.def.name = "obstacle " + shapeName(scene, *shape);
    o.def.kind = sim::ObstacleKind::Polygon;
    o.fromShape = *shape;
    return push(o, tr("Add %1").arg(QString::fromStdString(o.def.name)));
}

std::optional<std::uint32_t> ItemAdder::addSphereObstacle()
{
    const doc::Scene& scene = m_document->scene();
    doc::Obstacle o;
    o.def.id = scene.nextId();
    o.def.name = "sphere obstacle";
    o.def.kind = sim::ObstacleKind::Sphere;
    o.def.center = viewCenter(scene);
    o.def.radius = unit(scene);
    return push(o, tr("Add sphere obstacle"));
}

std::optional<std::uint32_t> ItemAdder::addBoxObstacle()
{
    const doc::Scene& scene = m_document->scene();
    doc::Obstacle o;
    o.def.id = scene.nextId();
    o.def.name = "box obstacle";
    o.def.kind = sim::ObstacleKind::Box;
    o.def.center = viewCenter(scene);
    o.def.halfExtents = sim::Vec3::Constant(unit(scene));
    return push(o, tr("Add box obstacle"));
}

std::optional<std::uint32_t> ItemAdder::addMeshObstacle()
{
    const auto shape = requireShape(tr("the obstacle is the inside of a closed mesh shape"));
    if (!shape)
        return std::nullopt;
    const doc::Scene& scene = m_document->scene();
    if (scene.findShape(*shape)->origin != doc::ShapeOrigin::Mesh) {
        emit message(tr("The selected shape is not a mesh: a mesh obstacle needs an imported closed mesh."));
        return std::nullopt;
    }
    doc::Obstacle o;
    o.def.id = scene.nextId();
    o.def.name = "obstacle " + shapeName(scene, *shape);
    o.def.kind = sim::ObstacleKind::Mesh;
    o.fromShape = *shape;
    return push(o, tr("Add %1").arg(QString::fromStdString(o.def.name)));
}

} // namespace ks::ui
