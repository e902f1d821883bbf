#include "audio_command.h"

#include "commands.h"

#include "audio/audio_analysis.h"
#include "audio/audio_decoder.h"
#include "audio/audio_error.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

namespace ks::app {

namespace {

struct BadOption
{
    QString message;
};

struct AudioArgs
{
    QString file;
    audio::AnalysisSettings analysis;
    bool json = false;
    bool help = false;
};

void printLine(std::FILE* stream, const QString& text)
{
    std::fputs(text.toLocal8Bit().constData(), stream);
    std::fputc('\n', stream);
    std::fflush(stream);
}

double number(const QString& option, const char* value, double lo, double hi)
{
    bool ok = false;
    const double v = QString::fromLocal8Bit(value).toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < lo || v > hi)
        throw BadOption{option + QStringLiteral(": expected a number from %1 to %2, got '%3'")
                                     .arg(lo).arg(hi).arg(QString::fromLocal8Bit(value))};
    return v;
}

std::int64_t integer(const QString& option, const char* value, std::int64_t lo, std::int64_t hi)
{
    bool ok = false;
    const qlonglong v = QString::fromLocal8Bit(value).toLongLong(&ok);
    if (!ok || v < lo || v > hi)
        throw BadOption{option + QStringLiteral(": expected a whole number from %1 to %2, got '%3'")
                                     .arg(lo).arg(hi).arg(QString::fromLocal8Bit(value))};
    return v;
}

constexpr std::int64_t kMaxFrames = 1'000'000;

AudioArgs parseArgs(int argc, char** argv)
{
    AudioArgs a;
    for (int i = 2; i < argc; ++i) {
        const QString name = QString::fromLocal8Bit(argv[i]);
        auto value = [&]() -> const char* {
            if (i + 1 >= argc)
                throw BadOption{name + QStringLiteral(": missing its value")};
            return argv[++i];
        };
        if (name == QLatin1String("--help") || name == QLatin1String("-h"))
            a.help = true;
        else if (name == QLatin1String("--json"))
            a.json = true;
        else if (name == QLatin1String("--fps"))
            a.analysis.fps = number(name, value(), 1, 1000);
        else if (name == QLatin1String("--offset"))
            a.analysis.offsetFrames = integer(name, value(), -kMaxFrames, kMaxFrames);
        else if (name == QLatin1String("--frames"))
            a.analysis.frameCount = integer(name, value(), 0, kMaxFrames);
        else if (name == QLatin1String("--low-hz"))
            a.analysis.lowHz = number(name, value(), 1, 20000);
        else if (name == QLatin1String("--high-hz"))
            a.analysis.highHz = number(name, value(), 1, 40000);
        else if (name.startsWith(QLatin1Char('-')) && name.size() > 1)
            throw BadOption{QStringLiteral("audio: unknown option '%1' (see 'keyswarm audio --help')").arg(name)};
        else if (a.file.isEmpty())
            a.file = name;
        else
            throw BadOption{QStringLiteral("audio: one sound FILE only (got '%1' and '%2')").arg(a.file, name)};
    }
    if (a.help)
        return a;
    if (a.file.isEmpty())
        throw BadOption{QStringLiteral("audio: missing the sound FILE to analyse")};
    if (!(a.analysis.highHz > a.analysis.lowHz))
        throw BadOption{QStringLiteral("--high-hz: must be above --low-hz (%1 Hz)").arg(a.analysis.lowHz)};
    return a;
}

/// Four decimals: the signals are in [0, 1] and a pipeline reads them, not a float dump.
double rounded(float v)
{
    return std::round(static_cast<double>(v) * 1e4) / 1e4;
}

QJsonArray framesJson(const std::vector<std::int64_t>& frames)
{
    QJsonArray out;
    for (std::int64_t f : frames)
        out.append(static_cast<qint64>(f));
    return out;
}

QString framesText(const std::vector<std::int64_t>& frames)
{
    QStringList parts;
    for (std::int64_t f : frames)
        parts << QString::number(f);
    return parts.isEmpty() ? QStringLiteral("none") : parts.join(QLatin1Char(' '));
}

constexpr audio::AudioSignal kContinuous[] = {audio::AudioSignal::Envelope, audio::AudioSignal::Low,
                                              audio::AudioSignal::Mid, audio::AudioSignal::High};

void print(const AudioArgs& args, const audio::AudioInfo& info, const audio::AudioAnalysis& a)
{
    if (args.json) {
        QJsonObject o;
        o[QStringLiteral("file")] = args.file;
        o[QStringLiteral("sampleRate")] = info.sampleRate;
        o[QStringLiteral("channels")] = info.channels;
        o[QStringLiteral("seconds")] = info.seconds();
        o[QStringLiteral("fps")] = a.fps;
        o[QStringLiteral("offsetFrames")] = static_cast<qint64>(a.offsetFrames);
        o[QStringLiteral("frames")] = static_cast<qint64>(a.frameCount());
        o[QStringLiteral("lowHz")] = args.analysis.lowHz;
        o[QStringLiteral("highHz")] = args.analysis.highHz;
        o[QStringLiteral("tempo")] = std::round(a.tempoBpm * 100.0) / 100.0;
        o[QStringLiteral("tempoConfidence")] = std::round(a.tempoConfidence * 1000.0) / 1000.0;
        o[QStringLiteral("onsets")] = framesJson(a.onsetFrames);
        o[QStringLiteral("beats")] = framesJson(a.beatFrames);
        for (audio::AudioSignal s : kContinuous) {
            QJsonArray values;
            for (float v : a.signal(s))
                values.append(rounded(v));
            o[QString::fromLatin1(audio::audioSignalName(s))] = values;
        }
        std::fputs(QJsonDocument(o).toJson(QJsonDocument::Compact).constData(), stdout);
        std::fputc('\n', stdout);
        return;
    }
    std::FILE* out = stdout;
    printLine(out, QStringLiteral("%1: %2 Hz, %3 channel(s), %4 s (%5)")
                       .arg(args.file).arg(info.sampleRate).arg(info.channels)
                       .arg(info.seconds(), 0, 'f', 3).arg(info.format));
    printLine(out, QStringLiteral("fps %1, offset %2, frames %3, bands below %4 Hz / above %5 Hz")
                       .arg(a.fps).arg(a.offsetFrames).arg(a.frameCount()).arg(args.analysis.lowHz)
                       .arg(args.analysis.highHz));
    printLine(out, QStringLiteral("tempo: %1 bpm (confidence %2)").arg(a.tempoBpm, 0, 'f', 2).arg(a.tempoConfidence, 0, 'f', 3));
    printLine(out, QStringLiteral("onsets: ") + framesText(a.onsetFrames));
    printLine(out, QStringLiteral("beats: ") + framesText(a.beatFrames));
    printLine(out, QStringLiteral("frame envelope low mid high"));
    for (std::int64_t f = 0; f < a.frameCount(); ++f) {
        QString line = QString::number(f);
        for (audio::AudioSignal s : kContinuous)
            line += QLatin1Char(' ') + QString::number(rounded(a.signal(s)[static_cast<std::size_t>(f)]), 'f', 4);
        printLine(out, line);
    }
}

} // namespace

