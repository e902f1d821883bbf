#include "document/fields/field_lists.h"

#include "document/document_error.h"
#include "document/json_reading.h"
#include "document/limits.h"

#include <QJsonArray>

namespace ks::doc::field_lists {

namespace {

template <typename Vec, typename ReadOne>
std::vector<Vec> readList(const QJsonValue& json, const QString& path, ReadOne readOne)
{
    if (!json.isArray())
        throw DocumentError(path, QStringLiteral("must be an array"));
    const QJsonArray a = json.toArray();
    if (a.size() > kMaxPoints)
        throw DocumentError(path, QStringLiteral("has too many entries (%1 > %2)").arg(a.size()).arg(kMaxPoints));
    std::vector<Vec> out;
    out.reserve(static_cast<std::size_t>(a.size()));
    for (qsizetype i = 0; i < a.size(); ++i)
        out.push_back(readOne(a[i], path, i));
    return out;
}

template <typename Vec>
QJsonValue writeList(const std::vector<Vec>& list)
{
    if (list.empty())
        return QJsonValue::Undefined;
    QJsonArray a;
    for (const Vec& v : list) {
        QJsonArray c;
        for (Eigen::Index i = 0; i < v.size(); ++i)
            c.append(v[i]);
        a.append(c);
    }
    return a;
}

} // namespace

std::vector<sim::Vec3> readPoints(const QJsonValue& json, const QString& path)
{
    return readList<sim::Vec3>(json, path, [](const QJsonValue& v, const QString& p, qsizetype i) { return readVec3(v, p, i); });
}

std::vector<sim::Vec4> readColors(const QJsonValue& json, const QString& path)
{
    return readList<sim::Vec4>(json, path, [](const QJsonValue& v, const QString& p, qsizetype i) { return readColor(v, p, i); });
}

QJsonValue write(const std::vector<sim::Vec3>& points)
{
    return writeList(points);
}

QJsonValue write(const std::vector<sim::Vec4>& colors)
{
    return writeList(colors);
}

} // namespace ks::doc::field_lists
