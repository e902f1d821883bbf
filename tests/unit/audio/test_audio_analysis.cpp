// The soundtrack's analysis per scene frame (aubio): onsets at the clicks a test wrote, an envelope
// that follows a burst and rests in silence, bands that tell a 60 Hz tone from a 5 kHz one, the
// offset that lays the sound on the scene's frames.

#include "audio/audio_analysis.h"
#include "audio/audio_decoder.h"
#include "sound_files.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks::audio;

namespace {

constexpr int kRate = 44'100;
constexpr double kFps = 30.0;

void tone(std::vector<float>& s, double from, double to, double hz, double amplitude)
{
    for (auto i = std::size_t(from * kRate); i < std::size_t(to * kRate) && i < s.size(); ++i)
        s[i] += float(amplitude * std::sin(2.0 * std::numbers::pi * hz * double(i) / kRate));
}

/// A click: 20 ms of noise (a fixed generator) decaying in 4 ms, loud.
void click(std::vector<float>& s, double at)
{
    const auto start = std::size_t(at * kRate);
    std::uint32_t state = 12345;
    for (std::size_t i = 0; i < std::size_t(0.020 * kRate); ++i) {
        state = state * 1664525u + 1013904223u;
        const double noise = double(state >> 8) / double(1u << 24) * 2.0 - 1.0;
        s[start + i] += float(0.9 * std::exp(-double(i) / (0.004 * kRate)) * noise);
    }
}

const std::vector<double> kClicks{0.5, 1.0, 1.5};

/// 4 s: silence, clicks at 0.5, 1.0, 1.5 s, a 440 Hz burst 2.0..2.6 s, silence.
std::vector<float> clicksBurstSilence()
{
    std::vector<float> s(std::size_t(4 * kRate), 0.0f);
    for (double t : kClicks)
        click(s, t);
    tone(s, 2.0, 2.6, 440.0, 0.5);
    return s;
}

} // namespace

class TestAudioAnalysis : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    AudioBuffer written(const char* name, const std::vector<float>& samples)
    {
        const QString path = m_dir.filePath(QString::fromLatin1(name));
        ks::testing::writeSound(path, samples, kRate);
        return decodeAudio(path);
    }

