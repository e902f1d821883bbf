#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QJsonObject>

namespace ks::doc::source_fields {

/// Every field of a particle source, in reading order.
std::span<const Field<Source>* const> all();
/// The item's name (what the outliner shows and renames).
extern const Field<Source> name;
extern const Field<Source> shape;
extern const Field<Source> fromShape;
extern const Field<Source> center;
extern const Field<Source> radius;
extern const Field<Source> halfExtents;
extern const Field<Source> count;
extern const Field<Source> startFrame;
/// Particles per second of a rate source (the timeline's emission end edge sets it).
extern const Field<Source> rate;
/// Animatable (issue 25) with rate: evaluated at each particle's birth step.
extern const Field<Source> color;
extern const Field<Source> size;
extern const Field<Source> velocity;
extern const Field<Source> colorJitter;
extern const Field<Source> sizeJitter;
extern const Field<Source> velocityJitter;
extern const Field<Source> positionJitter;

Source read(const QJsonObject& json, const QString& path, const Settings& settings);
QJsonObject write(const Source& source);
void check(const Source& source, const QString& path, const Settings& settings);

} // namespace ks::doc::source_fields
