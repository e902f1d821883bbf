#include "document/document.h"

#include "document/asset_paths.h"

#include "document/fields/common_fields.h"
#include "document/fields/item_fields.h"

#include "document/document_error.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace ks::doc {

namespace {

template <typename T>
std::vector<T>& listOf(Scene& scene);
template <>
std::vector<Source>& listOf<Source>(Scene& s) { return s.sources; }
template <>
std::vector<Force>& listOf<Force>(Scene& s) { return s.forces; }
template <>
std::vector<Shape>& listOf<Shape>(Scene& s) { return s.shapes; }
template <>
std::vector<Keyframe>& listOf<Keyframe>(Scene& s) { return s.keyframes; }
template <>
std::vector<Obstacle>& listOf<Obstacle>(Scene& s) { return s.obstacles; }

std::uint32_t itemId(const Source& s) { return s.def.id; }
std::uint32_t itemId(const Force& f) { return f.def.id; }
std::uint32_t itemId(const Shape& s) { return s.id; }
std::uint32_t itemId(const Keyframe& k) { return k.id; }
std::uint32_t itemId(const Obstacle& o) { return o.def.id; }

std::int64_t floorFrame(double f)
{
    return static_cast<std::int64_t>(std::floor(f));
}

QString kindName(ItemKind kind)
{
    switch (kind) {
    case ItemKind::Source: return QStringLiteral("source");
    case ItemKind::Force: return QStringLiteral("force");
    case ItemKind::Shape: return QStringLiteral("shape");
    case ItemKind::Keyframe: return QStringLiteral("keyframe");
    case ItemKind::Obstacle: return QStringLiteral("obstacle");
    case ItemKind::Settings: return QStringLiteral("settings");
    case ItemKind::ExportSettings: return QStringLiteral("export settings");
    }
    return {};
}

template <typename T>
int indexOf(const std::vector<T>& list, std::uint32_t id)
{
    for (std::size_t i = 0; i < list.size(); ++i)
        if (itemId(list[i]) == id)
            return static_cast<int>(i);
    return -1;
}

bool usesShape(const Keyframe& k, std::uint32_t id)
{
    if (k.kind == sim::KeyframeKind::Position)
        return ((k.target.kind == TargetKind::Shape || k.target.kind == TargetKind::Image) && k.target.shape == id)
            || (k.target.kind == TargetKind::Shape && k.target.morphFrom == id);
    if (k.kind == sim::KeyframeKind::Attribute)
        return k.colorsFromImage == id;
    return std::any_of(k.density.areas.begin(), k.density.areas.end(), [&](const DensityArea& a) {
        return a.kind == AreaKind::Shape && a.shape == id;
    });
}

} // namespace

ItemKind kindOf(const Item& item)
{
    static constexpr ItemKind kKinds[] = {ItemKind::Source, ItemKind::Force, ItemKind::Shape, ItemKind::Keyframe,
                                          ItemKind::Obstacle};
    return kKinds[item.index()];
}

std::uint32_t idOf(const Item& item)
{
    return std::visit([](const auto& i) { return itemId(i); }, item);
}

Document::Document(QObject* parent) : QObject(parent) {}

Document::Document(Scene scene, QObject* parent) : QObject(parent), m_scene(std::move(scene)) {}

QDir Document::baseDir() const
{
    return m_filePath.isEmpty() ? QDir::current() : QFileInfo(m_filePath).absoluteDir();
}

void Document::resetScene(Scene scene, const QString& filePath)
{
    m_undo.clear();
    m_scene = std::move(scene);
    m_filePath = filePath;
    m_undo.setClean();
    ChangeEvent e;
    e.action = ChangeAction::Reset;
    emit changed(e);
}

void Document::load(const QString& path)
{
    Scene scene = SceneReader::readFile(path);
    makeAssetPathsAbsolute(scene, QFileInfo(path).absoluteDir());
    resetScene(std::move(scene), path);
}

QStringList Document::save(const QString& path)
{
    Scene written = m_scene;
    const QStringList outside = makeAssetPathsRelative(written, QFileInfo(path).absoluteDir());
    SceneWriter::writeFile(written, path);
    m_filePath = path;
    m_undo.setClean();
    return outside;
}

std::int64_t Document::firstFrameOf(const Item& item) const
{
    return std::visit(
        [&](const auto& i) -> std::int64_t {
            using T = std::decay_t<decltype(i)>;
            if constexpr (std::is_same_v<T, Source>) {
                return floorFrame(i.startFrame);
            } else if constexpr (std::is_same_v<T, Force>) {
                return floorFrame(i.startFrame);
            } else if constexpr (std::is_same_v<T, Keyframe>) {
                double f = i.activation;
                if (i.kind == sim::KeyframeKind::Position && i.target.kind == TargetKind::Snapshot)
                    f = std::min(f, i.target.snapshotFrame);
                return floorFrame(f);
            } else if constexpr (std::is_same_v<T, Obstacle>) {
                return 0; // free particles meet it from the first frame on
            } else {
                for (const auto& o : m_scene.obstacles)
                    if (o.fromShape == i.id)
                        return 0;
                double f = static_cast<double>(m_scene.settings.durationFrames);
                for (const auto& s : m_scene.sources)
                    if (s.fromShape == i.id)
                        f = std::min(f, s.startFrame);
                for (const auto& k : m_scene.keyframes)
                    if (usesShape(k, i.id))
                        f = std::min(f, k.activation);
                return floorFrame(f);
            }
        },
        item);
}

