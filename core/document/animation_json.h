#pragma once

// Animations in the file (issue 25): an animatable field holds a plain value, exactly as before, or
//   { keys: [ { frame: F, value: V, interpolation: constant | linear | bezier,
//               in: [dFrames, dValue...], out: [dFrames, dValue...] }, ... ] }
// (keys and enum names quoted in the file; docs/file-format.md, "Animations").
// V is what the field holds (a number, or [x, y, z], [r, g, b, a]: all components keyed
// together); `interpolation` defaults to linear; `in` / `out` (offsets from the key, in frames
// and value units, one value offset per component) matter for bezier segments and default to
// [0, 0...]; they are read on any key (a linear key's `in` shapes the segment arriving from a
// bezier key). Times in the
// document are frames (sim::AnimationKey::time); the scene builder scales them to steps.
// Any animatable field may instead follow the soundtrack (issue 28, sim/audio_driver.h):
//   { audio: envelope | low | mid | high | onsets | beats, min: a, max: b, attack: s, release: s }
// (min and max: numbers on a number field, optional; [x, y, z] / [r, g, b, a] on a vector or
// colour field, required), read as an Animation whose `audio` is set and whose one key is `min`
// at frame 0; the scene builder bakes it to keys from the analysed sound (document/soundtrack.h).
//
// Stable API (the editor builds on it):
//   animationComponents(field)   1 for a number, 2 / 3 for vectors, 4 for a colour; 0: not animatable
//   isAnimationJson(json)        the JSON is an animation object, not a plain value
//   readAnimation(json, field, path)   parsed and checked; DocumentError naming the key
//                                      ("forces[0].strength.keys[2].frame: must be after ...")
//   checkAnimation(anim, field, path)  the same checks on an animation edited in memory
//   writeAnimation(anim)         the canonical JSON (keys in order; "interpolation" left out when
//                                linear; "in"/"out" written on bezier keys, elsewhere when not zero)
//   fieldValueOf(value, field)   an AnimationValue as the field's plain FieldValue
//   animationValue(value)        a FieldValue (double or Components) as an AnimationValue

#include "document/fields/field.h"
#include "sim/animation.h"

#include <QJsonObject>
#include <QJsonValue>
#include <QString>

namespace ks::doc {

/// Most keys one animation may hold.
inline constexpr int kMaxAnimationKeys = 100'000;
/// Longest attack or release of an audio driver, seconds.
inline constexpr double kMaxDriverSeconds = 60.0;

int animationComponents(const FieldInfo& field);
bool isAnimationJson(const QJsonValue& json);
sim::Animation readAnimation(const QJsonValue& json, const FieldInfo& field, const QString& path);
void checkAnimation(const sim::Animation& animation, const FieldInfo& field, const QString& path);
QJsonObject writeAnimation(const sim::Animation& animation);
FieldValue fieldValueOf(const sim::AnimationValue& value, const FieldInfo& field);
sim::AnimationValue animationValue(const FieldValue& value);

} // namespace ks::doc
