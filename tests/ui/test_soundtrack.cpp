// The soundtrack in the real editor (issue 28): File > Import Audio through the menu and its file
// dialog sets settings.audio in one undo step (checked in the saved file); a damaged file is refused
// with a dialog and changes nothing; a document whose sound file is missing still opens, says so
// once and keeps its soundtrack; the waveform under the ruler is loud inside a 440 Hz burst and
// empty in silence, placed by the offset; the player's clock follows the samples played (frames
// dropped or not), scrubbing plays one short snippet, and mute/volume are the user's QSettings; a
// decode the document no longer wants makes way for the file it wants, and the editor closes
// during a decode.
// Every sound file is written here with libsndfile; no sound device is needed.
#include "audio/audio_decoder.h"
#include "audio_player.h"
#include "document/commands/set_field_command.h"
#include "document/document.h"
#include "file_dialogs.h"
#include "main_window.h"
#include "playback_controller.h"
#include "sound_files.h"
#include "soundtrack.h"
#include "timeline.h"
#include "timeline_waveform.h"

#include <QFile>
#include <QFileDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonArray>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 2,
    "settings": { "fps": 30, "substeps": 1, "durationFrames": 120 },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 50, "size": 0.01 } ]
})";

constexpr int kRate = 48000;

/// One second of silence, one of a 440 Hz sine at half amplitude, one of silence (mono).
std::vector<float> burst()
{
    std::vector<float> s(3 * kRate, 0.0f);
    for (int i = kRate; i < 2 * kRate; ++i)
        s[static_cast<std::size_t>(i)] = static_cast<float>(0.5 * std::sin(2.0 * std::numbers::pi * 440.0 * i / kRate));
    return s;
}

void writeFile(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

/// 4 s of silence with a click (20 ms of decaying noise) every half second from 0.5 s: frames
/// 15, 30, ... 105 at 30 fps.
std::vector<float> clicks()
{
    std::vector<float> s(4 * kRate, 0.0f);
    std::uint32_t state = 12345;
    for (int k = 1; k <= 7; ++k) {
        const int start = k * kRate / 2;
        for (int i = 0; i < kRate / 50; ++i) {
            state = state * 1664525u + 1013904223u;
            const double noise = double(state >> 8) / double(1u << 24) * 2.0 - 1.0;
            s[static_cast<std::size_t>(start + i)] = static_cast<float>(0.9 * std::exp(-i / (0.004 * kRate)) * noise);
        }
    }
    return s;
}

std::shared_ptr<const audio::AudioBuffer> monoBuffer(const std::vector<float>& samples)
{
    auto b = std::make_shared<audio::AudioBuffer>();
    b->sampleRate = kRate;
    b->channels = 1;
    b->samples = samples;
    return b;
}

} // namespace

class TestSoundtrack : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void importThroughTheMenuIsOneUndoStep();
    void aDamagedFileIsRefusedWithADialog();
    void aMissingSoundFileStillOpens();
    void theWaveformIsLoudInTheBurstOnly();
    void theClockFollowsTheSamplesPlayed();
    void thePlayheadFollowsTheSoundInTheEditor();
    void theFeedGivesTheSoundAtTheGain();
    void scrubbingPlaysOneShortSnippet();
    void muteAndVolumeAreTheUsers();
    void markersFromOnsetsAndBeatsAreOneStepEach();
    void aDecodeNobodyWantsMakesWayForTheFileWanted();
    void closingTheEditorDuringADecode();

private:
    /// Triggers File > Import Audio and picks `path` in its file dialog.
    void importThroughMenu(const QString& path);
    QJsonObject savedSettings();
    void waitForSound();

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
};

void TestSoundtrack::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    ks::testing::writeSound(m_tmp.filePath(QStringLiteral("song.wav")), burst(), kRate);
    writeFile(m_tmp.filePath(QStringLiteral("scene.keyswarm")), kScene);
}

