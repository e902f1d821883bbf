#include "audio/audio_analysis.h"

#include <aubio/aubio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace ks::audio {

namespace {

constexpr std::array<const char*, kAudioSignalCount> kNames{"envelope", "low", "mid", "high", "onsets", "beats"};

// aubio's objects, freed however the analysis leaves.
struct FvecDeleter { void operator()(fvec_t* v) const { del_fvec(v); } };
struct CvecDeleter { void operator()(cvec_t* v) const { del_cvec(v); } };
struct FftDeleter { void operator()(aubio_fft_t* v) const { del_aubio_fft(v); } };
struct OnsetDeleter { void operator()(aubio_onset_t* v) const { del_aubio_onset(v); } };
struct TempoDeleter { void operator()(aubio_tempo_t* v) const { del_aubio_tempo(v); } };
using Fvec = std::unique_ptr<fvec_t, FvecDeleter>;
using Cvec = std::unique_ptr<cvec_t, CvecDeleter>;

constexpr uint_t kOnsetWindow = 1024;
constexpr uint_t kHop = 512;

std::int64_t soundFrameCount(const AudioBuffer& sound, double fps)
{
    if (sound.sampleRate <= 0 || sound.frames() <= 0)
        return 0;
    return static_cast<std::int64_t>(std::ceil(sound.seconds() * fps - 1e-9));
}

/// The sample at the time of sound frame k.
std::int64_t sampleAt(std::int64_t k, double fps, int sampleRate)
{
    return static_cast<std::int64_t>(std::llround(static_cast<double>(k) * sampleRate / fps));
}

void normalise(std::vector<float>& v)
{
    const float peak = v.empty() ? 0.0f : *std::max_element(v.begin(), v.end());
    if (!(peak > 0.0f)) {
        std::fill(v.begin(), v.end(), 0.0f);
        return;
    }
    for (float& x : v)
        x = std::min(1.0f, x / peak);
}

/// The RMS envelope at each sound frame: the RMS over the last 5 ms (a one-pole mean of x²), then
/// a follower that rises towards it with `attack` and falls with `release` (time constants in
/// seconds), read at the frame's sample.
std::vector<float> envelope(const std::vector<float>& mono, int sampleRate, double fps, std::int64_t frames,
                            double attack, double release)
{
    auto coefficient = [&](double seconds) {
        return seconds > 0.0 ? 1.0 - std::exp(-1.0 / (seconds * sampleRate)) : 1.0;
    };
    const double meanRate = coefficient(0.005);
    const double up = coefficient(attack);
    const double down = coefficient(release);
    std::vector<float> out(static_cast<std::size_t>(frames));
    const auto n = static_cast<std::int64_t>(mono.size());
    double power = 0.0;
    double follower = 0.0;
    std::int64_t s = 0;
    for (std::int64_t k = 0; k < frames; ++k) {
        const std::int64_t until = std::min(n, sampleAt(k, fps, sampleRate) + 1);
        for (; s < until; ++s) {
            const double x = mono[static_cast<std::size_t>(s)];
            power += (x * x - power) * meanRate;
            const double rms = std::sqrt(std::max(0.0, power));
            follower += (rms - follower) * (rms > follower ? up : down);
        }
        out[static_cast<std::size_t>(k)] = static_cast<float>(follower);
    }
    return out;
}

/// Low/mid/high band amplitudes (square root of the summed spectral power) of a Hann window
/// centred on each sound frame.
void bands(const std::vector<float>& mono, int sampleRate, double fps, std::int64_t frames, double lowHz,
           double highHz, std::vector<float>& low, std::vector<float>& mid, std::vector<float>& high)
{
    uint_t size = 1024;
    while (size < static_cast<double>(sampleRate) / fps && size < 16384)
        size *= 2;
    std::unique_ptr<aubio_fft_t, FftDeleter> fft(new_aubio_fft(size));
    Fvec window(new_fvec(size));
    Cvec spectrum(new_cvec(size));
    if (!fft || !window || !spectrum)
        throw std::runtime_error("aubio: cannot make an FFT of " + std::to_string(size) + " samples");
    std::vector<float> hann(size);
    for (uint_t i = 0; i < size; ++i)
        hann[i] = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / size));
    const double binHz = static_cast<double>(sampleRate) / size;
    low.assign(static_cast<std::size_t>(frames), 0.0f);
    mid = low;
    high = low;
    const auto n = static_cast<std::int64_t>(mono.size());
    for (std::int64_t k = 0; k < frames; ++k) {
        const std::int64_t start = sampleAt(k, fps, sampleRate) - size / 2;
        for (uint_t i = 0; i < size; ++i) {
            const std::int64_t s = start + i;
            window->data[i] = s >= 0 && s < n ? mono[static_cast<std::size_t>(s)] * hann[i] : 0.0f;
        }
        aubio_fft_do(fft.get(), window.get(), spectrum.get());
        double sums[3] = {0.0, 0.0, 0.0};
        for (uint_t b = 1; b < spectrum->length; ++b) {
            const double hz = b * binHz;
            const double power = static_cast<double>(spectrum->norm[b]) * spectrum->norm[b];
            sums[hz < lowHz ? 0 : hz < highHz ? 1 : 2] += power;
        }
        low[static_cast<std::size_t>(k)] = static_cast<float>(std::sqrt(sums[0]));
        mid[static_cast<std::size_t>(k)] = static_cast<float>(std::sqrt(sums[1]));
        high[static_cast<std::size_t>(k)] = static_cast<float>(std::sqrt(sums[2]));
    }
}

