#include "audio_player.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSink>
#include <QHBoxLayout>
#include <QMediaDevices>
#include <QSettings>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace ks::ui {

namespace {

const char* kMutedKey = "sound/muted";
const char* kVolumeKey = "sound/monitorVolume";

} // namespace

std::int64_t SoundPlacement::sampleAt(double frame) const
{
    return static_cast<std::int64_t>(
        std::floor((frame - static_cast<double>(offsetFrames)) * sampleRate / std::max(1, fps)));
}

double SoundPlacement::frameAt(std::int64_t sample) const
{
    return static_cast<double>(offsetFrames) + static_cast<double>(sample) * std::max(1, fps) / sampleRate;
}

std::int64_t SoundPlacement::scrubSnippetSamples() const
{
    const double oneFrame = static_cast<double>(sampleRate) / std::max(1, fps);
    return std::llround(std::clamp(oneFrame, 0.060 * sampleRate, 0.100 * sampleRate));
}

// --- AudioFeed ---

AudioFeed::AudioFeed(QObject* parent) : QIODevice(parent)
{
    open(QIODevice::ReadOnly);
}

void AudioFeed::setSound(std::shared_ptr<const audio::AudioBuffer> sound)
{
    m_sound = std::move(sound);
    cue(0);
}

int AudioFeed::outputChannels() const
{
    return m_sound && m_sound->channels == 1 ? 1 : 2;
}

void AudioFeed::cue(std::int64_t from, std::int64_t length)
{
    m_position.store(from);
    m_end.store(length > 0 ? from + length : -1);
    m_read.store(0);
}

qint64 AudioFeed::bytesAvailable() const
{
    const std::int64_t end = m_end.load();
    const qint64 frameBytes = static_cast<qint64>(sizeof(float)) * outputChannels();
    if (end < 0)
        return qint64{1} << 20; // silence goes on past the sound: always more
    return std::max<qint64>(0, (end - m_position.load()) * frameBytes) + QIODevice::bytesAvailable();
}

qint64 AudioFeed::readData(char* data, qint64 maxSize)
{
    const int out = outputChannels();
    const qint64 frameBytes = static_cast<qint64>(sizeof(float)) * out;
    std::int64_t frames = maxSize / frameBytes;
    const std::int64_t position = m_position.load();
    const std::int64_t end = m_end.load();
    if (end >= 0)
        frames = std::min(frames, std::max<std::int64_t>(0, end - position));
    if (frames <= 0)
        return 0;
    // Built aside and copied: the sink's buffer need not be aligned for floats.
    std::vector<float> block(static_cast<std::size_t>(frames * out));
    float* dst = block.data();
    const float gain = m_gain.load();
    const int in = m_sound ? m_sound->channels : 0;
    const std::int64_t available = m_sound ? m_sound->frames() : 0;
    for (std::int64_t i = 0; i < frames; ++i) {
        const std::int64_t s = position + i;
        float* frame = dst + i * out;
        if (s < 0 || s >= available || in <= 0) {
            std::fill(frame, frame + out, 0.0f);
            continue;
        }
        const float* src = m_sound->samples.data() + s * in;
        if (in <= out) { // mono to mono, stereo to stereo
            for (int c = 0; c < out; ++c)
                frame[c] = std::clamp(src[c] * gain, -1.0f, 1.0f);
        } else { // more than two: even channels left, odd ones right
            float mix[2] = {0.0f, 0.0f};
            for (int c = 0; c < in; ++c)
                mix[c % 2] += src[c];
            const float share = 2.0f / static_cast<float>(in);
            for (int c = 0; c < 2; ++c)
                frame[c] = std::clamp(mix[c] * share * gain, -1.0f, 1.0f);
        }
    }
    std::memcpy(data, block.data(), block.size() * sizeof(float));
    m_position.store(position + frames);
    m_read.fetch_add(frames);
    return frames * frameBytes;
}

// --- AudioClock ---

qint64 AudioClock::nowMs(qint64 wallMs, std::int64_t playedSamples) const
{
    if (!m_sound)
        return wallMs + m_offsetMs;
    return m_baseMs + std::max<std::int64_t>(0, playedSamples) * 1000 / std::max(1, m_rate);
}

