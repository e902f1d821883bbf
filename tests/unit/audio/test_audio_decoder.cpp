// Decoding a soundtrack through libsndfile: the samples of files libsndfile wrote come back, and
// every damaged file (missing, empty, not sound, cut short, absurdly long) is one clear line; a
// decode reads block by block and stops at the next block once cancelled.

#include "audio/audio_decoder.h"
#include "audio/audio_error.h"
#include "sound_files.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <sndfile.h>

#include <atomic>
#include <cmath>
#include <numbers>

using namespace ks::audio;

namespace {

/// A 440 Hz sine at half amplitude, `channels` channels (channel c scaled by 1/(c+1)).
std::vector<float> sine(int sampleRate, int channels, int frames)
{
    std::vector<float> s(static_cast<std::size_t>(frames * channels));
    for (int f = 0; f < frames; ++f)
        for (int c = 0; c < channels; ++c)
            s[static_cast<std::size_t>(f * channels + c)] = static_cast<float>(
                0.5 * std::sin(2.0 * std::numbers::pi * 440.0 * f / sampleRate) / (c + 1));
    return s;
}

QString errorOf(const QString& path, const DecodeLimits& limits = {})
{
    try {
        decodeAudio(path, limits);
    } catch (const AudioError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestAudioDecoder : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    QString file(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }

private slots:
    void decodesWhatLibsndfileWrote_data()
    {
        QTest::addColumn<int>("format");
        QTest::addColumn<int>("channels");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("wav 16-bit mono") << (SF_FORMAT_WAV | SF_FORMAT_PCM_16) << 1 << 1.0 / 16384;
        QTest::newRow("wav float stereo") << (SF_FORMAT_WAV | SF_FORMAT_FLOAT) << 2 << 0.0;
        QTest::newRow("flac 24-bit stereo") << (SF_FORMAT_FLAC | SF_FORMAT_PCM_24) << 2 << 1.0 / 4'000'000;
        QTest::newRow("ogg vorbis mono") << (SF_FORMAT_OGG | SF_FORMAT_VORBIS) << 1 << 0.05;
    }

    void decodesWhatLibsndfileWrote()
    {
        QFETCH(int, format);
        QFETCH(int, channels);
        QFETCH(double, tolerance);
        const int rate = 44'100, frames = 22'050;
        const std::vector<float> written = sine(rate, channels, frames);
        const QString path = file("sound.any");
        ks::testing::writeSound(path, written, rate, channels, format);

        const AudioInfo info = probeAudio(path);
        QCOMPARE(info.sampleRate, rate);
        QCOMPARE(info.channels, channels);
        QCOMPARE(info.frames, frames);
        QVERIFY(!info.format.isEmpty());

        const AudioBuffer b = decodeAudio(path);
        QCOMPARE(b.sampleRate, rate);
        QCOMPARE(b.channels, channels);
        QCOMPARE(b.frames(), frames);
        QCOMPARE(b.seconds(), 0.5);
        double worst = 0.0;
        for (std::size_t i = 0; i < written.size(); ++i)
            worst = std::max(worst, std::abs(double(b.samples[i]) - written[i]));
        QVERIFY2(worst <= tolerance, qPrintable(QString::number(worst)));

        const std::vector<float> mono = b.mono();
        QCOMPARE(mono.size(), std::size_t(frames));
        double meanOfChannels = 0.0;
        for (int c = 0; c < channels; ++c)
            meanOfChannels += b.samples[std::size_t(1000 * channels + c)];
        QCOMPARE(mono[1000], float(meanOfChannels / channels));
    }

    void aFileCutShortGivesTheSamplesItHas()
    {
        const QString path = file("cut.wav");
        ks::testing::writeSound(path, sine(48'000, 1, 48'000), 48'000);
        QFile f(path);
        QVERIFY(f.resize(44 + 2 * 12'000)); // header + a quarter of the samples
        const AudioBuffer b = decodeAudio(path);
        QVERIFY2(b.frames() > 0 && b.frames() <= 12'000, qPrintable(QString::number(b.frames())));
    }

    void aLongFileDecodesBlockByBlockAndCancels()
    {
        // Three and a half blocks: read in kDecodeBlockFrames pieces, every sample as written
        // (16-bit PCM: k / 32768 exactly).
        const QString path = file("blocks.wav");
        const int frames = int(3 * kDecodeBlockFrames + kDecodeBlockFrames / 2);
        const std::vector<float> written = sine(48'000, 2, frames);
        ks::testing::writeSound(path, written, 48'000, 2);
        std::atomic<bool> cancel{false};
        const AudioBuffer b = decodeAudio(path, {}, &cancel);
        QCOMPARE(b.frames(), std::int64_t(frames));
        for (std::size_t i = 0; i < written.size(); ++i)
            QVERIFY(std::abs(b.samples[i] - written[i]) <= 1.0f / 32768.0f);
        QCOMPARE(decodeAudio(path).samples, b.samples);
        // A decode whose caller went away stops at the next block with one line.
        cancel = true;
        try {
            decodeAudio(path, {}, &cancel);
            QFAIL("a cancelled decode returned");
        } catch (const AudioError& e) {
            QCOMPARE(QString::fromUtf8(e.what()), path + QStringLiteral(": decoding was cancelled"));
        }
    }

    void damagedFilesAreOneClearLine()
    {
        QCOMPARE(errorOf(file("missing.wav")), file("missing.wav") + QStringLiteral(": no such file"));
        QCOMPARE(errorOf(m_dir.path()), m_dir.path() + QStringLiteral(": is not a file"));

        QFile empty(file("empty.wav"));
        QVERIFY(empty.open(QIODevice::WriteOnly));
        empty.close();
        QCOMPARE(errorOf(empty.fileName()), empty.fileName() + QStringLiteral(": is empty (0 bytes)"));

        // A picture named like a sound: libsndfile looks at the bytes, not the extension.
        QFile png(file("picture.wav"));
        QVERIFY(png.open(QIODevice::WriteOnly));
        png.write(QByteArray::fromHex("89504e470d0a1a0a0000000d49484452") + QByteArray(200, 'x'));
        png.close();
        const QString notSound = errorOf(png.fileName());
        QVERIFY2(notSound.startsWith(png.fileName() + QStringLiteral(": cannot be decoded as sound (")), qPrintable(notSound));
        QVERIFY(!notSound.contains(QLatin1Char('\n')));

        // A sound named like something else decodes.
        const QString misnamed = file("sound.png");
        ks::testing::writeSound(misnamed, sine(8'000, 1, 800), 8'000);
        QCOMPARE(decodeAudio(misnamed).frames(), 800);
    }

    void aTenHourFileIsRefusedFromItsHeader()
    {
        // 10 h of 192 kHz 16-bit mono: a WAV header and 13.8 GB of (sparse) samples.
        const QString path = file("long.wav");
        ks::testing::writeSound(path, std::vector<float>(192'000), 192'000);
        const qint64 dataBytes = qint64(10) * 3600 * 192'000 * 2;
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.resize(44 + dataBytes));
        auto put32 = [&](qint64 at, quint32 v) {
            QVERIFY(f.seek(at));
            const char bytes[4] = {char(v & 0xff), char((v >> 8) & 0xff), char((v >> 16) & 0xff), char(v >> 24)};
            QCOMPARE(f.write(bytes, 4), qint64(4));
        };
        put32(4, quint32(36 + dataBytes));   // RIFF size (wraps: what a naive writer does past 4 GB)
        put32(40, quint32(0xFFFFFFF0u));      // data size: as large as a WAV can say
        f.close();
        const QString error = errorOf(path);
        QVERIFY2(error.startsWith(path + QStringLiteral(": is ")) && error.contains(QStringLiteral("at most")),
                 qPrintable(error));

        DecodeLimits small;
        small.maxSeconds = 0.5;
        const QString shortPath = file("second.wav");
        ks::testing::writeSound(shortPath, std::vector<float>(8'000), 8'000);
        QCOMPARE(errorOf(shortPath, small), shortPath + QStringLiteral(": is 1.0 s long (at most 0.5 s)"));
        DecodeLimits few;
        few.maxSamples = 100;
        QVERIFY(errorOf(shortPath, few).contains(QStringLiteral("too long to decode")));
    }
};

QTEST_GUILESS_MAIN(TestAudioDecoder)
#include "test_audio_decoder.moc"
