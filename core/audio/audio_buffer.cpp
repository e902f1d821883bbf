#include "audio/audio_buffer.h"

namespace ks::audio {

std::int64_t AudioBuffer::frames() const
{
    return channels > 0 ? static_cast<std::int64_t>(samples.size()) / channels : 0;
}

double AudioBuffer::seconds() const
{
    return sampleRate > 0 ? static_cast<double>(frames()) / sampleRate : 0.0;
}

std::vector<float> AudioBuffer::mono() const
{
    if (channels == 1)
        return samples;
    const std::int64_t n = frames();
    std::vector<float> out(static_cast<std::size_t>(n));
    for (std::int64_t f = 0; f < n; ++f) {
        double sum = 0.0;
        for (int c = 0; c < channels; ++c)
            sum += samples[static_cast<std::size_t>(f * channels + c)];
        out[static_cast<std::size_t>(f)] = static_cast<float>(sum / channels);
    }
    return out;
}

} // namespace ks::audio
