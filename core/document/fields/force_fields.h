#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QJsonObject>

namespace ks::doc::force_fields {

/// Every field of a force, in reading order (the kind first).
std::span<const Field<Force>* const> all();
extern const Field<Force> startFrame;
extern const Field<Force> endFrame;

Force read(const QJsonObject& json, const QString& path, const Settings& settings);
QJsonObject write(const Force& force);
void check(const Force& force, const QString& path, const Settings& settings);

} // namespace ks::doc::force_fields
