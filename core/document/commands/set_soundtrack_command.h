#pragma once

#include "document/document.h"

#include <QUndoCommand>

namespace ks::doc {

/// The document's soundtrack (settings.audio.file / offsetFrames / gain) set together in one undo
/// step: File > Import Audio, or clearing it (an empty file). Checked in the constructor as reading
/// a file would check it (DocumentError naming the field; nothing pushed).
class SetSoundtrack : public QUndoCommand
{
public:
    struct Track
    {
        QString file; ///< absolute in the editor (written relative to the document's folder)
        std::int64_t offsetFrames = 0;
        double gain = 1.0;
        bool operator==(const Track&) const = default;
    };
    SetSoundtrack(Document* document, Track track);
    static Track current(const Document* document);

    void redo() override;
    void undo() override;

private:
    void apply(const Track& track);

    Document* m_document;
    Track m_before, m_after;
};

} // namespace ks::doc
