#include "document/commands/set_value_command.h"

#include "document/document_error.h"
#include "document/json_reading.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"

#include <QJsonArray>

namespace ks::doc {

namespace {

constexpr int kSetValueId = 0x5356; // QUndoCommand::id(): commands of one id may merge

QJsonObject jsonOf(const Document& d, ItemKind kind, std::uint32_t id)
{
    switch (kind) {
    case ItemKind::Settings:
        return SceneWriter::settingsJson(d.scene().settings);
    case ItemKind::ExportSettings:
        return SceneWriter::exportSettingsJson(d.scene().exportSettings);
    default:
        break;
    }
    return std::visit(
        [](const auto& i) -> QJsonObject {
            using T = std::decay_t<decltype(i)>;
            if constexpr (std::is_same_v<T, Source>)
                return SceneWriter::sourceJson(i);
            else if constexpr (std::is_same_v<T, Force>)
                return SceneWriter::forceJson(i);
            else if constexpr (std::is_same_v<T, Shape>)
                return SceneWriter::shapeJson(i);
            else if constexpr (std::is_same_v<T, Obstacle>)
                return SceneWriter::obstacleJson(i);
            else
                return SceneWriter::keyframeJson(i);
        },
        d.item(kind, id));
}

/// `json` with the value at the dotted path `property` ("hold.durationFrames") replaced; missing
/// intermediate objects are created.
QJsonObject withValue(QJsonObject json, const QStringList& keys, const QJsonValue& value)
{
    if (keys.size() == 1) {
        if (value.isUndefined() || value.isNull())
            json.remove(keys.front());
        else
            json.insert(keys.front(), value);
        return json;
    }
    const QJsonObject child = json.value(keys.front()).toObject();
    json.insert(keys.front(), withValue(child, keys.mid(1), value));
    return json;
}

QString itemPath(const Document& d, ItemKind kind, std::uint32_t id)
{
    const Scene& s = d.scene();
    auto find = [&](const char* list, const auto& items, auto idOfItem) {
        for (std::size_t i = 0; i < items.size(); ++i)
            if (idOfItem(items[i]) == id)
                return pathAt(QString::fromLatin1(list), static_cast<qsizetype>(i));
        return QString::fromLatin1(list);
    };
    switch (kind) {
    case ItemKind::Settings: return QStringLiteral("settings");
    case ItemKind::ExportSettings: return QStringLiteral("export");
    case ItemKind::Source: return find("sources", s.sources, [](const Source& x) { return x.def.id; });
    case ItemKind::Force: return find("forces", s.forces, [](const Force& x) { return x.def.id; });
    case ItemKind::Shape: return find("shapes", s.shapes, [](const Shape& x) { return x.id; });
    case ItemKind::Keyframe: return find("keyframes", s.keyframes, [](const Keyframe& x) { return x.id; });
    case ItemKind::Obstacle: return find("obstacles", s.obstacles, [](const Obstacle& x) { return x.def.id; });
    }
    return {};
}

} // namespace

SetValue::SetValue(Document* document, ItemKind kind, std::uint32_t id, const QString& property,
                   const QJsonValue& value, QUndoCommand* parent)
    : QUndoCommand(QObject::tr("Set %1").arg(property), parent), m_document(document), m_kind(kind), m_item(id),
      m_property(property)
{
    const QStringList keys = property.split(QLatin1Char('.'));
    if (property.isEmpty() || keys.contains(QString()))
        throw DocumentError(property, QStringLiteral("is not a property path"));
    if (keys.front() == QLatin1String("id"))
        throw DocumentError(property, QStringLiteral("ids never change"));
    m_before = jsonOf(*document, kind, id);
    m_after = withValue(m_before, keys, value);
    // Validate now, so a bad value is refused before anything is pushed or changed.
    const QString path = itemPath(*document, kind, id);
    const Settings& st = document->scene().settings;
    switch (kind) {
    case ItemKind::Settings: {
        const Settings s = SceneReader::readSettings(m_after, path);
        // Frames of every item must stay on the new grid: check the whole scene against it.
        Scene probe = document->scene();
        probe.settings = s;
        SceneReader::read(SceneWriter::write(probe));
        break;
    }
    case ItemKind::ExportSettings: SceneReader::readExportSettings(m_after, path); break;
    case ItemKind::Source: SceneReader::readSource(m_after, path, st); break;
    case ItemKind::Force: SceneReader::readForce(m_after, path, st); break;
    case ItemKind::Shape: SceneReader::readShape(m_after, path); break;
    case ItemKind::Keyframe: SceneReader::readKeyframe(m_after, path, st); break;
    case ItemKind::Obstacle: SceneReader::readObstacle(m_after, path); break;
    }
}

void SetValue::apply(const QJsonObject& json)
{
    const QString path = itemPath(*m_document, m_kind, m_item);
    const Settings& st = m_document->scene().settings;
    switch (m_kind) {
    case ItemKind::Settings:
        m_document->replaceSettings(SceneReader::readSettings(json, path), m_property);
        break;
    case ItemKind::ExportSettings:
        m_document->replaceExportSettings(SceneReader::readExportSettings(json, path), m_property);
        break;
    case ItemKind::Source: m_document->replaceItem(SceneReader::readSource(json, path, st), m_property); break;
    case ItemKind::Force: m_document->replaceItem(SceneReader::readForce(json, path, st), m_property); break;
    case ItemKind::Shape: m_document->replaceItem(SceneReader::readShape(json, path), m_property); break;
    case ItemKind::Keyframe: m_document->replaceItem(SceneReader::readKeyframe(json, path, st), m_property); break;
    case ItemKind::Obstacle: m_document->replaceItem(SceneReader::readObstacle(json, path), m_property); break;
    }
}

void SetValue::redo()
{
    apply(m_after);
}

void SetValue::undo()
{
    apply(m_before);
}

int SetValue::id() const
{
    return kSetValueId;
}

bool SetValue::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const SetValue*>(other);
    if (o->m_kind != m_kind || o->m_item != m_item || o->m_property != m_property)
        return false;
    m_after = o->m_after;
    return true;
}

} // namespace ks::doc
