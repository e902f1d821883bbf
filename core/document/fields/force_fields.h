#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QJsonObject>

namespace ks::doc::force_fields {

/// Every field of a force, in reading order (the kind first).
std::span<const Field<Force>* const> all();
/// The item's name (what the outliner shows and renames).
extern const Field<Force> name;
/// Off: the engine leaves the item out (the outliner's check box).
extern const Field<Force> enabled;
extern const Field<Force> startFrame;
extern const Field<Force> endFrame;
/// The animatable fields the engine evaluates per step (issue 25).
extern const Field<Force> strength;
extern const Field<Force> direction;
extern const Field<Force> falloff;
extern const Field<Force> frequency;
extern const Field<Force> speed;
extern const Field<Force> regionCenter;
extern const Field<Force> regionRadius;
extern const Field<Force> regionHalfExtents;

Force read(const QJsonObject& json, const QString& path, const Settings& settings);
QJsonObject write(const Force& force);
void check(const Force& force, const QString& path, const Settings& settings);

} // namespace ks::doc::force_fields
