#include "document/commands/set_play_range_command.h"

#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"

namespace ks::doc {

SetPlayRange::SetPlayRange(Document* document, std::optional<std::int64_t> in, std::optional<std::int64_t> out)
    : m_document(document), m_inBefore(document->scene().settings.playIn),
      m_outBefore(document->scene().settings.playOut), m_inAfter(in), m_outAfter(out)
{
    setText(in ? QObject::tr("Set Play Range %1-%2").arg(*in).arg(out.value_or(*in))
               : QObject::tr("Clear Play Range"));
    Scene probe = document->scene();
    probe.settings.playIn = in;
    probe.settings.playOut = out;
    checkEdit(probe, ItemKind::Settings, 0);
}

bool SetPlayRange::holds(const Document* document, std::optional<std::int64_t> in, std::optional<std::int64_t> out)
{
    const Settings& s = document->scene().settings;
    return s.playIn == in && s.playOut == out;
}

void SetPlayRange::apply(std::optional<std::int64_t> in, std::optional<std::int64_t> out)
{
    Settings s = m_document->scene().settings;
    s.playIn = in;
    s.playOut = out;
    m_document->replaceSettings(s, QString::fromLatin1(settings_fields::playIn.info.key));
}

void SetPlayRange::redo()
{
    apply(m_inAfter, m_outAfter);
}

void SetPlayRange::undo()
{
    apply(m_inBefore, m_outBefore);
}

} // namespace ks::doc
