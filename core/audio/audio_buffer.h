#pragma once

#include <cstdint>
#include <vector>

namespace ks::audio {

/// Decoded sound: float samples in [-1, 1], frames of `channels` interleaved samples.
struct AudioBuffer
{
    int sampleRate = 0;
    int channels = 0;
    std::vector<float> samples; ///< frames() * channels values

    std::int64_t frames() const;
    double seconds() const;
    /// One channel: the mean of the channels of each frame.
    std::vector<float> mono() const;
};

} // namespace ks::audio
