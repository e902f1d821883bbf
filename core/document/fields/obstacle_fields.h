#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QJsonObject>

namespace ks::doc::obstacle_fields {

/// Every field of an obstacle, in reading order (the kind first).
std::span<const Field<Obstacle>* const> all();
/// The item's name (what the outliner shows and renames).
extern const Field<Obstacle> name;
/// Off: the engine leaves the item out (the outliner's check box).
extern const Field<Obstacle> enabled;
extern const Field<Obstacle> center;  ///< Circle: x, y
extern const Field<Obstacle> center3; ///< Sphere, Box: x, y, z (the same key as center)
extern const Field<Obstacle> radius;
extern const Field<Obstacle> halfExtents;
extern const Field<Obstacle> fromShape;

Obstacle read(const QJsonObject& json, const QString& path);
QJsonObject write(const Obstacle& obstacle);
void check(const Obstacle& obstacle, const QString& path);

} // namespace ks::doc::obstacle_fields
