#include "document/commands/light_commands.h"

#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"

namespace ks::doc {

ChangeLights::ChangeLights(Document* document, const QString& text, std::vector<render::Light> lights)
    : QUndoCommand(text), m_document(document), m_before(document->scene().settings.lights),
      m_after(std::move(lights))
{
    Scene probe = document->scene();
    probe.settings.lights = m_after;
    checkEdit(probe, ItemKind::Settings, 0);
}

ChangeLights* ChangeLights::addLight(Document* document)
{
    std::vector<render::Light> lights = document->scene().settings.lights;
    render::Light light;
    if (lights.empty()) {
        light.direction = {-0.6, -0.5, -0.6};
        light.intensity = 1.5;
    } else {
        light.direction = {0.7, 0.2, -0.5};
        light.color = {0.7, 0.8, 1.0};
        light.intensity = 0.4;
    }
    lights.push_back(light);
    return new ChangeLights(document, QObject::tr("Add Light"), std::move(lights));
}

ChangeLights* ChangeLights::removeLight(Document* document, std::size_t index)
{
    std::vector<render::Light> lights = document->scene().settings.lights;
    if (index >= lights.size())
        return nullptr;
    lights.erase(lights.begin() + static_cast<std::ptrdiff_t>(index));
    return new ChangeLights(document, QObject::tr("Remove Light %1").arg(index + 1), std::move(lights));
}

ChangeLights* ChangeLights::editLight(Document* document, std::size_t index, const render::Light& light)
{
    std::vector<render::Light> lights = document->scene().settings.lights;
    if (index >= lights.size() || lights[index] == light)
        return nullptr;
    lights[index] = light;
    return new ChangeLights(document, QObject::tr("Edit Light %1").arg(index + 1), std::move(lights));
}

void ChangeLights::apply(const std::vector<render::Light>& lights)
{
    Settings s = m_document->scene().settings;
    s.lights = lights;
    m_document->replaceSettings(s, QString::fromLatin1(settings_fields::lights.info.key));
}

void ChangeLights::redo()
{
    apply(m_after);
}

void ChangeLights::undo()
{
    apply(m_before);
}

} // namespace ks::doc
