#pragma once

// Private to keyswarm_core: an SVG read, checked and parsed once, for the outline import
// (svg_shape.cpp) and the colour picture (svg_colors.cpp), so both refuse the same files with the
// same words.

#include "importers/svg_shape.h"

#include <QRectF>
#include <QSvgRenderer>

#include <memory>
#include <string>

namespace ks::importers {

struct SvgDocument
{
    std::string name{};                       ///< "SVG file PATH" or "SVG data", for messages
    std::unique_ptr<QSvgRenderer> renderer{}; ///< valid
    QRectF viewBox{};                         ///< the viewBox, else (0, 0, width, height); not empty
    /// Paths QtSvg cut short while parsing: invalid path data (drawn up to the error, as SVG says
    /// and librsvg does) or more than QtSvg's 32,767 elements in one path (librsvg draws it whole).
    int truncatedPaths = 0;
};

/// Reads def's file (or data), checks that it is well-formed XML with an <svg> root (QtSvg alone
/// skips what it cannot parse with a warning) and parses it. Throws ImportError naming the SVG.
SvgDocument openSvg(const SvgDef& def);

} // namespace ks::importers
