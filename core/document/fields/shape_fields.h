#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QJsonObject>

namespace ks::doc::shape_fields {

/// Every field of a shape, in reading order (the origin first: it decides which fields exist).
std::span<const Field<Shape>* const> all();
/// The item's name (what the outliner shows and renames).
extern const Field<Shape> name;
extern const Field<Shape> origin;
extern const Field<Shape> paths;
extern const Field<Shape> fillRule;
extern const Field<Shape> scale;
extern const Field<Shape> rotation;
extern const Field<Shape> offset;
extern const Field<Shape> fit;
extern const Field<Shape> text;
extern const Field<Shape> fontFile;
extern const Field<Shape> fontData;
extern const Field<Shape> svgFile;
extern const Field<Shape> imageFile;
extern const Field<Shape> meshFile;
extern const Field<Shape> meshFormat;
extern const Field<Shape> extrusionDepth;
extern const Field<Shape> extrusionFill;

/// What a drawn shape's paths must be (at least one path, 2 nodes a path, finite coordinates within
/// kMaxCoordinate, kMaxPoints nodes in all); DocumentError at `path` and below.
void checkPaths(const geometry::BezierShape& shape, const QString& path);
/// Version 2's `polygons` of a drawn shape, checked (messages at `path`); the migration to paths
/// reads them with this.
geometry::Shape readLegacyPolygons(const QJsonValue& json, const QString& path);

Shape read(const QJsonObject& json, const QString& path);
QJsonObject write(const Shape& shape);
void check(const Shape& shape, const QString& path);

} // namespace ks::doc::shape_fields
