#pragma once

#include "document/document.h"

#include <QUndoCommand>
#include <vector>

namespace ks::doc {

/// Replaces the volumetric look's lights (settings.lights) in one undo step: a light added,
/// removed or edited. Checked in the constructor as reading a file would check it (DocumentError
/// naming the field, e.g. settings.look.lights[1].intensity; nothing pushed).
class ChangeLights : public QUndoCommand
{
public:
    ChangeLights(Document* document, const QString& text, std::vector<render::Light> lights);

    /// A new light after the others: the first a key light from the upper right and front, others
    /// a dimmer fill from the other side.
    static ChangeLights* addLight(Document* document);
    /// Removes light `index`; nullptr when there is none.
    static ChangeLights* removeLight(Document* document, std::size_t index);
    /// Light `index` becomes `light`; nullptr when there is none or nothing changes.
    static ChangeLights* editLight(Document* document, std::size_t index, const render::Light& light);

    void redo() override;
    void undo() override;

private:
    void apply(const std::vector<render::Light>& lights);

    Document* m_document;
    std::vector<render::Light> m_before, m_after;
};

} // namespace ks::doc