/// Whether the sound around sample `at` (from a hop before to four after) is above -60 dBFS.
bool audible(const std::vector<float>& mono, std::uint64_t at)
{
    const std::uint64_t from = at > kHop ? at - kHop : 0;
    const std::uint64_t to = std::min<std::uint64_t>(mono.size(), at + 4 * kHop);
    double power = 0.0;
    for (std::uint64_t s = from; s < to; ++s)
        power += static_cast<double>(mono[s]) * mono[s];
    return to > from && power / static_cast<double>(to - from) >= 1e-6;
}

/// aubio's onsets and beats (times in seconds from the sound's start), its tempo and the
/// tempo's confidence (the most aubio_tempo_get_confidence reached over the sound). Below
/// kMinTempoConfidence the beats and the tempo are dropped: aubio's tracker ticks at its default
/// period on a steady tone or noise (128 bpm on a 440 Hz sine) with a confidence near 0, where a
/// click track reaches more than 1.
void onsetsAndBeats(const std::vector<float>& mono, int sampleRate, std::vector<double>& onsets,
                    std::vector<double>& beats, double& bpm, double& confidence)
{
    const auto rate = static_cast<uint_t>(sampleRate);
    std::unique_ptr<aubio_onset_t, OnsetDeleter> onset(new_aubio_onset("default", kOnsetWindow, kHop, rate));
    std::unique_ptr<aubio_tempo_t, TempoDeleter> tempo(new_aubio_tempo("default", kOnsetWindow, kHop, rate));
    Fvec hop(new_fvec(kHop));
    Fvec onsetOut(new_fvec(1));
    Fvec tempoOut(new_fvec(1));
    if (!onset || !tempo || !hop || !onsetOut || !tempoOut)
        throw std::runtime_error("aubio: cannot analyse a sound at " + std::to_string(sampleRate) + " Hz");
    // aubio's silence gate looks at the hop where its peak picker decides, a hop or two after the
    // onset, where a click has already ended: a click followed by digital silence would be lost.
    // The gate is ours instead, over the samples around the onset (audible()).
    aubio_onset_set_silence(onset.get(), -std::numeric_limits<smpl_t>::infinity());
    const std::size_t n = mono.size();
    for (std::size_t at = 0; at < n; at += kHop) {
        for (uint_t i = 0; i < kHop; ++i)
            hop->data[i] = at + i < n ? mono[at + i] : 0.0f;
        aubio_onset_do(onset.get(), hop.get(), onsetOut.get());
        if (onsetOut->data[0] != 0.0f && audible(mono, aubio_onset_get_last(onset.get())))
            onsets.push_back(aubio_onset_get_last_s(onset.get()));
        aubio_tempo_do(tempo.get(), hop.get(), tempoOut.get());
        if (tempoOut->data[0] != 0.0f)
            beats.push_back(aubio_tempo_get_last_s(tempo.get()));
        confidence = std::max(confidence, static_cast<double>(aubio_tempo_get_confidence(tempo.get())));
    }
    if (confidence < kMinTempoConfidence)
        beats.clear();
    bpm = beats.size() >= 2 ? aubio_tempo_get_bpm(tempo.get()) : 0.0;
}

