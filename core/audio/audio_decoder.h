#pragma once

#include "audio/audio_buffer.h"

#include <QString>

#include <atomic>
#include <cstdint>

namespace ks::audio {

/// What decoding may take. A soundtrack longer than this, or at a rate no sound card plays, is
/// refused from its header before any sample is read (a 10-hour 192 kHz file costs nothing).
struct DecodeLimits
{
    double maxSeconds = 2.0 * 3600.0;
    /// Decoded floats (frames × channels): 2^28 is 1 GiB, an hour of 48 kHz stereo is 2^27.3.
    std::int64_t maxSamples = std::int64_t{1} << 28;
    int maxChannels = 8;
    int maxSampleRate = 384'000;
};

/// A sound file's header.
struct AudioInfo
{
    int sampleRate = 0;
    int channels = 0;
    std::int64_t frames = 0;
    QString format; ///< what libsndfile calls the container and encoding ("WAV (Microsoft), Signed 16 bit PCM")

    double seconds() const { return sampleRate > 0 ? static_cast<double>(frames) / sampleRate : 0.0; }
};

/// The header of `path` (WAV, AIFF, FLAC, Ogg Vorbis/Opus, MP3: what Debian's libsndfile decodes),
/// checked against `limits`. Throws AudioError naming the file: missing, empty, not a sound
/// libsndfile knows (whatever its extension), no samples, or beyond the limits.
AudioInfo probeAudio(const QString& path, const DecodeLimits& limits = {});

/// Frames decoded between two looks at decodeAudio's `cancel` flag (a fraction of a second of work).
inline constexpr std::int64_t kDecodeBlockFrames = std::int64_t{1} << 16;

/// All of `path`'s samples, checked as probeAudio does. A file cut short gives the samples it has.
/// `cancel` (may be null) is read before each block of kDecodeBlockFrames: once it is set the
/// decode stops there with AudioError ("decoding was cancelled"), so a caller that goes away (the
/// editor closing) waits for one block, not the whole file.
AudioBuffer decodeAudio(const QString& path, const DecodeLimits& limits = {}, const std::atomic<bool>* cancel = nullptr);

} // namespace ks::audio
