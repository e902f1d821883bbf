#pragma once

#include "document/document_error.h"
#include "geometry/shape.h"
#include "sim/region_def.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QSet>
#include <QString>

#include <cstdint>
#include <span>
#include <type_traits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ks::doc {

/// JSON path of element i of the array at `path`: "keyframes" + 2 -> "keyframes[2]".
QString pathAt(const QString& path, qsizetype i);
/// JSON path of `key` inside the object at `path`: "keyframes[2]" + "hold" -> "keyframes[2].hold".
QString pathOf(const QString& path, const QString& key);

/// An enum's JSON spelling.
template <typename E>
using EnumNames = std::span<const std::pair<const char*, E>>;

/// Reads one JSON object field by field, throwing DocumentError at the field's path for a missing
/// required field, a wrong type, a non-finite or out-of-range number, an unknown enum string or a
/// too long string or array. It remembers which keys were read so that finish() can refuse
/// unknown keys (a typo like "arival" must not silently become the default).
class ObjectReader
{
public:
    ObjectReader(QJsonObject object, QString path);

    const QString& path() const { return m_path; }
    QString pathOf(const QString& key) const { return doc::pathOf(m_path, key); }
    bool has(const QString& key) const { return m_object.contains(key); }
    const QJsonObject& json() const { return m_object; }

    double real(const QString& key, double lo, double hi);
    double real(const QString& key, double lo, double hi, double fallback);
    std::int64_t integer(const QString& key, std::int64_t lo, std::int64_t hi);
    std::int64_t integer(const QString& key, std::int64_t lo, std::int64_t hi, std::int64_t fallback);
    bool boolean(const QString& key, bool fallback);
    QString string(const QString& key);
    QString string(const QString& key, const QString& fallback);
    std::string name(const QString& key);
    /// A base64 string, decoded (at most kMaxEmbeddedBytes).
    QByteArray base64(const QString& key);
    ObjectReader object(const QString& key);
    std::optional<ObjectReader> optionalObject(const QString& key);
    QJsonArray array(const QString& key, qsizetype maxSize);
    std::optional<QJsonArray> optionalArray(const QString& key, qsizetype maxSize);

    template <typename E>
    E enumeration(const QString& key, EnumNames<E> names, std::optional<std::type_identity_t<E>> fallback = std::nullopt)
    {
        if (!has(key) && fallback)
            return *fallback;
        const QString s = string(key);
        QStringList known;
        for (const auto& [text, value] : names) {
            if (s == QLatin1String(text))
                return value;
            known << QStringLiteral("\"%1\"").arg(QLatin1String(text));
        }
        throw DocumentError(pathOf(key), QStringLiteral("unknown value \"%1\" (expected one of %2)")
                                             .arg(s.left(40), known.join(QStringLiteral(", "))));
    }

    /// [x, y, z] with each |component| <= kMaxCoordinate.
    Eigen::Vector3d vec3(const QString& key);
    Eigen::Vector3d vec3(const QString& key, const Eigen::Vector3d& fallback);
    /// [x, y] with each |component| <= kMaxCoordinate.
    geometry::Point point2(const QString& key);
    geometry::Point point2(const QString& key, const geometry::Point& fallback);
    /// [r, g, b, a] with each component in [0, 1].
    Eigen::Vector4d color(const QString& key);
    Eigen::Vector4d color(const QString& key, const Eigen::Vector4d& fallback);
    /// A frame time: finite, in [0, kMaxFrames], on the step grid of `substeps`.
    double frame(const QString& key, int substeps);
    double frame(const QString& key, int substeps, double fallback);

    /// Throws for the first key that was never read ("unknown field").
    void finish() const;

private:
    QJsonValue value(const QString& key, QJsonValue::Type type, const char* typeName);
    QJsonObject m_object;
    QString m_path;
    mutable QSet<QString> m_read;
};

/// "a number", "an array", "missing", ...: what a JSON value is, for messages.
QString jsonTypeName(const QJsonValue& v);

/// Standalone readers for array elements and nested values.
double readReal(const QJsonValue& v, const QString& path, double lo, double hi);
Eigen::Vector3d readVec3(const QJsonValue& v, const QString& path);
Eigen::Vector4d readColor(const QJsonValue& v, const QString& path);
geometry::Point readPoint2(const QJsonValue& v, const QString& path);
/// The same for element `index` of the array at `parent`: the element's path is built only for a
/// message, so a ring of millions of points costs no string per point.
Eigen::Vector3d readVec3(const QJsonValue& v, const QString& parent, qsizetype index);
Eigen::Vector4d readColor(const QJsonValue& v, const QString& parent, qsizetype index);
geometry::Point readPoint2(const QJsonValue& v, const QString& parent, qsizetype index);
/// A frame time checked against the grid (finite, >= 0, <= kMaxFrames, a whole number of steps).
double checkFrame(double frame, const QString& path, int substeps);

} // namespace ks::doc
