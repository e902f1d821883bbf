#pragma once

#include "audio/audio_buffer.h"

#include <QElapsedTimer>
#include <QIODevice>
#include <QObject>
#include <QPointer>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

class QAudioSink;
#include <QSlider>
#include <QToolButton>
class QWidget;

namespace ks::ui {

/// Where the soundtrack lies on the shot: its first sample plays at frame `offsetFrames`.
struct SoundPlacement
{
    int sampleRate = 48000;
    int fps = 30;
    std::int64_t offsetFrames = 0;

    /// The sound's sample (frame of samples) heard at shot frame `frame` (negative: before it starts).
    std::int64_t sampleAt(double frame) const;
    /// The shot frame (fractional) at which sample `sample` is heard.
    double frameAt(std::int64_t sample) const;
    /// How long scrubbing plays at each new playhead position, in samples: one frame of the shot,
    /// kept within 60-100 ms so that it is heard at any fps and never drones.
    std::int64_t scrubSnippetSamples() const;
};

/// The sound's samples as a sequential QIODevice a QAudioSink pulls from, in 32-bit float frames
/// of the sound's own channels (1 or 2; more are mixed down to stereo), each scaled by `gain`
/// (settings.audio.gain x the monitor volume; 0 when muted). Before the sound's first sample and
/// after its last it gives silence, so the clock keeps running over a whole shot; a snippet
/// (scrubbing) ends after its length. Counts the frames it gave: the player's clock.
class AudioFeed : public QIODevice
{
    Q_OBJECT
public:
    explicit AudioFeed(QObject* parent = nullptr);

    void setSound(std::shared_ptr<const audio::AudioBuffer> sound);
    int outputChannels() const;
    /// Read from sample `from` (may be negative) on; `length` > 0: only that many, then the end.
    void cue(std::int64_t from, std::int64_t length = 0);
    void setGain(float gain) { m_gain.store(gain); }
    float gain() const { return m_gain.load(); }
    /// Sample frames given since the last cue().
    std::int64_t framesRead() const { return m_read.load(); }
    /// The sample the next read starts at.
    std::int64_t position() const { return m_position.load(); }

    bool isSequential() const override { return true; }
    qint64 bytesAvailable() const override;

protected:
    qint64 readData(char* data, qint64 maxSize) override;
    qint64 writeData(const char*, qint64) override { return -1; }

private:
    std::shared_ptr<const audio::AudioBuffer> m_sound;
    std::atomic<std::int64_t> m_position{0};
    std::atomic<std::int64_t> m_end{-1}; // -1: no end
    std::atomic<std::int64_t> m_read{0};
    std::atomic<float> m_gain{1.0f};
};

/// The clock playback follows while sound plays: milliseconds that advance with the samples the
/// output has played, not with the wall clock, so the playhead stays with what is heard when the
/// device starts late, stalls, or the editor drops frames. Without sound it is the wall clock.
/// Continuous across start, stop and re-cueing (PlaybackController measures differences).
class AudioClock
{
public:
    /// The clock at wall time `wallMs`, with `playedSamples` played since the last anchor().
    qint64 nowMs(qint64 wallMs, std::int64_t playedSamples) const;
    /// From here on the clock reads `clockMs` at wall time `wallMs` and then follows the wall
    /// (`sound` false) or the samples played from 0 at `sampleRate` (`sound` true).
    void anchor(qint64 clockMs, qint64 wallMs, bool sound, int sampleRate);
    bool followsSound() const { return m_sound; }

private:
    bool m_sound = false;
    qint64 m_offsetMs = 0; // no sound: clock = wall + offset
    qint64 m_baseMs = 0;   // sound: clock = base + samples played
    int m_rate = 48000;
};

/// The soundtrack heard in the editor through Qt Multimedia: plays from the playhead while the
/// editor plays (PlaybackController follows clockMs()), a short snippet at each new playhead
/// position while scrubbing, at the document's gain x the monitor volume. Mute and volume are the
/// user's (QSettings "sound/muted", "sound/monitorVolume"), not the document's. With no audio
/// output (a machine without sound, the tests' offscreen platform) it stays silent: its controls
/// are disabled with a tooltip saying why, and the clock is the wall clock.
class AudioPlayer : public QObject
{
    Q_OBJECT
public:
    /// `useDevice` false: never opens an output (tests of the logic).
    explicit AudioPlayer(QObject* parent = nullptr, bool useDevice = true);
    ~AudioPlayer() override;

    void setSound(std::shared_ptr<const audio::AudioBuffer> sound);
    void setPlacement(int fps, std::int64_t offsetFrames);
    void setDocumentGain(double gain);
    /// Whether a sound output exists (false: silent, the controls disabled with noOutputReason()).
    bool hasOutput() const { return m_hasDevice; }
    QString noOutputReason() const { return m_noOutput; }

    bool muted() const { return m_muted; }
    int volume() const { return m_volume; } ///< 0..100
    void setMuted(bool muted);
    void setVolume(int percent);
    /// The gain the feed applies: document gain x volume, 0 when muted.
    float effectiveGain() const;

    /// The mute button and volume slider for a toolbar (created on first call, owned by `parent`).
    QWidget* controls(QWidget* parent);
    QToolButton* muteButton() const { return m_muteButton; }
    QSlider* volumeSlider() const { return m_volumeSlider; }

    /// The milliseconds clock for PlaybackController::setClock.
    qint64 clockMs() const;
    /// Sample frames the output has played since the last cue (frames read less those still
    /// buffered in the sink). Tests without a device give a running count of frames played
    /// instead (as a device would report them); the player counts from each cue.
    std::int64_t playedSamples() const;
    void setPlayedSamplesSource(std::function<std::int64_t()> source) { m_playedSource = std::move(source); }
    AudioFeed* feed() const { return m_feed; }
    /// The shot frame being heard now (the feed's position less what the output still holds).
    double heardFrame() const;
    bool playing() const { return m_playing; }
    /// Whether clockMs() follows the sound played now (else the wall clock).
    bool clockFollowsSound() const { return m_clock.followsSound(); }

public slots:
    /// The editor started (true) or stopped playing at `frame`.
    void setPlaying(bool playing, int frame);
    /// The playhead moved: while paused, a scrub snippet there; while playing, re-cues when it
    /// jumped (a loop, a click on the ruler) away from where the sound is.
    void setFrame(int frame);

signals:
    void mutedChanged(bool muted);
    void volumeChanged(int percent);

private:
    void cueAt(double frame, std::int64_t length);
    void stopSink();
    void updateGain();
    void updateControls();
    qint64 wallMs() const { return m_wall.elapsed(); }

    std::shared_ptr<const audio::AudioBuffer> m_sound;
    SoundPlacement m_place;
    double m_documentGain = 1.0;
    bool m_muted = false;
    int m_volume = 100;
    AudioFeed* m_feed = nullptr;
    QAudioSink* m_sink = nullptr; // for the current sound's format; nullptr without output
    bool m_hasDevice = false;
    bool m_useDevice = true;
    QString m_noOutput;
    bool m_playing = false;
    bool m_soundRuns = false; // the sink plays the whole sound (not a snippet)
    AudioClock m_clock;
    QElapsedTimer m_wall;
    std::function<std::int64_t()> m_playedSource;
    std::int64_t m_playedAtCue = 0; // m_playedSource's count at the last cue
    QPointer<QToolButton> m_muteButton;
    QPointer<QSlider> m_volumeSlider;
};

} // namespace ks::ui