const char* audioHelp()
{
    return "Usage: keyswarm audio FILE [--fps N] [--offset N] [--frames N] [--low-hz F] [--high-hz F] [--json]\n"
           "Analyses a sound file (WAV, FLAC, Ogg, MP3) per frame, as audio drivers see it.\n"
           "\n"
           "  --fps N        frames per second (default 30)\n"
           "  --offset N     the frame at which the sound starts (settings.audio.offsetFrames; default 0)\n"
           "  --frames N     frames to analyse (default: up to the end of the sound)\n"
           "  --low-hz F     the low/mid band cut-off (default 200)\n"
           "  --high-hz F    the mid/high band cut-off (default 2000)\n"
           "  --json         one JSON object: tempo, tempoConfidence, onsets, beats, envelope, low, mid, high\n"
           "\n"
           "Prints the tempo (bpm) and its confidence, the frames of onsets and beats (none when the\n"
           "confidence is below 0.1: a steady tone has no beat), and per frame the envelope and\n"
           "the low/mid/high band energies, each in [0, 1] (1 is the loudest frame of the file).\n"
           "A missing or damaged file is one line on stderr and exit status 2.\n";
}

int runAudioCommand(int argc, char** argv)
{
    AudioArgs args;
    try {
        args = parseArgs(argc, argv);
    } catch (const BadOption& e) {
        printLine(stderr, QStringLiteral("keyswarm: ") + e.message);
        return kExitBadInput;
    }
    if (args.help) {
        std::fputs(audioHelp(), stdout);
        return kExitOk;
    }
    try {
        const audio::AudioInfo info = audio::probeAudio(args.file);
        const audio::AudioBuffer sound = audio::decodeAudio(args.file);
        print(args, info, audio::analyseAudio(sound, args.analysis));
        return kExitOk;
    } catch (const audio::AudioError& e) {
        printLine(stderr, QStringLiteral("keyswarm: ") + QString::fromUtf8(e.what()));
        return kExitBadInput;
    }
}

} // namespace ks::app
