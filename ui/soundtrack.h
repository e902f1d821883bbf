#pragma once

#include "audio/audio_analysis.h"
#include "audio/audio_buffer.h"
#include "timeline_waveform.h"

#include <QObject>
#include <QPointer>
#include <QString>

#include <memory>

class QAction;
class QMessageBox;
class QStatusBar;
class QThread;
class QWidget;

namespace ks::doc {
class Document;
}

namespace ks::ui {

class AudioPlayer;
class PlaybackController;
class Timeline;

/// The document's soundtrack in the editor (issue 28): File > Import Audio (probe the file, refuse
/// a damaged one with a dialog, else one undo step, doc::SetSoundtrack), the sound decoded and
/// summarised on a worker thread whenever settings.audio.file changes (the GUI never waits for a
/// long song; a decode nobody wants any more — the file changed again, the editor closes — stops at
/// its next block, audio::kDecodeBlockFrames, so closing never waits for a whole song), the
/// waveform under the timeline ruler, and the AudioPlayer that plays it with the
/// editor's playback (whose clock it becomes) and while scrubbing. A sound file that is missing or
/// cannot be decoded is said once in the status bar; the document keeps its soundtrack, so the file
/// can be put back.
class Soundtrack : public QObject
{
    Q_OBJECT
public:
    Soundtrack(doc::Document* document, Timeline* timeline, PlaybackController* playback, QStatusBar* status,
               QWidget* dialogParent, bool useAudioDevice = true);
    ~Soundtrack() override;

    /// Import Audio's work for `path`: refused with a dialog (objectName "audioErrorDialog", window-
    /// modal, non-blocking) when it is not a sound libsndfile decodes; else the soundtrack, offset 0
    /// and gain 1, in one undo step. Returns whether it was set.
    bool importFile(const QString& path);

    /// The decoded sound of the document's soundtrack (nullptr: none, still decoding, or unusable).
    std::shared_ptr<const audio::AudioBuffer> sound() const { return m_sound; }
    /// The file the decoded sound() came from.
    QString loadedFile() const { return m_loadedFile; }
    /// Why the soundtrack is not heard, "" when it is fine.
    QString problem() const { return m_problem; }
    /// Whether a decode is running (tests wait on it).
    bool isLoading() const { return m_worker != nullptr; }
    /// Timeline > Markers from Onsets / Beats (objectNames actionMarkersFromOnsets / ...Beats).
    QAction* markersFromOnsetsAction() const { return m_fromOnsets; }
    QAction* markersFromBeatsAction() const { return m_fromBeats; }
    /// Whether an analysis for markers is running (tests wait on it).
    bool isAnalysing() const { return m_analysis != nullptr; }
    TimelineWaveform* waveform() const { return m_waveform; }
    AudioPlayer* player() const { return m_player; }

public slots:
    /// File > Import Audio: a file dialog, then importFile().
    void chooseAndImport();
    /// Follows the document: a changed soundtrack is decoded again; offset and gain are applied.
    void sync();
    /// A marker at each onset / beat of the soundtrack inside the shot (aubio, on a worker thread),
    /// added in one undo step; markers already there are kept, a frame that has one is skipped.
    void markersFrom(ks::audio::AudioSignal which);

signals:
    /// A decode finished (a sound or a problem).
    void loaded();

private:
    void startLoading(const QString& file);
    void onLoaded();
    void showProblem(const QString& message);
    void onAnalysed(ks::audio::AudioSignal which);
    void updateActions();

    doc::Document* m_document;
    Timeline* m_timeline;
    QPointer<PlaybackController> m_playback;
    QStatusBar* m_status;
    QWidget* m_dialogParent;
    TimelineWaveform* m_waveform;
    AudioPlayer* m_player;
    QThread* m_worker = nullptr;
    bool m_startOnShown = false; // playing, the sound waits for the first frame to be on screen
    QString m_wanted;     // the file the document names
    QString m_loadingFile; // the file the worker decodes
    QString m_loadedFile;
    QString m_problem;
    std::shared_ptr<const audio::AudioBuffer> m_sound;
    struct Result;
    std::shared_ptr<Result> m_result; // the worker's, read once it finished
    QPointer<QMessageBox> m_errorBox;
    QAction* m_fromOnsets = nullptr;
    QAction* m_fromBeats = nullptr;
    QThread* m_analysis = nullptr;
    struct Analysed;
    std::shared_ptr<Analysed> m_analysed;
};

} // namespace ks::ui