void AudioClock::anchor(qint64 clockMs, qint64 wallMs, bool sound, int sampleRate)
{
    m_sound = sound;
    m_rate = std::max(1, sampleRate);
    m_offsetMs = clockMs - wallMs;
    m_baseMs = clockMs;
}

// --- AudioPlayer ---

AudioPlayer::AudioPlayer(QObject* parent, bool useDevice) : QObject(parent), m_useDevice(useDevice)
{
    m_wall.start();
    m_feed = new AudioFeed(this);
    const QSettings settings;
    m_muted = settings.value(QLatin1String(kMutedKey), false).toBool();
    m_volume = std::clamp(settings.value(QLatin1String(kVolumeKey), 100).toInt(), 0, 100);
    if (useDevice && !QMediaDevices::defaultAudioOutput().isNull())
        m_hasDevice = true;
    else
        m_noOutput = tr("No sound output on this machine: the soundtrack is not heard.");
    updateGain();
}

AudioPlayer::~AudioPlayer()
{
    stopSink();
}

void AudioPlayer::setSound(std::shared_ptr<const audio::AudioBuffer> sound)
{
    const qint64 now = clockMs();
    stopSink();
    delete m_sink;
    m_sink = nullptr;
    m_sound = std::move(sound);
    m_feed->setSound(m_sound);
    m_clock.anchor(now, wallMs(), false, m_place.sampleRate);
    if (!m_sound)
        return;
    m_place.sampleRate = m_sound->sampleRate;
    if (!m_hasDevice)
        return;
    const QAudioDevice device = QMediaDevices::defaultAudioOutput();
    QAudioFormat format;
    format.setSampleRate(m_sound->sampleRate);
    format.setChannelCount(m_feed->outputChannels());
    format.setSampleFormat(QAudioFormat::Float);
    if (!device.isFormatSupported(format)) {
        m_noOutput = tr("The sound output (%1) does not play %2 Hz sound.")
                         .arg(device.description())
                         .arg(m_sound->sampleRate);
        updateControls();
        return;
    }
    m_noOutput.clear();
    m_sink = new QAudioSink(device, format, this);
    connect(m_sink, &QAudioSink::stateChanged, this, [this](QAudio::State state) {
        // A snippet has run out: the sink waits for more, which never comes.
        if (state == QAudio::IdleState && !m_soundRuns)
            stopSink();
    });
    updateControls();
}

void AudioPlayer::setPlacement(int fps, std::int64_t offsetFrames)
{
    m_place.fps = std::max(1, fps);
    m_place.offsetFrames = offsetFrames;
}

void AudioPlayer::setDocumentGain(double gain)
{
    m_documentGain = gain;
    updateGain();
}

float AudioPlayer::effectiveGain() const
{
    return m_muted ? 0.0f : static_cast<float>(m_documentGain * m_volume / 100.0);
}

void AudioPlayer::updateGain()
{
    m_feed->setGain(effectiveGain());
}

void AudioPlayer::setMuted(bool muted)
{
    if (muted == m_muted)
        return;
    m_muted = muted;
    QSettings().setValue(QLatin1String(kMutedKey), muted);
    updateGain();
    updateControls();
    emit mutedChanged(muted);
}

void AudioPlayer::setVolume(int percent)
{
    percent = std::clamp(percent, 0, 100);
    if (percent == m_volume)
        return;
    m_volume = percent;
    QSettings().setValue(QLatin1String(kVolumeKey), percent);
    updateGain();
    updateControls();
    emit volumeChanged(percent);
}

