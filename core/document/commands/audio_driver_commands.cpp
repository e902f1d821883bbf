#include "document/commands/audio_driver_commands.h"

#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/soundtrack.h"

namespace ks::doc {

namespace {

QString label(const FieldInfo& field)
{
    return QString::fromUtf8(field.label);
}

} // namespace

const sim::AudioDriver* fieldDriver(const Scene& scene, ItemKind kind, std::uint32_t id,
                                    const FieldInfo& field)
{
    const sim::Animation* a = fieldAnimation(scene, kind, id, field);
    return a && a->audio ? &*a->audio : nullptr;
}

SetFieldAnimation* driveWithSound(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                  const sim::AudioDriver& driver)
{
    // As the file reads a driver: one key, `min` at frame 0, under the driver.
    sim::Animation a;
    a.components = 1;
    a.audio = driver;
    sim::AnimationKey k;
    k.value[0] = driver.min[0];
    a.keys.push_back(k);
    const bool editing = fieldDriver(document->scene(), kind, id, field) != nullptr;
    auto* c = new SetFieldAnimation(document, kind, id, field, std::move(a));
    c->setText(editing ? QObject::tr("Edit the Sound Driver of %1").arg(label(field))
                       : QObject::tr("Drive %1 with Sound").arg(label(field)));
    return c;
}

SetFieldAnimation* removeDriver(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field)
{
    if (!fieldDriver(document->scene(), kind, id, field))
        throw DocumentError(pathOf(itemPath(document->scene(), kind, id), field),
                            QStringLiteral("is not driven by the sound"));
    auto* c = new SetFieldAnimation(document, kind, id, field, std::nullopt);
    c->setText(QObject::tr("Remove the Sound Driver of %1").arg(label(field)));
    return c;
}

SetFieldAnimation* bakeDriverToKeys(Document* document, ItemKind kind, std::uint32_t id,
                                    const FieldInfo& field)
{
    const Scene& scene = document->scene();
    const QString path = pathOf(itemPath(scene, kind, id), field);
    const sim::Animation* a = fieldAnimation(scene, kind, id, field);
    if (!a || !a->audio)
        throw DocumentError(path, QStringLiteral("is not driven by the sound"));
    Soundtrack soundtrack(scene.settings, document->baseDir());
    auto* c = new SetFieldAnimation(document, kind, id, field, soundtrack.resolve(*a, path));
    c->setText(QObject::tr("Bake the Sound Driver of %1 to Keys").arg(label(field)));
    return c;
}

} // namespace ks::doc
