#pragma once

#include <stdexcept>

namespace ks::importers {

/// An input file or string that cannot become a shape or targets; what() names the file (or the
/// font / text) and the problem.
struct ImportError : std::runtime_error
{
    using runtime_error::runtime_error;
};

} // namespace ks::importers
