#pragma once

#include "geometry/shape.h"

#include <QPainterPath>
#include <QString>

namespace ks::importers {

/// What text to turn into a shape. Exactly one of fontFamily / fontFile is normally set; with
/// both, the file wins. Needs a QGuiApplication (fonts come from the platform font database).
struct TextDef
{
    QString text{}; ///< may contain '\n' for several lines (left aligned)
    QString fontFamily = QStringLiteral("DejaVu Sans");
    QString fontFile{};       ///< a .ttf/.otf path; overrides fontFamily when set
    double pixelSize = 100.0; ///< em size in output units
    int weight = 400;         ///< QFont::Weight scale, 100 (thin) .. 900 (black)
    bool italic = false;
    double flattenTolerance = 0.1; ///< max distance of the polygon from the glyph curves (output units)
};

/// The glyph outlines of def.text as a validated shape, y up, first baseline at y = 0. Throws
/// ImportError for an unknown family, an unreadable font file, a character the font lacks, a text
/// without glyph area (empty or spaces only) or bad sizes.
geometry::Shape textShape(const TextDef& def);

/// The glyph outlines textShape() fills, as curves: in the path's own frame (y down, first
/// baseline at y = 0, em def.pixelSize), winding fill. textShape(def) is this flattened within
/// def.flattenTolerance with y turned up ((x, y) -> (x, -y)). Throws what textShape() throws.
QPainterPath textOutline(const TextDef& def);

} // namespace ks::importers