void TestSoundtrack::init()
{
    m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    QVERIFY(m_window->openFile(m_tmp.filePath(QStringLiteral("scene.keyswarm"))));
}

void TestSoundtrack::cleanup()
{
    m_window->document()->undoStack()->setClean();
    delete m_window;
    m_window = nullptr;
}

void TestSoundtrack::importThroughMenu(const QString& path)
{
    QAction* import = nullptr;
    for (QAction* menu : m_window->menuBar()->actions())
        if (menu->menu() && menu->text() == QStringLiteral("&File"))
            for (QAction* a : menu->menu()->actions())
                if (a->objectName() == QStringLiteral("actionImportAudio"))
                    import = a;
    QVERIFY(import);
    bool picked = false;
    testing::answerNextFileDialog([&](QFileDialog* dialog) {
        picked = true;
        testing::chooseInFileDialog(dialog, path);
    });
    import->trigger();
    QVERIFY(picked);
}

QJsonObject TestSoundtrack::savedSettings()
{
    const QString path = m_tmp.filePath(QStringLiteral("saved.keyswarm"));
    [&] { QVERIFY(m_window->saveTo(path)); }();
    QFile f(path);
    [&] { QVERIFY(f.open(QIODevice::ReadOnly)); }();
    return QJsonDocument::fromJson(f.readAll()).object()[QStringLiteral("settings")].toObject();
}

void TestSoundtrack::waitForSound()
{
    ui::Soundtrack* sound = m_window->soundtrack();
    QTRY_VERIFY_WITH_TIMEOUT(!sound->isLoading(), 20000);
}

void TestSoundtrack::importThroughTheMenuIsOneUndoStep()
{
    QUndoStack* undo = m_window->document()->undoStack();
    const int before = undo->count();
    importThroughMenu(m_tmp.filePath(QStringLiteral("song.wav")));
    QCOMPARE(undo->count(), before + 1);
    QJsonObject audio = savedSettings()[QStringLiteral("audio")].toObject();
    QCOMPARE(audio[QStringLiteral("file")].toString(), QStringLiteral("song.wav")); // relative to the document
    waitForSound();
    QVERIFY(m_window->soundtrack()->sound());
    QCOMPARE(m_window->soundtrack()->sound()->frames(), std::int64_t{3 * kRate});
    QVERIFY(m_window->soundtrack()->waveform()->summary());

    // Moved and quietened, then imported again: file, offset and gain are set together, one step.
    undo->push(doc::SetField::fromJson(m_window->document(), doc::ItemKind::Settings, 0,
                                       QStringLiteral("audio.offsetFrames"), 12));
    undo->push(doc::SetField::fromJson(m_window->document(), doc::ItemKind::Settings, 0,
                                       QStringLiteral("audio.gain"), 0.25));
    audio = savedSettings()[QStringLiteral("audio")].toObject();
    QCOMPARE(audio[QStringLiteral("offsetFrames")].toInt(), 12);
    QCOMPARE(audio[QStringLiteral("gain")].toDouble(), 0.25);
    importThroughMenu(m_tmp.filePath(QStringLiteral("song.wav")));
    QCOMPARE(undo->count(), before + 4);
    audio = savedSettings()[QStringLiteral("audio")].toObject();
    QCOMPARE(audio[QStringLiteral("file")].toString(), QStringLiteral("song.wav"));
    QCOMPARE(audio[QStringLiteral("offsetFrames")].toInt(0), 0); // the defaults (the writer may omit them)
    QCOMPARE(audio[QStringLiteral("gain")].toDouble(1.0), 1.0);
    undo->undo();
    audio = savedSettings()[QStringLiteral("audio")].toObject();
    QCOMPARE(audio[QStringLiteral("offsetFrames")].toInt(), 12);
    QCOMPARE(audio[QStringLiteral("gain")].toDouble(), 0.25);

    // Undone to before the first import: no soundtrack, nothing drawn or heard.
    while (undo->index() > before)
        undo->undo();
    QVERIFY(savedSettings()[QStringLiteral("audio")].toObject()[QStringLiteral("file")].toString().isEmpty());
    QVERIFY(!m_window->soundtrack()->sound());
    QVERIFY(!m_window->soundtrack()->waveform()->summary());
}

