#pragma once

#include <QImage>
#include <QString>

#include <memory>

class QProcess;

namespace ks::render {

/// Creation parameters of a preview video. The container follows the extension of `path`:
/// `.mp4` (H.264, yuv420p, odd sizes padded to even) or `.gif` (palette per video).
struct VideoDef
{
    QString path;
    int width = 0;
    int height = 0;
    int fps = 30;
    /// Program name looked up on PATH, or an absolute path.
    QString ffmpeg = QStringLiteral("ffmpeg");
    int crf = 20; ///< H.264 quality (lower is better), MP4 only
    /// A sound muxed into an MP4 (AAC), cut to the video's length (`frames` at fps): the video's
    /// first frame plays the sound at `audioStart` seconds into the file (negative: silence for
    /// that long first), at `audioGain`. Empty: no sound (a GIF never has one).
    QString audioPath;
    double audioStart = 0.0;
    double audioGain = 1.0;
    std::int64_t frames = 0; ///< the video's length in frames, for the sound's; 0: as long as the sound
};

/// Pipes raw RGBA frames to an `ffmpeg` process. The video is written under a temporary name
/// and renamed into place by finish(), so a cancelled or failed export leaves no half video.
class VideoEncoder
{
public:
    VideoEncoder();
    ~VideoEncoder(); ///< cancels an unfinished video
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    /// The ffmpeg executable `program` resolves to on PATH, or empty when there is none.
    static QString findFfmpeg(const QString& program = QStringLiteral("ffmpeg"));

    /// Starts ffmpeg. False with a message (ffmpeg missing, bad extension or size, ...) on failure.
    bool start(const VideoDef& def, QString* error = nullptr);
    /// Sends one frame (any format; converted to RGBA, must match the size given to start()).
    bool addFrame(const QImage& frame, QString* error = nullptr);
    /// Closes the stream, waits for ffmpeg and moves the video to its final name.
    bool finish(QString* error = nullptr);
    /// Stops ffmpeg and removes the partial file.
    void cancel();

    bool isRunning() const;
    int frameCount() const { return m_frames; }

private:
    bool fail(QString* error, const QString& message);
    QString ffmpegOutput();

    VideoDef m_def;
    QString m_tempPath;
    std::unique_ptr<QProcess> m_process;
    int m_frames = 0;
};

} // namespace ks::render
