#pragma once

#include "document/scene.h"

#include <QDir>
#include <QString>
#include <QStringList>

namespace ks::doc {

/// The bundled examples (resources/examples, compiled in under ":/examples"): "howdy" (the
/// default scene), "letter-s", "image-morph", "morph-square-triangle" (paper figure 9),
/// "obstacles" (smoke past a circle and a polygon, plausibility with hc).
QStringList exampleNames();
/// The example's document; throws DocumentError for an unknown name.
Scene exampleScene(const QString& name);
/// The folder its assets resolve against (the resource folder ":/examples").
QDir exampleDir();
/// Resource path of an example's .keyswarm file.
QString examplePath(const QString& name);

} // namespace ks::doc
