#pragma once

#include "document/scene.h"
#include "geometry/bezier_path.h"
#include "geometry/color_raster.h"
#include "geometry/mesh_sampling.h"
#include "geometry/shape.h"
#include "sim/scene_def.h"

#include <QDir>
#include <QStringList>

#include <optional>

namespace ks::doc {

/// A shape resolved through the importers and placed: scene units, y up. Image shapes also give
/// their pixel targets (positions and colours). A mesh's `shape` is the rectangle of its xy
/// bounds (what the canvas draws); the mesh itself is in `mesh`.
struct ResolvedShape
{
    geometry::Shape shape;
    std::vector<geometry::Point> pixels;         ///< Image only
    std::vector<std::array<float, 4>> colours;   ///< Image only, one per pixel
    std::optional<geometry::Mesh> mesh;          ///< Mesh only, placed
    geometry::MeshFill fill = geometry::MeshFill::Surface; ///< Mesh only
    /// A shape with a depth: the placed shape extruded about z = 0 (geometry::extrude).
    std::optional<geometry::Mesh> extrusion;
    geometry::MeshFill extrusionFill = geometry::MeshFill::Volume; ///< with extrusion
    /// An SVG shape that a keyframe takes colours from (target.colorsFromShape): its rendering,
    /// mapped from scene units.
    std::optional<geometry::ColorRaster> colors;
    /// The placement the import went through, import frame to scene (x' = m0 x + m1 y + m2,
    /// y' = m3 x + m4 y + m5; geometry::Affine). Identity for a mesh (placed its own way).
    std::array<double, 6> toScene{1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    /// What the importer left out or changed, one line each (SVG only: "1 embedded image(s)
    /// ignored", "area outside the viewBox cut off", ...; importers::SvgImport::notes).
    QStringList notes;
};

/// Imports and places one shape; assets are resolved against baseDir. Text needs a
/// QGuiApplication. Throws DocumentError at "shapes[i].<field>" (e.g. "shapes[1].svg: file.svg:
/// no fillable area", "shapes[0].asset.file: missing.png: no such file").
ResolvedShape resolveShape(const Scene& scene, std::size_t shapeIndex, const QDir& baseDir);

/// The outline of shape `shapeIndex` as placed Bézier paths in scene units (Path > Object to Path,
/// Boolean operations): a drawn shape's own paths, a text's glyph curves, anything else its filled
/// area as corner paths (an SVG's curves come flattened). Throws what resolveShape throws.
geometry::BezierShape outlineOf(const Scene& scene, std::size_t shapeIndex, const QDir& baseDir);

/// The engine's SceneDef of a document: shapes resolved and placed, frames converted to steps,
/// keyframe targets filled; then World::validate runs and its errors come back as DocumentErrors
/// at the document's JSON path (the sim's field names match the document's). With `notes`, also
/// what the importers left out of the shapes it imported, one line each ("logo.svg: 1 embedded
/// image(s) ignored"), for the command line to print and the editor to show.
sim::SceneDef toSceneDef(const Scene& scene, const QDir& baseDir, QStringList* notes = nullptr);

} // namespace ks::doc
