#include "soundtrack.h"

#include "audio/audio_decoder.h"
#include "audio/audio_error.h"
#include "audio_player.h"
#include "document/commands/marker_commands.h"
#include "document/commands/set_soundtrack_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/soundtrack.h"
#include "playback_controller.h"
#include "timeline.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <QThread>
#include <QUndoStack>

#include <algorithm>
#include <atomic>

namespace ks::ui {

struct Soundtrack::Result
{
    std::shared_ptr<const audio::AudioBuffer> sound;
    std::shared_ptr<const WaveformSummary> summary;
    QString error;
    std::atomic<bool> cancel{false}; ///< set when nobody wants the result any more
};

struct Soundtrack::Analysed
{
    std::vector<std::int64_t> frames;
    QString error;
};

Soundtrack::Soundtrack(doc::Document* document, Timeline* timeline, PlaybackController* playback,
                       QStatusBar* status, QWidget* dialogParent, bool useAudioDevice)
    : QObject(dialogParent), m_document(document), m_timeline(timeline), m_playback(playback), m_status(status),
      m_dialogParent(dialogParent), m_waveform(new TimelineWaveform(this)),
      m_player(new AudioPlayer(this, useAudioDevice))
{
    m_timeline->setWaveform(m_waveform);
    connect(m_document, &doc::Document::changed, this, &Soundtrack::sync);
    // While sound plays, the playhead follows the samples heard (AudioPlayer::clockMs).
    m_playback->setClock([player = m_player] { return player->clockMs(); });
    // The sound starts with the beat: PlaybackController starts its clock once the frame it plays
    // from is on screen (a far frame may take a while), and so does the sound.
    connect(m_playback, &PlaybackController::playingChanged, m_player, [this](bool playing) {
        const SpriteFramePtr shown = m_playback->shownFrame();
        m_startOnShown = playing && !(shown && shown->frame == m_playback->currentFrame());
        if (!m_startOnShown)
            m_player->setPlaying(playing, m_playback->currentFrame());
    });
    connect(m_playback, &PlaybackController::frameShown, m_player, [this](const SpriteFramePtr& frame) {
        if (m_startOnShown && m_playback->isPlaying() && frame && frame->frame == m_playback->currentFrame()) {
            m_startOnShown = false;
            m_player->setPlaying(true, frame->frame);
        }
    });
    connect(m_playback, &PlaybackController::clockRestarted, m_player, [this](int frame) {
        if (!m_startOnShown && m_player->playing())
            m_player->setPlaying(true, frame);
    });
    connect(m_playback, &PlaybackController::currentFrameChanged, m_player, [this](int frame) {
        if (!m_startOnShown) // not a scrub: playback is about to start
            m_player->setFrame(frame);
    });

    m_fromOnsets = new QAction(tr("Markers from &Onsets"), this);
    m_fromOnsets->setObjectName(QStringLiteral("actionMarkersFromOnsets"));
    connect(m_fromOnsets, &QAction::triggered, this, [this] { markersFrom(audio::AudioSignal::Onsets); });
    m_fromBeats = new QAction(tr("Markers from &Beats"), this);
    m_fromBeats->setObjectName(QStringLiteral("actionMarkersFromBeats"));
    connect(m_fromBeats, &QAction::triggered, this, [this] { markersFrom(audio::AudioSignal::Beats); });
    sync();
    updateActions();
}

Soundtrack::~Soundtrack()
{
    if (m_analysis) {
        m_analysis->wait();
        delete m_analysis;
    }
    if (m_playback)
        m_playback->setClock({}); // the player goes with this
    if (m_worker) {
        // Closing does not wait for the whole song: the decode stops at its next block.
        m_result->cancel = true;
        m_worker->wait();
        delete m_worker;
    }
}

void Soundtrack::chooseAndImport()
{
    const QString path = QFileDialog::getOpenFileName(
        m_dialogParent, tr("Import Audio"), QString(),
        tr("Sound (*.wav *.flac *.ogg *.oga *.opus *.mp3 *.aif *.aiff);;All files (*)"));
    if (!path.isEmpty())
        importFile(path);
}

bool Soundtrack::importFile(const QString& path)
{
    const QString file = QFileInfo(path).absoluteFilePath();
    try {
        const audio::AudioInfo info = audio::probeAudio(file);
        doc::SetSoundtrack::Track track;
        track.file = file;
        m_document->undoStack()->push(new doc::SetSoundtrack(m_document, track));
        m_status->showMessage(tr("Soundtrack %1: %2 s, %3 Hz, %4 channel(s)")
                                  .arg(QFileInfo(file).fileName())
                                  .arg(info.seconds(), 0, 'f', 1)
                                  .arg(info.sampleRate)
                                  .arg(info.channels),
                              6000);
        return true;
    } catch (const std::exception& e) { // AudioError, DocumentError
        if (m_errorBox)
            m_errorBox->deleteLater();
        m_errorBox = new QMessageBox(QMessageBox::Critical, tr("Cannot import %1").arg(QFileInfo(file).fileName()),
                                     tr("%1\n\nThe document was not changed.").arg(QString::fromStdString(e.what())),
                                     QMessageBox::Ok, m_dialogParent);
        m_errorBox->setObjectName(QStringLiteral("audioErrorDialog"));
        m_errorBox->setAttribute(Qt::WA_DeleteOnClose);
        m_errorBox->open();
        return false;
    }
}

void Soundtrack::sync()
{
    const doc::Settings& s = m_document->scene().settings;
    m_waveform->setPlacement(s.fps, s.audioOffsetFrames);
    m_player->setPlacement(s.fps, s.audioOffsetFrames);
    m_player->setDocumentGain(s.audioGain);
    if (s.audioFile == m_wanted)
        return;
    m_wanted = s.audioFile;
    m_problem.clear();
    if (m_worker)
        m_result->cancel = true; // a decode nobody wants stops at its next block
    if (m_wanted.isEmpty()) {
        m_sound.reset();
        m_loadedFile.clear();
        m_waveform->setSummary(nullptr);
        m_player->setSound(nullptr);
        return;
    }
    if (!m_worker)
        startLoading(m_wanted);
    // else: onLoaded() starts again for the file now wanted (the same one too: it was cancelled)
}

void Soundtrack::startLoading(const QString& file)
{
    m_loadingFile = file;
    auto result = std::make_shared<Result>();
    m_result = result;
    m_worker = QThread::create([file, result] {
        try {
            auto sound = std::make_shared<const audio::AudioBuffer>(audio::decodeAudio(file, {}, &result->cancel));
            result->summary = std::make_shared<const WaveformSummary>(WaveformSummary::of(*sound));
            result->sound = std::move(sound);
        } catch (const std::exception& e) { // AudioError; bad_alloc for a sound too large
            result->error = QString::fromStdString(e.what());
        }
    });
    connect(m_worker, &QThread::finished, this, &Soundtrack::onLoaded);
    m_worker->start(QThread::LowPriority);
}

void Soundtrack::onLoaded()
{
    m_worker->deleteLater();
    m_worker = nullptr;
    const std::shared_ptr<Result> result = std::move(m_result);
    if (result->cancel || m_loadingFile != m_wanted) { // the document moved on while it decoded
        if (!m_wanted.isEmpty())
            startLoading(m_wanted);
        return;
    }
    if (!result->error.isEmpty()) {
        m_sound.reset();
        m_loadedFile.clear();
        m_waveform->setSummary(nullptr);
        m_player->setSound(nullptr);
        showProblem(result->error);
    } else {
        m_sound = result->sound;
        m_loadedFile = m_loadingFile;
        m_waveform->setSummary(result->summary);
        m_player->setSound(m_sound);
    }
    updateActions();
    emit loaded();
}

void Soundtrack::updateActions()
{
    const bool can = m_sound != nullptr && m_analysis == nullptr;
    for (QAction* a : {m_fromOnsets, m_fromBeats}) {
        a->setEnabled(can);
        a->setToolTip(can ? QString()
                          : m_analysis ? tr("The soundtrack is being analysed")
                                       : tr("Import a soundtrack first (File > Import Audio)"));
    }
}

void Soundtrack::markersFrom(audio::AudioSignal which)
{
    if (!m_sound || m_analysis)
        return;
    // The analysis the scene builder's drivers see, so a marker sits on the frame a driver pulses.
    const audio::AnalysisSettings settings = doc::soundtrackAnalysisSettings(m_document->scene().settings);
    auto result = std::make_shared<Analysed>();
    m_analysed = result;
    m_analysis = QThread::create([sound = m_sound, settings, which, result] {
        try {
            const audio::AudioAnalysis a = audio::analyseAudio(*sound, settings);
            result->frames = which == audio::AudioSignal::Beats ? a.beatFrames : a.onsetFrames;
        } catch (const std::exception& e) {
            result->error = QString::fromStdString(e.what());
        }
    });
    connect(m_analysis, &QThread::finished, this, [this, which] { onAnalysed(which); });
    m_status->showMessage(tr("Analysing the soundtrack..."));
    m_analysis->start(QThread::LowPriority);
    updateActions();
}

void Soundtrack::onAnalysed(audio::AudioSignal which)
{
    m_analysis->deleteLater();
    m_analysis = nullptr;
    const std::shared_ptr<Analysed> result = std::move(m_analysed);
    updateActions();
    const bool beats = which == audio::AudioSignal::Beats;
    if (!result->error.isEmpty()) {
        m_status->showMessage(tr("Cannot analyse the soundtrack: %1").arg(result->error), 10000);
        return;
    }
    // The markers there are, with one more at each frame that has none: one edit of settings.markers.
    const std::vector<doc::Marker> existing = m_document->scene().settings.markers;
    std::vector<doc::Marker> markers = existing;
    int added = 0;
    int number = 0;
    for (const std::int64_t frame : result->frames) {
        if (frame < 0 || frame >= m_document->scene().settings.durationFrames)
            continue;
        if (std::any_of(markers.begin(), markers.end(), [&](const doc::Marker& m) { return m.frame == frame; }))
            continue;
        ++added;
        QString name;
        do // a name no marker has (an earlier run's are kept)
            name = (beats ? tr("beat %1") : tr("onset %1")).arg(++number);
        while (std::any_of(markers.begin(), markers.end(), [&](const doc::Marker& m) { return m.name == name; }));
        markers.push_back({frame, name});
    }
    if (added == 0) {
        m_status->showMessage(beats ? tr("No beat found in the soundtrack inside the shot.")
                                    : tr("No onset found in the soundtrack inside the shot."),
                              8000);
        return;
    }
    // One undo step: each marker is added as M adds one (checked the same way), under one macro.
    QUndoStack* undo = m_document->undoStack();
    undo->beginMacro(beats ? tr("Markers from Beats") : tr("Markers from Onsets"));
    try {
        for (std::size_t i = existing.size(); i < markers.size(); ++i)
            if (QUndoCommand* command = doc::ChangeMarkers::add(m_document, markers[i].frame, markers[i].name))
                undo->push(command);
        undo->endMacro();
        m_status->showMessage((beats ? tr("%1 markers on the soundtrack's beats") : tr("%1 markers on its onsets")).arg(added),
                              8000);
    } catch (const std::exception& e) { // DocumentError: a name or frame the markers refuse
        undo->endMacro();
        undo->undo(); // the markers added before it
        m_status->showMessage(QString::fromStdString(e.what()), 10000);
    }
}

void Soundtrack::showProblem(const QString& message)
{
    m_problem = tr("Soundtrack not heard: %1 (the document keeps it: put the file back or import another)")
                    .arg(message);
    m_status->showMessage(m_problem, 15000);
}

} // namespace ks::ui
