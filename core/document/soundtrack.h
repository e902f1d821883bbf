#pragma once

// The document's soundtrack as the scene builder uses it (issue 28): decoded and analysed once per
// build, on the scene's frames (settings.fps, audio.offsetFrames, audio.lowHz/highHz), and the
// audio drivers of animated fields (sim::AudioDriver) baked to keys from it.

#include "audio/audio_analysis.h"
#include "sim/animation.h"

#include <QDir>
#include <QString>

#include <optional>

namespace ks::doc {

struct Settings;

/// settings.audio.file resolved against `baseDir` (absolute names and ":/" resources as they are).
QString soundtrackPath(const Settings& settings, const QDir& baseDir);

/// The analysis settings of the document's soundtrack: frames 0..durationFrames of the shot.
audio::AnalysisSettings soundtrackAnalysisSettings(const Settings& settings);

class Soundtrack
{
public:
    Soundtrack(const Settings& settings, const QDir& baseDir);

    /// The analysis, decoded and analysed at the first call. DocumentError at `path` (the driven
    /// field's JSON path) when the document has no soundtrack or its file is missing or damaged.
    const audio::AudioAnalysis& analysis(const QString& path);

    /// `animation` itself when it is not driven; otherwise its driver baked to keys (frames), the
    /// same values at every frame as the live driver (sim::bakeAudioDriver with tolerance 0).
    sim::Animation resolve(const sim::Animation& animation, const QString& path);

private:
    const Settings& m_settings;
    QDir m_baseDir;
    std::optional<audio::AudioAnalysis> m_analysis;
};

} // namespace ks::doc
