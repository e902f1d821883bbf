#include "document/commands/set_soundtrack_command.h"

#include "document/fields/item_fields.h"

#include <QFileInfo>

namespace ks::doc {

SetSoundtrack::SetSoundtrack(Document* document, Track track)
    : m_document(document), m_before(current(document)), m_after(std::move(track))
{
    setText(m_after.file.isEmpty() ? QObject::tr("Remove Soundtrack")
                                   : QObject::tr("Import Audio %1").arg(QFileInfo(m_after.file).fileName()));
    Scene probe = document->scene();
    probe.settings.audioFile = m_after.file;
    probe.settings.audioOffsetFrames = m_after.offsetFrames;
    probe.settings.audioGain = m_after.gain;
    checkEdit(probe, ItemKind::Settings, 0);
}

SetSoundtrack::Track SetSoundtrack::current(const Document* document)
{
    const Settings& s = document->scene().settings;
    return {s.audioFile, s.audioOffsetFrames, s.audioGain};
}

void SetSoundtrack::apply(const Track& track)
{
    Settings s = m_document->scene().settings;
    s.audioFile = track.file;
    s.audioOffsetFrames = track.offsetFrames;
    s.audioGain = track.gain;
    m_document->replaceSettings(s, QStringLiteral("audio"));
}

void SetSoundtrack::redo()
{
    apply(m_after);
}

void SetSoundtrack::undo()
{
    apply(m_before);
}

} // namespace ks::doc
