#pragma once

#include "geometry/color_raster.h"
#include "importers/svg_shape.h"

namespace ks::importers {

/// The SVG as QtSvg paints it (fills, strokes, gradients, opacity), rasterised with
/// anti-aliasing so that its longer side is `longerSide` pixels, and laid over svgImport's frame
/// (viewBox units, y up): colorAt(raster, p) at a point p of svgImport(def).shape is the colour
/// drawn there. Throws ImportError naming the file when it cannot be read or parsed.
geometry::ColorRaster svgColorRaster(const SvgDef& def, int longerSide = 1024);

} // namespace ks::importers
