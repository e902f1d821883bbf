#include "timeline_waveform.h"

#include "timeline.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace ks::ui {

WaveformSummary WaveformSummary::of(const audio::AudioBuffer& sound)
{
    WaveformSummary s;
    s.sampleRate = sound.sampleRate;
    const std::vector<float> mono = sound.mono();
    s.samples = static_cast<std::int64_t>(mono.size());
    const std::size_t blocks = (mono.size() + kBlock - 1) / kBlock;
    s.peak.assign(blocks, 0.0f);
    s.sumSquares.assign(blocks, 0.0f);
    for (std::size_t i = 0; i < mono.size(); ++i) {
        const float v = std::clamp(mono[i], -1.0f, 1.0f);
        const std::size_t b = i / kBlock;
        s.peak[b] = std::max(s.peak[b], std::abs(v));
        s.sumSquares[b] += v * v;
    }
    const std::size_t coarse = (blocks + kCoarse - 1) / kCoarse;
    s.coarsePeak.assign(coarse, 0.0f);
    s.coarseSumSquares.assign(coarse, 0.0f);
    for (std::size_t b = 0; b < blocks; ++b) {
        s.coarsePeak[b / kCoarse] = std::max(s.coarsePeak[b / kCoarse], s.peak[b]);
        s.coarseSumSquares[b / kCoarse] += s.sumSquares[b];
    }
    return s;
}

WaveColumn WaveformSummary::range(std::int64_t from, std::int64_t to) const
{
    from = std::max<std::int64_t>(from, 0);
    to = std::min(to, samples);
    if (to <= from)
        return {};
    // Whole blocks: a column is at least a block wide at the widest zoom that matters, and the
    // block under a narrower one stands for it.
    std::int64_t b = from / kBlock;
    const std::int64_t end = std::max(b + 1, (to + kBlock - 1) / kBlock);
    float peakValue = 0.0f;
    double sum = 0.0;
    while (b < end) {
        if (b % kCoarse == 0 && b + kCoarse <= end) {
            peakValue = std::max(peakValue, coarsePeak[static_cast<std::size_t>(b / kCoarse)]);
            sum += coarseSumSquares[static_cast<std::size_t>(b / kCoarse)];
            b += kCoarse;
        } else {
            peakValue = std::max(peakValue, peak[static_cast<std::size_t>(b)]);
            sum += sumSquares[static_cast<std::size_t>(b)];
            ++b;
        }
    }
    const std::int64_t first = from / kBlock * kBlock;
    const std::int64_t counted = std::min(end * kBlock, samples) - first;
    return {peakValue, static_cast<float>(std::sqrt(sum / static_cast<double>(std::max<std::int64_t>(1, counted))))};
}

TimelineWaveform::TimelineWaveform(QObject* parent) : QObject(parent) {}

void TimelineWaveform::setSummary(std::shared_ptr<const WaveformSummary> summary)
{
    m_summary = std::move(summary);
    emit changed();
}

void TimelineWaveform::setPlacement(int fps, std::int64_t offsetFrames)
{
    if (fps == m_fps && offsetFrames == m_offsetFrames)
        return;
    m_fps = std::max(1, fps);
    m_offsetFrames = offsetFrames;
    emit changed();
}

std::int64_t TimelineWaveform::sampleAtFrame(double frame) const
{
    return static_cast<std::int64_t>(
        std::floor((frame - static_cast<double>(m_offsetFrames)) * m_summary->sampleRate / m_fps));
}

WaveColumn TimelineWaveform::columnAt(const Timeline& timeline, int x) const
{
    if (!m_summary || m_summary->sampleRate <= 0)
        return {};
    // Frame f's sound, [f, f + 1) / fps, lies under frame f's cell, centred on frameToX(f).
    const double ppf = timeline.pixelsPerFrame();
    const double from = (x - timeline.headerWidth()) / ppf + timeline.firstVisibleFrame();
    const double to = from + 1.0 / ppf;
    const double shotEnd = timeline.frameCount();
    if (to <= 0.0 || from >= shotEnd)
        return {};
    return m_summary->range(sampleAtFrame(std::max(0.0, from)), sampleAtFrame(std::min(to, shotEnd)));
}

void TimelineWaveform::paint(QPainter& p, const Timeline& timeline, const QRect& area) const
{
    if (!m_summary)
        return;
    const QColor peakColour = QColor(70, 140, 220, 110);
    const QColor rmsColour = QColor(40, 95, 175, 170);
    const double mid = area.center().y() + 0.5;
    const double half = area.height() / 2.0 - 1.0;
    p.save();
    for (int x = area.left(); x <= area.right(); ++x) {
        const WaveColumn c = columnAt(timeline, x);
        if (c.peak <= 0.0f)
            continue;
        // At least one pixel tall: a quiet passage is still visibly there.
        const double ph = std::max(0.5, c.peak * half);
        const double rh = std::min(ph, static_cast<double>(c.rms) * half);
        p.fillRect(QRectF(x, mid - ph, 1.0, 2.0 * ph), peakColour);
        if (rh > 0.0)
            p.fillRect(QRectF(x, mid - rh, 1.0, 2.0 * rh), rmsColour);
    }
    p.restore();
}

} // namespace ks::ui
