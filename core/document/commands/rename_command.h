#pragma once

#include "document/document.h"

#include <QUndoCommand>

namespace ks::doc {

/// Renames an item (one undo step). Renaming a shape also renames what is named after it: a
/// keyframe, source or obstacle that refers to the shape and is called "<words> <old name>" or
/// `<words> "<old name>"` ("form Hi", `form "Hi"`, "fill Hi", "obstacle Hi") becomes
/// "<words> <new name>"; an item renamed by hand ("my keyframe") keeps its name. The edits are
/// SetField children, each checked in its constructor: a refused name throws DocumentError and
/// nothing is pushed.
class RenameItem : public QUndoCommand
{
public:
    RenameItem(Document* document, ItemKind kind, std::uint32_t id, const QString& name);
    /// How many other items the rename carries along.
    int followers() const { return childCount() - 1; }
};

/// The name an item named after shape `from` takes when the shape becomes `to`, or "" when `name`
/// is not named after it ("form Hi" -> "form Hello", `form "Hi"` -> `form "Hello"`).
QString followedName(const QString& name, const QString& from, const QString& to);

} // namespace ks::doc