void TestSoundtrack::aDamagedFileIsRefusedWithADialog()
{
    const QString broken = m_tmp.filePath(QStringLiteral("broken.wav"));
    writeFile(broken, QByteArray("RIFF\x10\0\0\0WAVEjunkjunkjunk", 24));
    QUndoStack* undo = m_window->document()->undoStack();
    const int before = undo->count();
    const QJsonObject settingsBefore = savedSettings();
    importThroughMenu(broken);
    auto* box = m_window->findChild<QMessageBox*>(QStringLiteral("audioErrorDialog"));
    QVERIFY(box);
    QTRY_VERIFY(box->isVisible());
    QVERIFY2(box->text().contains(QStringLiteral("broken.wav")), qPrintable(box->text()));
    QVERIFY(box->text().contains(QStringLiteral("not changed")));
    QCOMPARE(undo->count(), before);
    QCOMPARE(savedSettings(), settingsBefore);
    box->accept();
}

void TestSoundtrack::aMissingSoundFileStillOpens()
{
    const QString path = m_tmp.filePath(QStringLiteral("missing.keyswarm"));
    QByteArray json(kScene);
    json.replace(R"("durationFrames": 120 })",
                 R"("durationFrames": 120, "audio": { "file": "gone.wav", "offsetFrames": 12, "gain": 0.5 } })");
    writeFile(path, json);
    QVERIFY(m_window->openFile(path));
    QTRY_VERIFY_WITH_TIMEOUT(m_window->statusBar()->currentMessage().contains(QStringLiteral("gone.wav")), 20000);
    QVERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("keeps it")));
    QVERIFY(!m_window->soundtrack()->sound());
    const QJsonObject audio = savedSettings()[QStringLiteral("audio")].toObject();
    QCOMPARE(audio[QStringLiteral("file")].toString(), QStringLiteral("gone.wav"));
    QCOMPARE(audio[QStringLiteral("offsetFrames")].toInt(), 12);
    QCOMPARE(audio[QStringLiteral("gain")].toDouble(), 0.5);
}

void TestSoundtrack::theWaveformIsLoudInTheBurstOnly()
{
    QVERIFY(m_window->soundtrack()->importFile(m_tmp.filePath(QStringLiteral("song.wav"))));
    waitForSound();
    ui::Timeline* timeline = m_window->timeline();
    timeline->setPixelsPerFrame(4.0);
    const ui::TimelineWaveform* waveform = m_window->soundtrack()->waveform();
    const auto at = [&](int frame) { return waveform->columnAt(*timeline, static_cast<int>(timeline->frameToX(frame))); };
    // At 30 fps the burst is frames 30-59.
    for (int frame : {35, 45, 55}) {
        QVERIFY2(at(frame).peak > 0.45f && at(frame).peak <= 0.51f, qPrintable(QString::number(at(frame).peak)));
        QVERIFY(std::abs(at(frame).rms - 0.5f / std::sqrt(2.0f)) < 0.05f);
    }
    for (int frame : {5, 20, 65, 80})
        QCOMPARE(at(frame).peak, 0.0f);
    // Past the sound's end (frame 90) there is nothing.
    QCOMPARE(at(100).peak, 0.0f);

    // The sound starting at frame 30 moves the burst to frames 60-89.
    m_window->document()->undoStack()->push(doc::SetField::fromJson(
        m_window->document(), doc::ItemKind::Settings, 0, QStringLiteral("audio.offsetFrames"), 30));
    QCOMPARE(at(45).peak, 0.0f);
    QVERIFY(at(75).peak > 0.45f);
    // Zoomed out, a column spans frames: the burst is still there and silence still empty.
    timeline->setPixelsPerFrame(0.5);
    QVERIFY(at(75).peak > 0.45f);
    QCOMPARE(at(10).peak, 0.0f);
    // Painting draws it (the ruler's blue is in the burst's columns, not in silence's).
    timeline->setPixelsPerFrame(4.0);
    const QImage image = timeline->grab().toImage();
    const auto blue = [&](int frame) {
        int n = 0;
        const int x = static_cast<int>(timeline->frameToX(frame));
        for (int y = 0; y < 34; ++y) {
            const QColor c = image.pixelColor(x, y);
            n += c.blue() > c.red() + 40 ? 1 : 0;
        }
        return n;
    };
    QVERIFY2(blue(75) > 10, qPrintable(QString::number(blue(75))));
    QCOMPARE(blue(41), 0);
}

