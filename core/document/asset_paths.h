#pragma once

#include "document/scene.h"

#include <QDir>
#include <QStringList>

namespace ks::doc {

/// The editor keeps every asset file of an open document absolute (an import stores the file the
/// user chose, an opened document's relative paths are resolved against its folder), so the model
/// means the same files whichever folder it is saved to or recovered from. Writing makes them
/// relative again where they lie below the document's folder (the file format's convention).

/// Every file an asset of `scene` names (SVG, image, mesh, font, soundtrack), resolved against `base`;
/// embedded assets and files inside Qt resources (":/...") are left as they are.
void makeAssetPathsAbsolute(Scene& scene, const QDir& base);

/// Every asset file below `folder` relative to it; files elsewhere stay absolute and are returned
/// (the document refers to them outside its folder); a file inside Qt resources (a bundled
/// example's image) is embedded, since no other program can read it.
QStringList makeAssetPathsRelative(Scene& scene, const QDir& folder);

} // namespace ks::doc
