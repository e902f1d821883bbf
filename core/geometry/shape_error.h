#pragma once

#include <stdexcept>

namespace ks::geometry {

/// A shape that cannot be used as a keyframe target. what() says what is wrong and where, e.g.
/// "part 2 hole 0: self-intersection near (12.5, 3.0)".
struct ShapeError : std::runtime_error
{
    using runtime_error::runtime_error;
};

} // namespace ks::geometry