void TestSoundtrack::theClockFollowsTheSamplesPlayed()
{
    ui::AudioPlayer player(nullptr, false);
    player.setSound(monoBuffer(burst()));
    player.setPlacement(30, 0);
    std::int64_t played = 0;
    player.setPlayedSamplesSource([&] { return played; });
    const qint64 start = player.clockMs();
    player.setPlaying(true, 10);
    QVERIFY(std::abs(player.clockMs() - start) <= 1); // continuous when the sound starts
    const qint64 atPlay = player.clockMs();
    // Half a second heard: the clock says half a second, whatever the wall clock did.
    played = kRate / 2;
    QCOMPARE(player.clockMs() - atPlay, qint64{500});
    // The output stalls (or the editor drops frames): no sample played, the clock waits.
    QTest::qWait(30);
    QCOMPARE(player.clockMs() - atPlay, qint64{500});
    played = kRate * 3 / 2;
    QCOMPARE(player.clockMs() - atPlay, qint64{1500});
    // The frame PlaybackController shows from it (start + elapsed x fps) is the frame heard.
    const ui::SoundPlacement place{kRate, 30, 0};
    QCOMPARE(10 + (player.clockMs() - atPlay) * 30 / 1000, static_cast<qint64>(place.frameAt(place.sampleAt(10) + played)));
    // Stopping keeps the clock where the sound was.
    player.setPlaying(false, 55);
    QVERIFY(std::abs(player.clockMs() - (atPlay + 1500)) <= 1);
}

void TestSoundtrack::thePlayheadFollowsTheSoundInTheEditor()
{
    QVERIFY(m_window->soundtrack()->importFile(m_tmp.filePath(QStringLiteral("song.wav"))));
    waitForSound();
    ui::PlaybackController* playback = m_window->playback();
    playback->seek(0);
    QTRY_VERIFY_WITH_TIMEOUT(playback->shownFrame() && playback->shownFrame()->frame == 0, 20000);
    // The samples the output has played, as a device would report them.
    std::int64_t played = 0;
    m_window->soundtrack()->player()->setPlayedSamplesSource([&] { return played; });
    playback->play();
    QVERIFY(playback->isPlaying());
    // The sound starts once the frame played from is on screen, and the clock follows it.
    QTRY_VERIFY_WITH_TIMEOUT(m_window->soundtrack()->player()->clockFollowsSound(), 20000);
    QVERIFY(m_window->soundtrack()->player()->playing());
    QCOMPARE(playback->currentFrame(), 0);
    ui::AudioPlayer* player = m_window->soundtrack()->player();
    // The output plays a frame's samples at a time: the playhead follows.
    for (int guard = 0; playback->currentFrame() < 15; ++guard) {
        QVERIFY(guard < 5000);
        played += kRate / 30;
        QTest::qWait(2);
    }
    // The sound stalls: the playhead is where the sound is and waits with it, however long the
    // wall clock runs.
    QTRY_VERIFY(std::abs(playback->currentFrame() - player->heardFrame()) <= 1.0);
    const int at = playback->currentFrame();
    QTest::qWait(300);
    QCOMPARE(playback->currentFrame(), at);
    // A second heard at once (the editor dropped frames): the playhead jumps to the sound.
    played += kRate;
    QTRY_VERIFY_WITH_TIMEOUT(playback->currentFrame() >= at + 29, 20000);
    QVERIFY(std::abs(playback->currentFrame() - player->heardFrame()) <= 1.0);
    playback->pause();
    QVERIFY(!m_window->soundtrack()->player()->playing());
    m_window->soundtrack()->player()->setPlayedSamplesSource({});
}

