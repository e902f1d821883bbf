#pragma once

#include <QDir>

namespace ks::doc {

struct Scene;

/// Asset files (SVG, image and mesh shapes, text fonts) are named relative to the document's
/// folder. A copy of the document written elsewhere (the editor's recovery copy) must name them
/// absolutely to find them: each relative name becomes `base`'s absolute path of it. Embedded
/// assets and absolute names are left alone.
void makeAssetPathsAbsolute(Scene& scene, const QDir& base);

/// The inverse for files inside `base` (or below it): their absolute names become relative to it
/// again, as they were in the document. Names of files elsewhere stay absolute.
void makeAssetPathsRelative(Scene& scene, const QDir& base);

} // namespace ks::doc
