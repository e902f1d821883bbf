#pragma once

#include "geometry/shape.h"

#include <QByteArray>
#include <QPainterPath>
#include <QString>
#include <QStringList>

#include <vector>

namespace ks::importers {

/// Where the SVG comes from and how strokes are treated.
struct SvgDef
{
    QString file{};                 ///< path of an .svg file; used when data is empty
    QByteArray data{};              ///< the SVG document itself (wins over file)
    /// Strokes count as area, as they are drawn (the default: what you see is what forms); when
    /// false, stroke-only elements are left out and reported in SvgImport::notes.
    bool outlineStrokes = true;
    double flattenTolerance = 0.05; ///< max polygon deviation from curves, in viewBox units
    /// Fills and strokes whose opacity (the element's opacity times its colour's alpha) is below
    /// this are left out (a translucent drop shadow) and counted in SvgImport::notes; 0 keeps every
    /// visible one.
    double minOpacity = 0.0;
};

/// The filled area of an SVG plus what was left out.
struct SvgImport
{
    geometry::Shape shape; ///< validated, y up, inside the viewBox rectangle
    QStringList notes;     ///< e.g. "3 stroke-only elements ignored (enable outlineStrokes)"
    int filledElements = 0;
    int strokedElements = 0; ///< stroke-only elements seen (outlined or ignored)
    bool clipped = false;    ///< some drawn area lay outside the viewBox and was cut off
};

/// Renders the SVG with QtSvg into a recording paint device (so groups, transforms, viewBox,
/// <use>, basic shapes and both fill rules are handled by QtSvg itself), merges every filled
/// element's area and returns it. Throws ImportError naming the file for unreadable or broken
/// XML and for documents with no fillable area.
SvgImport svgImport(const SvgDef& def);

/// svgImport(def).shape.
geometry::Shape svgShape(const SvgDef& def);

/// What svgImport() fills, element by element, with the curves kept (Path > Object to Path): each
/// filled element's path under its own fill rule and each outlined stroke, in viewBox units with y
/// down as QtSvg draws them; (x, y) -> (x, yFlip - y) turns them into svgImport()'s frame. Not
/// clipped to the viewBox. Throws ImportError as svgImport() does.
struct SvgAreas
{
    std::vector<QPainterPath> paths;
    double yFlip = 0.0;
};
SvgAreas svgAreas(const SvgDef& def);

} // namespace ks::importers