void TestSoundtrack::theFeedGivesTheSoundAtTheGain()
{
    const std::vector<float> samples = burst();
    ui::AudioPlayer player(nullptr, false);
    player.setSound(monoBuffer(samples));
    player.setPlacement(30, 15); // the sound starts at frame 15
    player.setDocumentGain(0.5);
    player.setVolume(50);
    player.setMuted(false);
    QCOMPARE(player.effectiveGain(), 0.25f);
    player.setPlaying(true, 45); // one second into the sound: the burst
    ui::AudioFeed* feed = player.feed();
    QCOMPARE(feed->position(), std::int64_t{kRate});
    std::vector<float> got(4800);
    QCOMPARE(feed->read(reinterpret_cast<char*>(got.data()), 4800 * 4), qint64{4800 * 4});
    for (int i = 0; i < 4800; ++i)
        QVERIFY(std::abs(got[i] - 0.25f * samples[static_cast<std::size_t>(kRate + i)]) < 1e-6f);
    QCOMPARE(feed->framesRead(), std::int64_t{4800});
    // Before the sound starts: silence, and the clock keeps running.
    player.setFrame(0);
    QCOMPARE(feed->position(), std::int64_t{-kRate / 2});
    QCOMPARE(feed->read(reinterpret_cast<char*>(got.data()), 4800 * 4), qint64{4800 * 4});
    QCOMPARE(*std::max_element(got.begin(), got.end()), 0.0f);
    player.setMuted(true);
    QCOMPARE(feed->gain(), 0.0f);
    player.setPlaying(false, 0);
}

void TestSoundtrack::scrubbingPlaysOneShortSnippet()
{
    // One frame, kept within 60-100 ms.
    QCOMPARE((ui::SoundPlacement{48000, 30, 0}.scrubSnippetSamples()), std::int64_t{2880}); // 33 ms -> 60
    QCOMPARE((ui::SoundPlacement{48000, 12, 0}.scrubSnippetSamples()), std::int64_t{4000}); // 83 ms
    QCOMPARE((ui::SoundPlacement{44100, 5, 0}.scrubSnippetSamples()), std::int64_t{4410});  // 200 ms -> 100
    ui::AudioPlayer player(nullptr, false);
    player.setSound(monoBuffer(burst()));
    player.setPlacement(30, 0);
    player.setFrame(40); // paused: the playhead moved
    ui::AudioFeed* feed = player.feed();
    QCOMPARE(feed->position(), std::int64_t{40 * kRate / 30});
    QCOMPARE(feed->bytesAvailable(), qint64{2880 * 4});
    std::vector<float> got(10000);
    QCOMPARE(feed->read(reinterpret_cast<char*>(got.data()), 10000 * 4), qint64{2880 * 4});
    QCOMPARE(feed->read(reinterpret_cast<char*>(got.data()), 10000 * 4), qint64{0});
    // The next position gives the next snippet.
    player.setFrame(41);
    QCOMPARE(feed->position(), std::int64_t{41 * kRate / 30});
    QCOMPARE(feed->framesRead(), std::int64_t{0});
}

