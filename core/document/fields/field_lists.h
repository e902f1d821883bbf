#pragma once

#include "sim/region_def.h"

#include <QJsonValue>
#include <QString>

#include <vector>

namespace ks::doc::field_lists {

// The JSON of the list-valued fields (Custom fields of several item kinds).

/// [[x, y, z], ...], at most kMaxPoints.
std::vector<sim::Vec3> readPoints(const QJsonValue& json, const QString& path);
/// [[r, g, b, a], ...], each in [0, 1], at most kMaxPoints.
std::vector<sim::Vec4> readColors(const QJsonValue& json, const QString& path);
/// Undefined for an empty list (left out of the file).
QJsonValue write(const std::vector<sim::Vec3>& points);
QJsonValue write(const std::vector<sim::Vec4>& colors);

} // namespace ks::doc::field_lists