/// Sound times as scene frames inside 0..frameCount-1, increasing, each once.
std::vector<std::int64_t> toFrames(const std::vector<double>& seconds, double fps, std::int64_t offset,
                                   std::int64_t frameCount)
{
    std::vector<std::int64_t> out;
    for (double t : seconds) {
        const std::int64_t f = std::llround(t * fps) + offset;
        if (f >= 0 && f < frameCount && (out.empty() || out.back() < f))
            out.push_back(f);
    }
    return out;
}

} // namespace

const char* audioSignalName(AudioSignal signal)
{
    return kNames[static_cast<std::size_t>(signal)];
}

std::optional<AudioSignal> audioSignalFromName(std::string_view name)
{
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (name == kNames[i])
            return static_cast<AudioSignal>(i);
    return std::nullopt;
}

AudioAnalysis analyseAudio(const AudioBuffer& sound, const AnalysisSettings& settings)
{
    if (!(settings.fps > 0.0) || !std::isfinite(settings.fps))
        throw std::invalid_argument("audio analysis: fps must be positive");
    if (!(settings.lowHz > 0.0) || !(settings.highHz > settings.lowHz) || !std::isfinite(settings.highHz))
        throw std::invalid_argument("audio analysis: the band cut-offs must be 0 < lowHz < highHz");

    const double fps = settings.fps;
    const std::int64_t soundFrames = soundFrameCount(sound, fps);
    const std::int64_t frameCount =
        settings.frameCount >= 0 ? settings.frameCount : std::max<std::int64_t>(0, settings.offsetFrames + soundFrames);

    AudioAnalysis a;
    a.fps = fps;
    a.offsetFrames = settings.offsetFrames;
    for (auto& s : a.perFrame)
        s.assign(static_cast<std::size_t>(frameCount), 0.0f);
    if (soundFrames == 0)
        return a;

    const std::vector<float> mono = sound.mono();
    // The sound's own frames (frame k at k / fps seconds from its start), normalised over the file.
    std::vector<float> perSound[4];
    perSound[0] = envelope(mono, sound.sampleRate, fps, soundFrames, settings.envelopeAttack, settings.envelopeRelease);
    bands(mono, sound.sampleRate, fps, soundFrames, settings.lowHz, settings.highHz, perSound[1], perSound[2],
          perSound[3]);
    for (auto& s : perSound)
        normalise(s);

    // Laid on the scene's frames: scene frame f plays sound frame f - offsetFrames.
    for (std::int64_t f = 0; f < frameCount; ++f) {
        const std::int64_t k = f - settings.offsetFrames;
        if (k < 0 || k >= soundFrames)
            continue;
        for (int s = 0; s < 4; ++s)
            a.perFrame[s][static_cast<std::size_t>(f)] = perSound[s][static_cast<std::size_t>(k)];
    }

    std::vector<double> onsets, beats;
    onsetsAndBeats(mono, sound.sampleRate, onsets, beats, a.tempoBpm, a.tempoConfidence);
    a.onsetFrames = toFrames(onsets, fps, settings.offsetFrames, frameCount);
    a.beatFrames = toFrames(beats, fps, settings.offsetFrames, frameCount);
    for (std::int64_t f : a.onsetFrames)
        a.perFrame[static_cast<int>(AudioSignal::Onsets)][static_cast<std::size_t>(f)] = 1.0f;
    for (std::int64_t f : a.beatFrames)
        a.perFrame[static_cast<int>(AudioSignal::Beats)][static_cast<std::size_t>(f)] = 1.0f;
    return a;
}

} // namespace ks::audio
