#include "document/soundtrack.h"

#include "audio/audio_decoder.h"
#include "audio/audio_error.h"
#include "document/document_error.h"
#include "document/scene.h"
#include "sim/audio_driver.h"

#include <QFileInfo>

namespace ks::doc {

QString soundtrackPath(const Settings& settings, const QDir& baseDir)
{
    const QString& file = settings.audioFile;
    if (file.isEmpty() || file.startsWith(QLatin1String(":/")) || QFileInfo(file).isAbsolute())
        return file;
    return baseDir.filePath(file);
}

audio::AnalysisSettings soundtrackAnalysisSettings(const Settings& settings)
{
    audio::AnalysisSettings a;
    a.fps = settings.fps;
    a.offsetFrames = settings.audioOffsetFrames;
    a.frameCount = settings.durationFrames + 1;
    a.lowHz = settings.audioLowHz;
    a.highHz = settings.audioHighHz;
    return a;
}

Soundtrack::Soundtrack(const Settings& settings, const QDir& baseDir) : m_settings(settings), m_baseDir(baseDir) {}

const audio::AudioAnalysis& Soundtrack::analysis(const QString& path)
{
    if (m_analysis)
        return *m_analysis;
    if (m_settings.audioFile.isEmpty())
        throw DocumentError(path, QStringLiteral("follows the soundtrack, but the document has none (settings.audio.file)"));
    try {
        const audio::AudioBuffer sound = audio::decodeAudio(soundtrackPath(m_settings, m_baseDir));
        m_analysis = audio::analyseAudio(sound, soundtrackAnalysisSettings(m_settings));
    } catch (const audio::AudioError& e) {
        throw DocumentError(path, QStringLiteral("follows the soundtrack: ") + QString::fromUtf8(e.what()));
    } catch (const std::invalid_argument& e) {
        throw DocumentError(path, QStringLiteral("follows the soundtrack: ") + QString::fromUtf8(e.what()));
    }
    return *m_analysis;
}

sim::Animation Soundtrack::resolve(const sim::Animation& animation, const QString& path)
{
    if (!animation.audio)
        return animation;
    const sim::AudioDriver& d = *animation.audio;
    const auto signal = audio::audioSignalFromName(d.signal);
    if (!signal)
        throw DocumentError(path + QStringLiteral(".audio"), QStringLiteral("unknown signal '%1'").arg(QString::fromStdString(d.signal)));
    const audio::AudioAnalysis& a = analysis(path);
    return sim::bakeAudioDriver(d, a.signal(*signal), a.fps, 0.0, animation.components);
}

} // namespace ks::doc
