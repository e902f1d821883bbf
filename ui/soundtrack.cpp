#include "soundtrack.h"

#include "audio/audio_decoder.h"
#include "audio/audio_error.h"
#include "audio_player.h"
#include "document/commands/set_soundtrack_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "playback_controller.h"
#include "timeline.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <QThread>
#include <QUndoStack>

namespace ks::ui {

struct Soundtrack::Result
{
    std::shared_ptr<const audio::AudioBuffer> sound;
    std::shared_ptr<const WaveformSummary> summary;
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
    connect(m_playback, &PlaybackController::playingChanged, m_player,
            [this](bool playing) { m_player->setPlaying(playing, m_playback->currentFrame()); });
    connect(m_playback, &PlaybackController::currentFrameChanged, m_player, &AudioPlayer::setFrame);
    sync();
}

Soundtrack::~Soundtrack()
{
    if (m_playback)
        m_playback->setClock({}); // the player goes with this
    if (m_worker) {
        m_worker->wait(); // a decode cannot be interrupted; it ends on its own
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
    if (m_wanted.isEmpty()) {
        m_sound.reset();
        m_loadedFile.clear();
        m_waveform->setSummary(nullptr);
        m_player->setSound(nullptr);
        return;
    }
    if (!m_worker)
        startLoading(m_wanted);
    // else: onLoaded() starts again for the file now wanted
}

void Soundtrack::startLoading(const QString& file)
{
    m_loadingFile = file;
    auto result = std::make_shared<Result>();
    m_result = result;
    m_worker = QThread::create([file, result] {
        try {
            auto sound = std::make_shared<const audio::AudioBuffer>(audio::decodeAudio(file));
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
    if (m_loadingFile != m_wanted) { // the document moved on while it decoded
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
    emit loaded();
}

void Soundtrack::showProblem(const QString& message)
{
    m_problem = tr("Soundtrack not heard: %1 (the document keeps it: put the file back or import another)")
                    .arg(message);
    m_status->showMessage(m_problem, 15000);
}

} // namespace ks::ui
