#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QJsonObject>

namespace ks::doc::obstacle_fields {

/// Every field of an obstacle, in reading order (the kind first).
std::span<const Field<Obstacle>* const> all();
extern const Field<Obstacle> center;
extern const Field<Obstacle> radius;
extern const Field<Obstacle> fromShape;

Obstacle read(const QJsonObject& json, const QString& path);
QJsonObject write(const Obstacle& obstacle);
void check(const Obstacle& obstacle, const QString& path);

} // namespace ks::doc::obstacle_fields
