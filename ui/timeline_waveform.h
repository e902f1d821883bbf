#pragma once

#include "audio/audio_buffer.h"

#include <QObject>
#include <QRect>

#include <cstdint>
#include <memory>
#include <vector>

class QPainter;

namespace ks::ui {

class Timeline;

/// The loudest sample and the RMS level of a stretch of sound, both in [0, 1].
struct WaveColumn
{
    float peak = 0.0f;
    float rms = 0.0f;
};

/// A soundtrack's level, summarised once (WaveformSummary::of, on a worker thread: a long song
/// takes a while) in blocks of a few samples, so that any zoom of the timeline draws each pixel
/// column from the blocks under it without touching the samples again.
struct WaveformSummary
{
    static constexpr int kBlock = 32;        ///< samples per fine block (~0.7 ms at 48 kHz)
    static constexpr int kCoarse = 32;       ///< fine blocks per coarse block
    int sampleRate = 0;
    std::int64_t samples = 0;                ///< mono samples summarised
    std::vector<float> peak, sumSquares;     ///< per fine block
    std::vector<float> coarsePeak, coarseSumSquares;

    /// The summary of `sound`'s mono mix.
    static WaveformSummary of(const audio::AudioBuffer& sound);
    /// Level of samples [from, to) (clamped to the sound; empty outside it).
    WaveColumn range(std::int64_t from, std::int64_t to) const;
};

/// The waveform under the timeline ruler: the soundtrack's peak (light) and RMS (dark) level per
/// pixel column, placed on the shot by settings.audio.offsetFrames, drawn by Timeline::paintRuler
/// behind the ticks at the timeline's zoom and scroll.
class TimelineWaveform : public QObject
{
    Q_OBJECT
public:
    explicit TimelineWaveform(QObject* parent = nullptr);

    /// The summary to draw (nullptr: none); `changed` follows.
    void setSummary(std::shared_ptr<const WaveformSummary> summary);
    const WaveformSummary* summary() const { return m_summary.get(); }
    /// The sound's first sample plays at shot frame `offsetFrames`, frames at `fps`.
    void setPlacement(int fps, std::int64_t offsetFrames);

    /// The level drawn in the timeline's pixel column `x` (the sound under that column).
    WaveColumn columnAt(const Timeline& timeline, int x) const;
    /// Draws every column of `area` (the ruler's scale, right of the lane headers).
    void paint(QPainter& p, const Timeline& timeline, const QRect& area) const;

signals:
    void changed();

private:
    std::int64_t sampleAtFrame(double frame) const;

    std::shared_ptr<const WaveformSummary> m_summary;
    int m_fps = 30;
    std::int64_t m_offsetFrames = 0;
};

} // namespace ks::ui
