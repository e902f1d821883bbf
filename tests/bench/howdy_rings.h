#pragma once

// The DejaVu Sans "Howdy" outlines of tests/data/howdy_dejavu_sans.rings (written by the text
// importer's test), so the geometry benches need no Qt.

#include "geometry/shape.h"

#include <fstream>
#include <sstream>
#include <string>

namespace ks::bench {

/// KEYSWARM_SOURCE_DIR is set by tests/bench/CMakeLists.txt (__FILE__ may be relative under ccache).
inline std::string howdyRingsPath()
{
    return std::string(KEYSWARM_SOURCE_DIR) + "/tests/data/howdy_dejavu_sans.rings";
}

/// Reads "part" / "outer n" / "hole n" records followed by n lines of "x y"; '#' starts a comment.
inline geometry::Shape readRings(const std::string& path)
{
    geometry::Shape s;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string kind;
        std::size_t n = 0;
        if (!(words >> kind) || kind[0] == '#')
            continue;
        if (kind == "part") {
            s.parts.emplace_back();
            continue;
        }
        words >> n;
        geometry::Ring r;
        for (std::size_t i = 0; i < n && std::getline(in, line); ++i) {
            std::istringstream xy(line);
            double x = 0, y = 0;
            xy >> x >> y;
            r.points.emplace_back(x, y);
        }
        if (s.parts.empty())
            break;
        if (kind == "outer")
            s.parts.back().outer = r;
        else
            s.parts.back().holes.push_back(r);
    }
    return s;
}

} // namespace ks::bench