void TestSoundtrack::muteAndVolumeAreTheUsers()
{
    {
        ui::AudioPlayer player(nullptr, false);
        QWidget bar;
        player.controls(&bar);
        // No sound output here: the controls say so and do nothing.
        QVERIFY(!player.hasOutput());
        QVERIFY(!player.muteButton()->isEnabled());
        QVERIFY(!player.volumeSlider()->isEnabled());
        QVERIFY(player.volumeSlider()->toolTip().contains(QStringLiteral("No sound output")));
        player.setVolume(40);
        player.setMuted(true);
        QCOMPARE(player.volumeSlider()->value(), 40);
        QVERIFY(player.muteButton()->isChecked());
    }
    QCOMPARE(QSettings().value(QStringLiteral("sound/monitorVolume")).toInt(), 40);
    QCOMPARE(QSettings().value(QStringLiteral("sound/muted")).toBool(), true);
    ui::AudioPlayer again(nullptr, false);
    QCOMPARE(again.volume(), 40);
    QVERIFY(again.muted());
    QCOMPARE(again.effectiveGain(), 0.0f);
    // The document does not hold them.
    QVERIFY(!savedSettings()[QStringLiteral("audio")].toObject().contains(QStringLiteral("volume")));
    // The editor's own controls are in the playback toolbar.
    QVERIFY(m_window->findChild<QSlider*>(QStringLiteral("soundVolume")));
    again.setMuted(false);
    again.setVolume(100);
}

void TestSoundtrack::markersFromOnsetsAndBeatsAreOneStepEach()
{
    ks::testing::writeSound(m_tmp.filePath(QStringLiteral("clicks.wav")), clicks(), kRate);
    const QString path = m_tmp.filePath(QStringLiteral("clicks.keyswarm"));
    QByteArray json(kScene);
    json.replace(R"("durationFrames": 120 })",
                 R"("durationFrames": 120, "audio": { "file": "clicks.wav" },
                    "markers": [ { "frame": 7, "name": "M1" }, { "frame": 30, "name": "keep" } ] })");
    writeFile(path, json);
    QVERIFY(m_window->openFile(path));
    waitForSound();
    QVERIFY(m_window->soundtrack()->sound());
    QMenu* soundMenu = nullptr;
    for (QAction* menu : m_window->menuBar()->actions())
        if (menu->menu() && menu->text() == QStringLiteral("&Sound"))
            soundMenu = menu->menu();
    QVERIFY(soundMenu);
    const auto entry = [&](const char* name) -> QAction* {
        for (QAction* a : soundMenu->actions())
            if (a->objectName() == QLatin1String(name))
                return a;
        return nullptr;
    };
    QVERIFY(entry("actionImportAudio"));
    QAction* onsets = entry("actionMarkersFromOnsets");
    QAction* beats = entry("actionMarkersFromBeats");
    QVERIFY(onsets && beats);
    QVERIFY(onsets->isEnabled());

    QUndoStack* undo = m_window->document()->undoStack();
    const int before = undo->count();
    onsets->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!m_window->soundtrack()->isAnalysing(), 30000);
    QVERIFY2(undo->count() == before + 1, qPrintable(m_window->statusBar()->currentMessage()));
    QCOMPARE(undo->text(before), QStringLiteral("Markers from Onsets"));
    const auto markers = [&] {
        QMap<int, QString> m;
        for (const QJsonValue v : savedSettings()[QStringLiteral("markers")].toArray())
            m.insert(v.toObject()[QStringLiteral("frame")].toInt(), v.toObject()[QStringLiteral("name")].toString());
        return m;
    };
    QMap<int, QString> saved = markers();
    QCOMPARE(saved.value(7), QStringLiteral("M1")); // kept
    QCOMPARE(saved.value(30), QStringLiteral("keep"));
    QString found;
    for (auto it = saved.begin(); it != saved.end(); ++it)
        found += QStringLiteral("%1:%2 ").arg(it.key()).arg(it.value());
    for (int click = 15; click <= 105; click += 15) {
        const bool near = saved.contains(click) || saved.contains(click - 1) || saved.contains(click + 1);
        QVERIFY2(near, qPrintable(QStringLiteral("no marker near the click at frame %1: %2").arg(click).arg(found)));
    }
    QVERIFY2(saved.size() <= 2 + 7 + 2, qPrintable(found)); // nothing in the silences
    // The timeline shows them: keys and edges snap to them.
    QCOMPARE(m_window->timeline()->markers().size(), saved.size());

    undo->undo();
    QCOMPARE(markers().size(), 2);
    undo->redo();

    const int afterOnsets = undo->count();
    beats->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!m_window->soundtrack()->isAnalysing(), 30000);
    const QMap<int, QString> withBeats = markers();
    for (auto it = saved.begin(); it != saved.end(); ++it)
        QCOMPARE(withBeats.value(it.key()), it.value()); // every earlier marker kept as it was
    if (withBeats.size() > saved.size()) {
        QCOMPARE(undo->count(), afterOnsets + 1);
        QCOMPARE(undo->text(afterOnsets), QStringLiteral("Markers from Beats"));
    } else {
        QCOMPARE(undo->count(), afterOnsets); // every beat already has a marker: nothing to do
    }
}

