#pragma once

#include <algorithm>

#include "document/animation_json.h"
#include "document/document_error.h"
#include "document/fields/field.h"

#include <QJsonObject>
#include <QSet>
#include <QStringList>

#include <span>

namespace ks::doc {

/// A JSON value as a field's value: its type and range checked, DocumentError at `path` otherwise.
FieldValue readFieldValue(const QJsonValue& json, const FieldInfo& field, const QString& path,
                          const FieldContext& context);
/// The value in the representation `field` holds, the one place where numbers change kind: a whole
/// number (int64) given to a Real or Frames field becomes a double, a double given to an Integer,
/// Enum or reference field becomes an int64 (refused at `path` unless it is a whole number). Every
/// other value is returned as it is, for checkFieldValue to judge.
FieldValue toFieldKind(FieldValue value, const FieldInfo& field, const QString& path);
/// Refuses a value of the wrong kind or outside the field's range (the same checks as reading).
void checkFieldValue(const FieldValue& value, const FieldInfo& field, const QString& path,
                     const FieldContext& context);
/// The JSON of a field's value (Undefined for an unset one).
QJsonValue writeFieldValue(const FieldValue& value, const FieldInfo& field);
/// "must be in [0, 1)" and the like: the field's range in words (empty when it has none).
QString rangeText(const FieldInfo& field);

/// Items whose fields can be animated (issue 25) keep their animations in `animations`.
template <typename T>
concept HasAnimations = requires(T& item) { item.animations; };

namespace field_json {

QJsonValue valueAt(const QJsonObject& json, const QStringList& keys, const QString& path, QString& leafPath);
void insertAt(QJsonObject& json, const QStringList& keys, const QJsonValue& value);
/// Throws for the first key of `json` (at `path`) that no field in `used` or `known` names.
void refuseUnknown(const QJsonObject& json, const QString& path, const QString& prefix, const QSet<QString>& used,
                   const QSet<QString>& known);

} // namespace field_json

/// Reads every field of `fields` present in `json` into `item` (in table order, so a kind read first
/// decides what the later fields mean); a field that applies and is required must be there; keys no
/// field names, and strict fields that mean nothing for the item (polygons of an SVG shape), are
/// refused. Strict fields of different kinds may share a key (an obstacle's centre: x, y for a
/// circle, x, y, z for a sphere): the one that applies reads it.
template <typename T>
void readFields(std::span<const Field<T>* const> fields, const QJsonObject& json, const QString& path,
                const FieldContext& context, T& item)
{
    QSet<QString> used;
    QSet<QString> known;
    for (const Field<T>* f : fields) {
        const QString key = QString::fromLatin1(f->info.key);
        known.insert(key);
        QString leafPath;
        const QJsonValue v = field_json::valueAt(json, key.split(QLatin1Char('.')), path, leafPath);
        if (v.isUndefined()) {
            if (f->info.required && f->appliesTo(item))
                throw DocumentError(leafPath, QStringLiteral("is missing"));
            continue;
        }
        if (f->info.strict && !f->appliesTo(item)) {
            const bool other = std::any_of(fields.begin(), fields.end(), [&](const Field<T>* g) {
                return g != f && key == QLatin1String(g->info.key) && g->appliesTo(item);
            });
            if (other)
                continue;
            throw DocumentError(leafPath, QStringLiteral("means nothing for this kind of item (unknown field)"));
        }
        used.insert(key);
        if constexpr (HasAnimations<T>) {
            if (f->info.animatable && isAnimationJson(v)) {
                sim::Animation animation = readAnimation(v, f->info, leafPath);
                f->set(item, fieldValueOf(animation.keys.front().value, f->info));
                item.animations[key.toStdString()] = std::move(animation);
                continue;
            }
        }
        if (f->info.type == FieldType::Custom)
            f->read(item, v, leafPath);
        else
            f->set(item, readFieldValue(v, f->info, leafPath, context));
    }
    field_json::refuseUnknown(json, path, QString(), used, known);
}

/// The JSON of `item`: a value equal to a default-made T's is left out (compact files, and one
/// canonical form) unless the field is required and applies; strict fields only where they apply.
template <typename T>
QJsonObject writeFields(std::span<const Field<T>* const> fields, const T& item)
{
    static const T defaults{};
    QJsonObject out;
    for (const Field<T>* f : fields) {
        const bool applies = f->appliesTo(item);
        if (f->info.strict && !applies)
            continue;
        QJsonValue v;
        if constexpr (HasAnimations<T>) {
            if (f->info.animatable) {
                const auto animation = item.animations.find(f->info.key);
                if (animation != item.animations.end()) {
                    field_json::insertAt(out, QString::fromLatin1(f->info.key).split(QLatin1Char('.')),
                                         writeAnimation(animation->second));
                    continue;
                }
            }
        }
        if (f->info.type == FieldType::Custom) {
            v = f->write(item);
        } else {
            const FieldValue value = f->get(item);
            if (!(f->info.required && applies) && value == f->get(defaults))
                continue;
            v = writeFieldValue(value, f->info);
        }
        if (!v.isUndefined())
            field_json::insertAt(out, QString::fromLatin1(f->info.key).split(QLatin1Char('.')), v);
    }
    return out;
}

/// The range checks of every plain field that applies to `item` (what reading checks, for a
/// model edited in memory).
template <typename T>
void checkFields(std::span<const Field<T>* const> fields, const T& item, const QString& path,
                 const FieldContext& context)
{
    for (const Field<T>* f : fields)
        if (f->info.type != FieldType::Custom && f->appliesTo(item))
            checkFieldValue(f->get(item), f->info, pathOf(path, QString::fromLatin1(f->info.key)), context);
    if constexpr (HasAnimations<T>) {
        for (const auto& [key, animation] : item.animations) {
            const Field<T>* field = nullptr;
            for (const Field<T>* f : fields)
                if (key == f->info.key)
                    field = f;
            const QString where = pathOf(path, QString::fromStdString(key));
            if (!field || !field->info.animatable)
                throw DocumentError(where, QStringLiteral("cannot be animated"));
            checkAnimation(animation, field->info, where);
        }
    }
}

/// The JSON path of a field inside the item at `path`.
inline QString pathOf(const QString& path, const FieldInfo& field)
{
    return pathOf(path, QString::fromLatin1(field.key));
}

/// The JSON path of the object that holds a field ("shapes[2].text" for text.text).
inline QString groupPathOf(const QString& path, const FieldInfo& field)
{
    const QString key = QString::fromLatin1(field.key);
    const qsizetype dot = key.lastIndexOf(QLatin1Char('.'));
    return dot < 0 ? path : pathOf(path, key.left(dot));
}

} // namespace ks::doc
