#pragma once

#include <stdexcept>

namespace ks::audio {

/// A sound file that cannot be used; what() names the file and the problem in one line.
struct AudioError : std::runtime_error
{
    using runtime_error::runtime_error;
};

} // namespace ks::audio