QWidget* AudioPlayer::controls(QWidget* parent)
{
    if (m_muteButton)
        return m_muteButton->parentWidget();
    auto* box = new QWidget(parent);
    box->setObjectName(QStringLiteral("soundControls"));
    auto* layout = new QHBoxLayout(box);
    layout->setContentsMargins(4, 0, 4, 0);
    m_muteButton = new QToolButton(box);
    m_muteButton->setObjectName(QStringLiteral("soundMute"));
    m_muteButton->setCheckable(true);
    m_muteButton->setAutoRaise(true);
    m_volumeSlider = new QSlider(Qt::Horizontal, box);
    m_volumeSlider->setObjectName(QStringLiteral("soundVolume"));
    m_volumeSlider->setRange(0, 100);
    m_volumeSlider->setFixedWidth(90);
    layout->addWidget(m_muteButton);
    layout->addWidget(m_volumeSlider);
    connect(m_muteButton, &QToolButton::toggled, this, &AudioPlayer::setMuted);
    connect(m_volumeSlider, &QSlider::valueChanged, this, &AudioPlayer::setVolume);
    updateControls();
    return box;
}

void AudioPlayer::updateControls()
{
    if (!m_muteButton)
        return;
    const QSignalBlocker quietButton(m_muteButton);
    const QSignalBlocker quietSlider(m_volumeSlider);
    m_muteButton->setChecked(m_muted);
    m_muteButton->setIcon(m_muteButton->style()->standardIcon(m_muted ? QStyle::SP_MediaVolumeMuted
                                                                        : QStyle::SP_MediaVolume));
    m_volumeSlider->setValue(m_volume);
    const bool usable = m_hasDevice && m_noOutput.isEmpty();
    m_muteButton->setEnabled(usable);
    m_volumeSlider->setEnabled(usable);
    const QString tip = usable ? tr("Monitor volume %1%%2 (the editor's, not the document's gain)")
                                     .arg(m_volume)
                                     .arg(m_muted ? tr(", muted") : QString())
                               : m_noOutput;
    m_muteButton->setToolTip(usable ? (m_muted ? tr("Unmute the soundtrack") : tr("Mute the soundtrack")) : tip);
    m_volumeSlider->setToolTip(tip);
}

std::int64_t AudioPlayer::playedSamples() const
{
    if (m_playedSource)
        return m_playedSource() - m_playedAtCue;
    std::int64_t played = m_feed->framesRead();
    if (m_sink) {
        const qint64 frameBytes = static_cast<qint64>(sizeof(float)) * m_feed->outputChannels();
        played -= (m_sink->bufferSize() - m_sink->bytesFree()) / frameBytes; // still to be heard
    }
    return std::max<std::int64_t>(0, played);
}

double AudioPlayer::heardFrame() const
{
    const std::int64_t cued = m_feed->position() - m_feed->framesRead();
    return m_place.frameAt(cued + playedSamples());
}

qint64 AudioPlayer::clockMs() const
{
    return m_clock.nowMs(wallMs(), playedSamples());
}

void AudioPlayer::stopSink()
{
    m_soundRuns = false;
    if (m_sink && m_sink->state() != QAudio::StoppedState)
        m_sink->stop();
}

void AudioPlayer::cueAt(double frame, std::int64_t length)
{
    const qint64 now = clockMs();
    stopSink();
    m_feed->cue(m_place.sampleAt(frame), length);
    m_playedAtCue = m_playedSource ? m_playedSource() : 0;
    // The clock follows the sound only while all of it plays (a snippet is too short to lead).
    const bool follow = length == 0 && m_sound != nullptr;
    m_clock.anchor(now, wallMs(), follow && (m_sink || m_playedSource), m_place.sampleRate);
    if (!m_sink || !m_sound)
        return;
    m_soundRuns = length == 0;
    m_sink->start(m_feed);
}

void AudioPlayer::setPlaying(bool playing, int frame)
{
    m_playing = playing;
    if (playing) {
        cueAt(frame, 0);
    } else {
        const qint64 now = clockMs();
        stopSink();
        m_clock.anchor(now, wallMs(), false, m_place.sampleRate);
    }
}

void AudioPlayer::setFrame(int frame)
{
    if (!m_sound)
        return;
    if (!m_playing) {
        cueAt(frame, m_place.scrubSnippetSamples());
        return;
    }
    // Playing: the sound leads; only a jump (a loop back, a seek) re-cues it.
    if (std::abs(heardFrame() - frame) > 2.0)
        cueAt(frame, 0);
}

} // namespace ks::ui