private slots:
    void signalNamesRoundTrip()
    {
        for (int i = 0; i < kAudioSignalCount; ++i)
            QCOMPARE(audioSignalFromName(audioSignalName(AudioSignal(i))), std::optional(AudioSignal(i)));
        QCOMPARE(audioSignalFromName("bass"), std::nullopt);
    }

    void onsetsAreAtTheClicks()
    {
        const AudioAnalysis a = analyseAudio(written("clicks.wav", clicksBurstSilence()), {.fps = kFps});
        QCOMPARE(a.frameCount(), 120);
        QString found;
        for (auto f : a.onsetFrames)
            found += QString::number(f) + QLatin1Char(' ');
        for (double t : kClicks) {
            const auto expected = std::int64_t(std::llround(t * kFps));
            const bool near = std::any_of(a.onsetFrames.begin(), a.onsetFrames.end(),
                                          [&](std::int64_t f) { return std::abs(f - expected) <= 1; });
            QVERIFY2(near, qPrintable(QStringLiteral("no onset near frame %1; onsets: %2").arg(expected).arg(found)));
            QCOMPARE(a.signal(AudioSignal::Onsets)[std::size_t(*std::find_if(
                         a.onsetFrames.begin(), a.onsetFrames.end(),
                         [&](std::int64_t f) { return std::abs(f - expected) <= 1; }))],
                     1.0f);
        }
        // Nothing starts in the silence after the burst.
        for (auto f : a.onsetFrames)
            QVERIFY2(f < 85, qPrintable(found));
    }

    void theEnvelopeRisesInTheBurstAndRestsInSilence()
    {
        const AudioAnalysis a = analyseAudio(written("burst.wav", clicksBurstSilence()), {.fps = kFps});
        const std::vector<float>& e = a.signal(AudioSignal::Envelope);
        for (int f = 62; f <= 77; ++f)
            QVERIFY2(e[std::size_t(f)] > 0.5f, qPrintable(QStringLiteral("frame %1: %2").arg(f).arg(e[std::size_t(f)])));
        QVERIFY(*std::max_element(e.begin(), e.end()) == 1.0f);
        for (int f = 96; f < 120; ++f) // once the release has passed
            QVERIFY2(e[std::size_t(f)] < 0.02f, qPrintable(QStringLiteral("frame %1: %2").arg(f).arg(e[std::size_t(f)])));
        for (int f = 0; f < 14; ++f)
            QCOMPARE(e[std::size_t(f)], 0.0f);
        for (float v : e)
            QVERIFY(v >= 0.0f && v <= 1.0f);
    }

    void theLowBandHearsSixtyHertzNotFiveKilohertz()
    {
        // 1 s of 60 Hz, then 1 s of 5 kHz, as loud.
        std::vector<float> s(std::size_t(2 * kRate), 0.0f);
        tone(s, 0.0, 1.0, 60.0, 0.5);
        tone(s, 1.0, 2.0, 5000.0, 0.5);
        const AudioAnalysis a = analyseAudio(written("tones.wav", s), {.fps = kFps, .lowHz = 200, .highHz = 2000});
        const auto& low = a.signal(AudioSignal::Low);
        const auto& mid = a.signal(AudioSignal::Mid);
        const auto& high = a.signal(AudioSignal::High);
        QCOMPARE(a.frameCount(), 60);
        for (int f = 3; f < 27; ++f) {
            QVERIFY2(low[std::size_t(f)] > 0.8f, qPrintable(QString::number(low[std::size_t(f)])));
            QVERIFY2(high[std::size_t(f)] < 0.05f, qPrintable(QString::number(high[std::size_t(f)])));
        }
        for (int f = 33; f < 58; ++f) {
            QVERIFY2(low[std::size_t(f)] < 0.05f, qPrintable(QString::number(low[std::size_t(f)])));
            QVERIFY2(high[std::size_t(f)] > 0.8f, qPrintable(QString::number(high[std::size_t(f)])));
        }
        // Neither tone is in the mid band but for the window's leakage at the switch.
        for (int f = 3; f < 58; ++f)
            if (f < 27 || f >= 33)
                QVERIFY2(mid[std::size_t(f)] < 0.2f, qPrintable(QStringLiteral("frame %1: %2").arg(f).arg(mid[std::size_t(f)])));
    }

    void theOffsetLaysTheSoundOnTheScenesFrames()
    {
        const AudioBuffer sound = written("offset.wav", clicksBurstSilence());
        const AudioAnalysis plain = analyseAudio(sound, {.fps = kFps});
        const AudioAnalysis late = analyseAudio(sound, {.fps = kFps, .offsetFrames = 10, .frameCount = 100});
        QCOMPARE(late.frameCount(), 100);
        for (int f = 0; f < 100; ++f)
            for (int s = 0; s < kAudioSignalCount; ++s)
                QCOMPARE(late.perFrame[s][std::size_t(f)], f < 10 ? 0.0f : plain.perFrame[s][std::size_t(f - 10)]);
        std::vector<std::int64_t> shifted;
        for (auto f : plain.onsetFrames)
            if (f + 10 < 100)
                shifted.push_back(f + 10);
        QCOMPARE(late.onsetFrames, shifted);

        const AudioAnalysis early = analyseAudio(sound, {.fps = kFps, .offsetFrames = -30});
        QCOMPARE(early.frameCount(), 90);
        QCOMPARE(early.signal(AudioSignal::Envelope)[40], plain.signal(AudioSignal::Envelope)[70]);
    }

    void theAnalysisIsDeterministic()
    {
        const AudioBuffer sound = written("again.wav", clicksBurstSilence());
        const AudioAnalysis a = analyseAudio(sound, {.fps = 24});
        const AudioAnalysis b = analyseAudio(sound, {.fps = 24});
        for (int s = 0; s < kAudioSignalCount; ++s)
            QCOMPARE(a.perFrame[s], b.perFrame[s]);
        QCOMPARE(a.beatFrames, b.beatFrames);
        QCOMPARE(a.tempoBpm, b.tempoBpm);
    }

    // aubio's tracker ticks at its default period on a steady tone (128 bpm on a 440 Hz sine) with
    // a confidence near 0: no beats and no tempo. A click track at 120 bpm keeps its beats, half a
    // second apart, with a confidence above the threshold.
    void beatsNeedAConfidentTempo()
    {
        std::vector<float> sine(std::size_t(8 * kRate), 0.0f);
        tone(sine, 0.0, 8.0, 440.0, 0.5);
        const AudioAnalysis steady = analyseAudio(written("sine.wav", sine), {.fps = kFps});
        QVERIFY2(steady.tempoConfidence < kMinTempoConfidence, qPrintable(QString::number(steady.tempoConfidence)));
        QVERIFY(steady.beatFrames.empty());
        QCOMPARE(steady.tempoBpm, 0.0);
        const auto& pulses = steady.signal(AudioSignal::Beats);
        QVERIFY(std::all_of(pulses.begin(), pulses.end(), [](float v) { return v == 0.0f; }));

        std::vector<float> clicks(std::size_t(8 * kRate), 0.0f);
        for (double t = 0.25; t < 7.9; t += 0.5)
            click(clicks, t);
        const AudioAnalysis track = analyseAudio(written("track.wav", clicks), {.fps = kFps});
        QVERIFY2(track.tempoConfidence > 1.0, qPrintable(QString::number(track.tempoConfidence)));
        QVERIFY2(track.beatFrames.size() >= 6, qPrintable(QString::number(track.beatFrames.size())));
        QVERIFY2(std::abs(track.tempoBpm - 120.0) < 3.0, qPrintable(QString::number(track.tempoBpm)));
        for (std::size_t i = 1; i < track.beatFrames.size(); ++i) // 15 frames apart, give or take one
            QVERIFY(std::abs(track.beatFrames[i] - track.beatFrames[i - 1] - 15) <= 1);
    }

    void silenceAndBadSettings()
    {
        const AudioAnalysis quiet = analyseAudio(written("quiet.wav", std::vector<float>(kRate)), {.fps = kFps});
        QCOMPARE(quiet.frameCount(), 30);
        for (const auto& s : quiet.perFrame)
            QVERIFY(std::all_of(s.begin(), s.end(), [](float v) { return v == 0.0f; }));
        QVERIFY(quiet.onsetFrames.empty());
        QVERIFY(quiet.beatFrames.empty());
        QCOMPARE(quiet.tempoConfidence, 0.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, analyseAudio(AudioBuffer{}, {.fps = 0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, analyseAudio(AudioBuffer{}, {.lowHz = 3000, .highHz = 2000}));
        QCOMPARE(analyseAudio(AudioBuffer{}, {.frameCount = 12}).frameCount(), 12);
    }
};

QTEST_GUILESS_MAIN(TestAudioAnalysis)
#include "test_audio_analysis.moc"