/// Two minutes of a quiet 440 Hz tone: a decode that takes a while (`long.wav`).
QString longSong(const QTemporaryDir& tmp)
{
    const QString path = tmp.filePath(QStringLiteral("long.wav"));
    if (!QFile::exists(path)) {
        std::vector<float> s(std::size_t(120) * kRate);
        for (std::size_t i = 0; i < s.size(); ++i)
            s[i] = static_cast<float>(0.1 * std::sin(2.0 * std::numbers::pi * 440.0 * double(i) / kRate));
        ks::testing::writeSound(path, s, kRate);
    }
    return path;
}

void TestSoundtrack::aDecodeNobodyWantsMakesWayForTheFileWanted()
{
    // The soundtrack changes while the long song decodes: that decode is cancelled (it stops at its
    // next block) and the file now wanted is decoded; a cancelled decode is no problem to report.
    importThroughMenu(longSong(m_tmp));
    QVERIFY(m_window->soundtrack()->isLoading());
    importThroughMenu(m_tmp.filePath(QStringLiteral("song.wav")));
    waitForSound();
    QCOMPARE(m_window->soundtrack()->loadedFile(), m_tmp.filePath(QStringLiteral("song.wav")));
    QCOMPARE(m_window->soundtrack()->sound()->frames(), std::int64_t{3 * kRate});
    QVERIFY(m_window->soundtrack()->problem().isEmpty());
    // Away and back while it decodes: the same file is decoded again, whole.
    QUndoStack* undo = m_window->document()->undoStack();
    undo->undo(); // the long song
    QVERIFY(m_window->soundtrack()->isLoading());
    undo->redo(); // song.wav: the long decode is cancelled
    undo->undo(); // the long song again, while the cancelled decode may still be stopping
    waitForSound();
    QCOMPARE(m_window->soundtrack()->loadedFile(), longSong(m_tmp));
    QVERIFY2(m_window->soundtrack()->problem().isEmpty(), qPrintable(m_window->soundtrack()->problem()));
    QCOMPARE(m_window->soundtrack()->sound()->frames(), std::int64_t{120} * kRate);
}

void TestSoundtrack::closingTheEditorDuringADecode()
{
    // Closed while the long song decodes: the window goes (the decode stops at its next block,
    // audio::kDecodeBlockFrames; how long that takes is not asserted) and a new one opens fine.
    importThroughMenu(longSong(m_tmp));
    QVERIFY(m_window->soundtrack()->isLoading());
    m_window->document()->undoStack()->setClean();
    delete m_window;
    m_window = nullptr;
    init();
    QVERIFY(!m_window->soundtrack()->isLoading());
}

QTEST_MAIN(TestSoundtrack)
#include "test_soundtrack.moc"