void Document::insertItem(const Item& item, int index)
{
    std::visit(
        [&](const auto& i) {
            using T = std::decay_t<decltype(i)>;
            auto& list = listOf<T>(m_scene);
            if (m_scene.findShape(itemId(i)) || m_scene.findSource(itemId(i)) || m_scene.findForce(itemId(i))
                || m_scene.findKeyframe(itemId(i)) || m_scene.findObstacle(itemId(i)))
                throw DocumentError(QLatin1String(keys::id), QStringLiteral("%1 is already used").arg(itemId(i)));
            const int at = index < 0 ? static_cast<int>(list.size()) : std::min(index, static_cast<int>(list.size()));
            list.insert(list.begin() + at, i);
        },
        item);
    ChangeEvent e;
    e.kind = kindOf(item);
    e.action = ChangeAction::Added;
    e.id = idOf(item);
    e.firstFrame = firstFrameOf(item);
    emit changed(e);
}

std::pair<Item, int> Document::takeItem(ItemKind kind, std::uint32_t id)
{
    Item taken = item(kind, id);
    // The shape's first frame must be computed while its users still point at it.
    const std::int64_t first = firstFrameOf(taken);
    int index = -1;
    std::visit(
        [&](const auto& i) {
            using T = std::decay_t<decltype(i)>;
            auto& list = listOf<T>(m_scene);
            index = indexOf(list, id);
            list.erase(list.begin() + index);
        },
        taken);
    ChangeEvent e;
    e.kind = kind;
    e.action = ChangeAction::Removed;
    e.id = id;
    e.firstFrame = first;
    emit changed(e);
    return {std::move(taken), index};
}

int Document::moveItem(ItemKind kind, std::uint32_t id, int index)
{
    const Item moved = item(kind, id);
    int from = -1;
    std::visit(
        [&](const auto& i) {
            using T = std::decay_t<decltype(i)>;
            auto& list = listOf<T>(m_scene);
            from = indexOf(list, id);
            const int to = std::clamp(index, 0, static_cast<int>(list.size()) - 1);
            list.erase(list.begin() + from);
            list.insert(list.begin() + to, i);
        },
        moved);
    ChangeEvent e;
    e.kind = kind;
    e.action = ChangeAction::Modified;
    e.id = id;
    e.firstFrame = firstFrameOf(moved);
    emit changed(e);
    return from;
}

void Document::replaceItem(const Item& replacement, const QString& property)
{
    const Item before = item(kindOf(replacement), idOf(replacement));
    std::visit(
        [&](const auto& i) {
            using T = std::decay_t<decltype(i)>;
            auto& list = listOf<T>(m_scene);
            list[static_cast<std::size_t>(indexOf(list, itemId(i)))] = i;
        },
        replacement);
    ChangeEvent e;
    e.kind = kindOf(replacement);
    e.action = ChangeAction::Modified;
    e.id = idOf(replacement);
    e.property = property;
    e.firstFrame = std::min(firstFrameOf(before), firstFrameOf(replacement));
    const FieldInfo* field = findField(e.kind, property);
    e.affectsSimulation = !(field && field->cosmetic);
    emit changed(e);
}

void Document::replaceSettings(const Settings& settings, const QString& property)
{
    const Settings before = m_scene.settings;
    m_scene.settings = settings;
    ChangeEvent e;
    e.kind = ItemKind::Settings;
    e.property = property;
    // The look, the frame size and the view change pictures, not the simulation.
    auto simulated = [](const Settings& s) { return std::tie(s.fps, s.substeps, s.seed); };
    e.affectsSimulation = simulated(before) != simulated(settings);
    if (!e.affectsSimulation && before.durationFrames != settings.durationFrames)
        e.firstFrame = std::min(before.durationFrames, settings.durationFrames);
    emit changed(e);
}

void Document::replaceExportSettings(const ExportSettings& settings, const QString& property)
{
    m_scene.exportSettings = settings;
    ChangeEvent e;
    e.kind = ItemKind::ExportSettings;
    e.property = property;
    e.affectsSimulation = false;
    emit changed(e);
}

Item Document::item(ItemKind kind, std::uint32_t id) const
{
    switch (kind) {
    case ItemKind::Source:
        if (const auto* s = m_scene.findSource(id))
            return *s;
        break;
    case ItemKind::Force:
        if (const auto* f = m_scene.findForce(id))
            return *f;
        break;
    case ItemKind::Shape:
        if (const auto* s = m_scene.findShape(id))
            return *s;
        break;
    case ItemKind::Keyframe:
        if (const auto* k = m_scene.findKeyframe(id))
            return *k;
        break;
    case ItemKind::Obstacle:
        if (const auto* o = m_scene.findObstacle(id))
            return *o;
        break;
    case ItemKind::Settings:
    case ItemKind::ExportSettings:
        break;
    }
    throw DocumentError(QString(), QStringLiteral("no %1 with id %2").arg(kindName(kind)).arg(id));
}

QStringList Document::usersOfShape(std::uint32_t id) const
{
    QStringList users;
    for (const auto& s : m_scene.sources)
        if (s.fromShape == id)
            users << QStringLiteral("source %1").arg(s.def.id);
    for (const auto& k : m_scene.keyframes)
        if (usesShape(k, id))
            users << QStringLiteral("keyframe %1").arg(k.id);
    for (const auto& o : m_scene.obstacles)
        if (o.fromShape == id)
            users << QStringLiteral("obstacle %1").arg(o.def.id);
    return users;
}

} // namespace ks::doc
