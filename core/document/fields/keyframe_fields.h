#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QJsonObject>

namespace ks::doc::keyframe_fields {

/// Every field of a keyframe, in reading order (the kind first: it decides what the rest mean).
std::span<const Field<Keyframe>* const> all();
/// The item's name (what the outliner shows and renames).
extern const Field<Keyframe> name;
/// Off: the engine leaves the item out (the outliner's check box).
extern const Field<Keyframe> enabled;

/// Fields the editor reaches by name (the timeline's handles, reference checks).
extern const Field<Keyframe> kind;
extern const Field<Keyframe> activation;
extern const Field<Keyframe> arrival;
extern const Field<Keyframe> holdDuration;
extern const Field<Keyframe> selectionGroup;
extern const Field<Keyframe> targetShape;
extern const Field<Keyframe> targetSnapshotFrame;
extern const Field<Keyframe> targetMorphFrom;
extern const Field<Keyframe> targetColorsFromShape;
extern const Field<Keyframe> colorsFromImage;
/// Attribute targets that can be animated (issue 25).
extern const Field<Keyframe> attrColor;
extern const Field<Keyframe> attrOpacity;
extern const Field<Keyframe> attrSize;
extern const Field<Keyframe> attrVelocity;
extern const Field<Keyframe> densityAreas;

/// The fields of one target area of a density keyframe (keys relative to the area).
std::span<const Field<DensityArea>* const> areaFields();
extern const Field<DensityArea> areaKind;
extern const Field<DensityArea> areaShape; ///< kind shape only

Keyframe read(const QJsonObject& json, const QString& path, const Settings& settings);
QJsonObject write(const Keyframe& keyframe);
/// Every field's range and the rules between fields ("arrival must be after activation"), at
/// `path` (the keyframe's JSON path): what reading checks, for a keyframe edited in memory.
void check(const Keyframe& keyframe, const QString& path, const Settings& settings);

} // namespace ks::doc::keyframe_fields
