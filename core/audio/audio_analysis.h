#pragma once

#include "audio/audio_buffer.h"

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace ks::audio {

/// A per-frame signal of the analysis, what an audio driver follows (`"audio": "low"`).
enum class AudioSignal
{
    Envelope, ///< the amplitude envelope: RMS through an attack/release follower
    Low,      ///< spectral energy below AnalysisSettings::lowHz
    Mid,      ///< between lowHz and highHz
    High,     ///< above highHz
    Onsets,   ///< 1 at the frame of each onset (aubio_onset), 0 elsewhere
    Beats,    ///< 1 at the frame of each beat (aubio_tempo, when its confidence reaches kMinTempoConfidence), 0 elsewhere
};

/// "envelope", "low", "mid", "high", "onsets", "beats".
const char* audioSignalName(AudioSignal signal);
std::optional<AudioSignal> audioSignalFromName(std::string_view name);
inline constexpr int kAudioSignalCount = 6;

/// The least tempo confidence for beats: a steady tone or noise stays below it (0 to 0.03),
/// a click track or music with a pulse is well above (more than 1).
inline constexpr double kMinTempoConfidence = 0.1;

/// How a soundtrack is laid on the scene's frames and analysed.
struct AnalysisSettings
{
    double fps = 30.0;
    /// The scene frame at which the sound's first sample plays (settings.audio.offsetFrames);
    /// negative: the sound's start is before frame 0 (cut).
    std::int64_t offsetFrames = 0;
    /// Scene frames 0..frameCount-1 are analysed; negative: up to the end of the sound
    /// (offsetFrames + the sound's length in frames, at least 0).
    std::int64_t frameCount = -1;
    /// Band cut-offs, Hz (settings.audio.lowHz / highHz): low < lowHz <= mid < highHz <= high.
    double lowHz = 200.0;
    double highHz = 2000.0;
    /// The envelope follower's time constants, seconds (the RMS rises in `attack`, falls in `release`).
    double envelopeAttack = 0.010;
    double envelopeRelease = 0.100;
};

/// A soundtrack analysed per scene frame. Normalisation: each continuous signal (envelope, low,
/// mid, high) is divided by its maximum over the whole sound (not only the analysed frames), so it
/// lies in [0, 1], reaches 1 at the loudest frame of the file, and a driver's min/max map 0..1;
/// a silent file gives zeros. Frames before the sound starts or after it ends are 0. Onsets and
/// beats are 0/1 pulses. Deterministic: the same buffer and settings give the same floats.
struct AudioAnalysis
{
    double fps = 30.0;
    std::int64_t offsetFrames = 0;
    double tempoBpm = 0.0; ///< aubio_tempo's estimate at the end of the sound; 0: no tempo found
    /// The most aubio_tempo_get_confidence reached over the sound (0: no consistent tempo; a click
    /// track reaches more than 1). Below kMinTempoConfidence the beats and the tempo are dropped.
    double tempoConfidence = 0.0;
    /// Indexed by AudioSignal, each frameCount() values (scene frames 0..frameCount()-1).
    std::vector<float> perFrame[kAudioSignalCount];
    /// Scene frames (offset applied), increasing, inside 0..frameCount()-1.
    std::vector<std::int64_t> onsetFrames;
    std::vector<std::int64_t> beatFrames;

    std::int64_t frameCount() const { return static_cast<std::int64_t>(perFrame[0].size()); }
    const std::vector<float>& signal(AudioSignal s) const { return perFrame[static_cast<int>(s)]; }
};

/// Analyses `sound` (its channels mixed to mono) for the scene frames of `settings`. Onsets and
/// beats are aubio's (method "default"); bands are aubio's FFT of a Hann window centred on each
/// frame's time. Throws std::invalid_argument for fps <= 0 or cut-offs not 0 < lowHz < highHz.
AudioAnalysis analyseAudio(const AudioBuffer& sound, const AnalysisSettings& settings);

} // namespace ks::audio
