#pragma once

#include <QJsonObject>

namespace ks::doc {

/// Upgrades a raw document of any older version to kCurrentVersion, one ordered step at a time,
/// before any model object is built. Throws DocumentError for a missing, non-integer, negative or
/// newer-than-known "version".
QJsonObject migrateToCurrent(QJsonObject root);

/// v0 -> v1: times in seconds become frames (seconds * fps, kept on the step grid), the flat
/// "viewWidth"/"viewHeight" view becomes settings.view; "version" becomes 1.
QJsonObject migrateV0ToV1(QJsonObject root);

/// v1 -> v2: identity plus defaults. v2 only adds optional fields ("obstacles", a keyframe's
/// "plausibility", a target's "morphFrom" / "morph") whose absence means what v1 did: no
/// obstacles, plausibility off, no morph. "version" becomes 2.
QJsonObject migrateV1ToV2(QJsonObject root);

/// v2 -> v3: a drawn shape's polygons become paths of corner nodes, one path per ring, with the
/// even-odd fill rule when there are holes, so the shape fills the same area (and, having no
/// curves, gives exactly the polygons back: the same target). "version" becomes 3.
QJsonObject migrateV2ToV3(QJsonObject root);

} // namespace ks::doc
