#pragma once

// Sound files for the audio tests, written by libsndfile itself (real files in every format it
// decodes). Tests that include this link PkgConfig::KEYSWARM_SNDFILE.

#include <QFile>
#include <QString>
#include <QTest>

#include <sndfile.h>

#include <vector>

namespace ks::testing {

/// Writes `samples` (frames of `channels` interleaved values in [-1, 1]) to `path` at
/// `sampleRate` in `format` (16-bit PCM WAV unless said); fails the running test if libsndfile
/// refuses.
inline void writeSound(const QString& path, const std::vector<float>& samples, int sampleRate, int channels = 1,
                       int format = SF_FORMAT_WAV | SF_FORMAT_PCM_16)
{
    SF_INFO info{};
    info.samplerate = sampleRate;
    info.channels = channels;
    info.format = format;
    SNDFILE* f = sf_open(QFile::encodeName(path).constData(), SFM_WRITE, &info);
    QVERIFY2(f, sf_strerror(nullptr));
    const auto frames = static_cast<sf_count_t>(samples.size()) / channels;
    QCOMPARE(sf_writef_float(f, samples.data(), frames), frames);
    sf_close(f);
}

} // namespace ks::testing
