#pragma once

#include "document/document.h"

#include <QUndoCommand>
#include <optional>

namespace ks::doc {

/// Sets the saved in/out play range (settings.playRange.in / .out) together in one undo step;
/// nullopt/nullopt clears it. Checked in the constructor (DocumentError naming the field). Cosmetic.
class SetPlayRange : public QUndoCommand
{
public:
    SetPlayRange(Document* document, std::optional<std::int64_t> in, std::optional<std::int64_t> out);
    /// Whether the document already has this range (nothing to push).
    static bool holds(const Document* document, std::optional<std::int64_t> in, std::optional<std::int64_t> out);

    void redo() override;
    void undo() override;

private:
    void apply(std::optional<std::int64_t> in, std::optional<std::int64_t> out);

    Document* m_document;
    std::optional<std::int64_t> m_inBefore, m_outBefore, m_inAfter, m_outAfter;
};

} // namespace ks::doc
