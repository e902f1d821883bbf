#pragma once

#include "document/document.h"
#include "geometry/path_booleans.h"

#include <QDir>
#include <QString>

#include <cstdint>
#include <vector>

class QUndoCommand;

namespace ks::ui {

/// The Path menu's operations as undo commands, one step each; the canvas pushes them. Each
/// throws doc::DocumentError with a message for the status bar when it cannot apply (too few
/// shapes, nothing left, a shape still used elsewhere, an outline that does not import).

/// "Union", "Difference", ... as the menu says them.
QString booleanName(geometry::BooleanOp op);

/// `op` on the placed outlines of `shapes` (the first picked first: a difference is it minus the
/// others). The first shape becomes the drawn result (its id, name and users kept, its curves
/// where they survive whole), the others are removed.
QUndoCommand* booleanCommand(doc::Document* document, const QDir& assetDir, const std::vector<std::uint32_t>& shapes,
                             geometry::BooleanOp op);

/// Path > Object to Path: each text or imported shape of `shapes` becomes a drawn shape with its
/// outline as editable Bézier paths (same id, name and users; placed in scene units). Drawn shapes
/// are left as they are; none to convert is an error.
QUndoCommand* objectToPathCommand(doc::Document* document, const QDir& assetDir,
                                  const std::vector<std::uint32_t>& shapes);

} // namespace ks::ui
