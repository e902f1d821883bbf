#include "audio/audio_decoder.h"

#include "audio/audio_error.h"

#include <QFile>
#include <QFileInfo>

#include <sndfile.h>

#include <algorithm>
#include <memory>

namespace ks::audio {

namespace {

struct SndfileCloser
{
    void operator()(SNDFILE* f) const { sf_close(f); }
};
using SndfileHandle = std::unique_ptr<SNDFILE, SndfileCloser>;

/// libsndfile reads through a QFile, so files inside Qt's resources (a bundled example's
/// soundtrack) decode like files on disk.
sf_count_t fileLength(void* file)
{
    return static_cast<QFile*>(file)->size();
}

sf_count_t fileSeek(sf_count_t offset, int whence, void* user)
{
    auto* file = static_cast<QFile*>(user);
    const sf_count_t base = whence == SEEK_CUR ? file->pos() : whence == SEEK_END ? file->size() : 0;
    if (!file->seek(base + offset))
        return -1;
    return file->pos();
}

sf_count_t fileRead(void* data, sf_count_t count, void* file)
{
    return static_cast<QFile*>(file)->read(static_cast<char*>(data), count);
}

sf_count_t fileWrite(const void*, sf_count_t, void*)
{
    return 0;
}

sf_count_t fileTell(void* file)
{
    return static_cast<QFile*>(file)->pos();
}

SF_VIRTUAL_IO qfileIo{&fileLength, &fileSeek, &fileRead, &fileWrite, &fileTell};

[[noreturn]] void fail(const QString& path, const QString& problem)
{
    throw AudioError(QStringLiteral("%1: %2").arg(path, problem).toStdString());
}

QString formatName(int format)
{
    auto name = [](int command, int value) {
        SF_FORMAT_INFO info{};
        info.format = value;
        return sf_command(nullptr, command, &info, sizeof(info)) == 0 && info.name ? QString::fromUtf8(info.name)
                                                                                     : QString();
    };
    const QString major = name(SFC_GET_FORMAT_INFO, format & SF_FORMAT_TYPEMASK);
    const QString sub = name(SFC_GET_FORMAT_INFO, format & SF_FORMAT_SUBMASK);
    return sub.isEmpty() ? major : major + QStringLiteral(", ") + sub;
}

/// Opens `file` (named `path`) for reading and checks its header; `info` receives it. The handle
/// reads through `file`, which must outlive it.
SndfileHandle open(const QString& path, const DecodeLimits& limits, QFile& file, AudioInfo& info)
{
    const QFileInfo about(path);
    if (!about.exists())
        fail(path, QStringLiteral("no such file"));
    if (!about.isFile())
        fail(path, QStringLiteral("is not a file"));
    if (about.size() == 0)
        fail(path, QStringLiteral("is empty (0 bytes)"));
    if (!file.open(QIODevice::ReadOnly))
        fail(path, QStringLiteral("cannot be read (%1)").arg(file.errorString()));
    SF_INFO sf{};
    SndfileHandle handle(sf_open_virtual(&qfileIo, SFM_READ, &sf, &file));
    if (!handle)
        fail(path, QStringLiteral("cannot be decoded as sound (%1)").arg(QString::fromUtf8(sf_strerror(nullptr))));
    info.sampleRate = sf.samplerate;
    info.channels = sf.channels;
    info.frames = sf.frames;
    info.format = formatName(sf.format);
    if (sf.samplerate <= 0 || sf.samplerate > limits.maxSampleRate)
        fail(path, QStringLiteral("has a sample rate of %1 Hz (at most %2 Hz)").arg(sf.samplerate).arg(limits.maxSampleRate));
    if (sf.channels <= 0 || sf.channels > limits.maxChannels)
        fail(path, QStringLiteral("has %1 channels (at most %2)").arg(sf.channels).arg(limits.maxChannels));
    if (sf.frames <= 0)
        fail(path, QStringLiteral("holds no samples"));
    if (info.seconds() > limits.maxSeconds)
        fail(path, QStringLiteral("is %1 s long (at most %2 s)").arg(info.seconds(), 0, 'f', 1).arg(limits.maxSeconds));
    if (sf.frames > limits.maxSamples / sf.channels)
        fail(path, QStringLiteral("is too long to decode: %1 s of %2 channels at %3 Hz (at most %4 samples)")
                       .arg(info.seconds(), 0, 'f', 1)
                       .arg(sf.channels)
                       .arg(sf.samplerate)
                       .arg(limits.maxSamples));
    return handle;
}

} // namespace

AudioInfo probeAudio(const QString& path, const DecodeLimits& limits)
{
    AudioInfo info;
    QFile file(path);
    open(path, limits, file, info);
    return info;
}

AudioBuffer decodeAudio(const QString& path, const DecodeLimits& limits, const std::atomic<bool>* cancel)
{
    AudioInfo info;
    QFile file(path);
    const SndfileHandle handle = open(path, limits, file, info);
    AudioBuffer buffer;
    buffer.sampleRate = info.sampleRate;
    buffer.channels = info.channels;
    // Reserved, not filled: filling a long song's buffer is itself long (seconds for an hour), so
    // each block is made and read in turn, the cancel flag read between them.
    buffer.samples.reserve(static_cast<std::size_t>(info.frames * info.channels));
    // Scaled so that integer encodings come out in [-1, 1] and floats keep their values.
    sf_command(handle.get(), SFC_SET_NORM_FLOAT, nullptr, SF_TRUE);
    sf_count_t read = 0;
    while (read < info.frames) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            fail(path, QStringLiteral("decoding was cancelled"));
        const sf_count_t want = std::min<sf_count_t>(kDecodeBlockFrames, info.frames - read);
        buffer.samples.resize(static_cast<std::size_t>((read + want) * info.channels));
        const sf_count_t n = sf_readf_float(handle.get(), buffer.samples.data() + read * info.channels, want);
        if (n <= 0)
            break; // cut short: the samples it has
        read += n;
    }
    if (read <= 0)
        fail(path, QStringLiteral("holds no samples that decode (%1)").arg(QString::fromUtf8(sf_strerror(handle.get()))));
    buffer.samples.resize(static_cast<std::size_t>(read * info.channels));
    return buffer;
}

} // namespace ks::audio
