#include "render/video_encoder.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>

#include <cmath>
#include <cstdio>

namespace ks::render {

namespace {

// Frames queue in QProcess's buffer while ffmpeg encodes; beyond this many bytes addFrame waits,
// so a slow encoder throttles the export instead of growing memory without bound.
constexpr qint64 kMaxQueuedBytes = 64ll << 20;
constexpr int kWaitMs = 60000;

} // namespace

VideoEncoder::VideoEncoder() = default;

VideoEncoder::~VideoEncoder()
{
    cancel();
}

QString VideoEncoder::findFfmpeg(const QString& program)
{
    if (QFileInfo(program).isAbsolute())
        return QFileInfo(program).isExecutable() ? program : QString();
    return QStandardPaths::findExecutable(program);
}

bool VideoEncoder::fail(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

QString VideoEncoder::ffmpegOutput()
{
    if (!m_process)
        return {};
    const QString text = QString::fromLocal8Bit(m_process->readAllStandardError()).trimmed();
    return text.isEmpty() ? QString() : QStringLiteral(": ") + text.right(600);
}

bool VideoEncoder::isRunning() const
{
    return m_process && m_process->state() != QProcess::NotRunning;
}

bool VideoEncoder::start(const VideoDef& def, QString* error)
{
    cancel();
    m_def = def;
    m_frames = 0;
    const QString shown = QDir::toNativeSeparators(def.path);
    const QString suffix = QFileInfo(def.path).suffix().toLower();
    if (suffix != QLatin1String("mp4") && suffix != QLatin1String("gif"))
        return fail(error, QStringLiteral("video '%1': the file name must end in .mp4 or .gif").arg(shown));
    if (def.width < 1 || def.height < 1 || def.width > 16384 || def.height > 16384)
        return fail(error, QStringLiteral("video '%1': size %2x%3 is out of range")
                               .arg(shown).arg(def.width).arg(def.height));
    if (def.fps < 1 || def.fps > 1000)
        return fail(error, QStringLiteral("video '%1': fps %2 is outside 1..1000").arg(shown).arg(def.fps));
    const QString program = findFfmpeg(def.ffmpeg);
    if (program.isEmpty())
        return fail(error, QStringLiteral("video '%1': '%2' was not found on PATH; install ffmpeg "
                                          "(e.g. apt install ffmpeg) to export preview videos")
                               .arg(shown, def.ffmpeg));
    const QFileInfo target(def.path);
    if (!target.absoluteDir().exists())
        return fail(error, QStringLiteral("video '%1': folder '%2' does not exist")
                               .arg(shown, QDir::toNativeSeparators(target.absolutePath())));

    // Hidden partial name in the same folder, so the final rename is atomic.
    m_tempPath = target.absoluteDir().filePath(QStringLiteral(".%1.partial.%2").arg(target.fileName(), suffix));
    QStringList args{QStringLiteral("-hide_banner"), QStringLiteral("-loglevel"), QStringLiteral("error"),
                     QStringLiteral("-nostdin"), QStringLiteral("-y"),
                     QStringLiteral("-f"), QStringLiteral("rawvideo"), QStringLiteral("-pix_fmt"),
                     QStringLiteral("rgba"), QStringLiteral("-s"),
                     QStringLiteral("%1x%2").arg(def.width).arg(def.height), QStringLiteral("-framerate"),
                     QString::number(def.fps), QStringLiteral("-i"), QStringLiteral("pipe:0")};
    const bool sound = suffix == QLatin1String("mp4") && !def.audioPath.isEmpty();
    if (sound) {
        // The soundtrack: seek into it (a positive start) or delay it (a negative one), scale it,
        // and end it with the video.
        if (def.audioStart > 0.0)
            args << QStringLiteral("-ss") << QString::number(def.audioStart, 'f', 6);
        args << QStringLiteral("-i") << def.audioPath << QStringLiteral("-map") << QStringLiteral("0:v")
             << QStringLiteral("-map") << QStringLiteral("1:a:0");
        QStringList filters;
        if (def.audioStart < 0.0)
            filters << QStringLiteral("adelay=delays=%1:all=1").arg(std::llround(-def.audioStart * 1000.0));
        if (def.audioGain != 1.0)
            filters << QStringLiteral("volume=%1").arg(def.audioGain, 0, 'g', 9);
        if (def.frames > 0)
            filters << QStringLiteral("atrim=end=%1").arg(static_cast<double>(def.frames) / def.fps, 0, 'f', 6);
        if (!filters.isEmpty())
            args << QStringLiteral("-af") << filters.join(QLatin1Char(','));
        args << QStringLiteral("-c:a") << QStringLiteral("aac") << QStringLiteral("-b:a") << QStringLiteral("192k");
    } else {
        args << QStringLiteral("-an");
    }
    if (suffix == QLatin1String("mp4")) {
        // yuv420p (what every player decodes) needs even sizes.
        args << QStringLiteral("-vf") << QStringLiteral("pad=ceil(iw/2)*2:ceil(ih/2)*2")
             << QStringLiteral("-c:v") << QStringLiteral("libx264") << QStringLiteral("-preset")
             << QStringLiteral("veryfast") << QStringLiteral("-crf") << QString::number(def.crf)
             << QStringLiteral("-pix_fmt") << QStringLiteral("yuv420p") << QStringLiteral("-movflags")
             << QStringLiteral("+faststart") << QStringLiteral("-f") << QStringLiteral("mp4");
    } else {
        args << QStringLiteral("-vf")
             << QStringLiteral("split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse")
             << QStringLiteral("-f") << QStringLiteral("gif");
    }
    args << m_tempPath;

    m_process = std::make_unique<QProcess>();
    m_process->setProcessChannelMode(QProcess::SeparateChannels);
    m_process->setStandardOutputFile(QProcess::nullDevice());
    m_process->start(program, args, QIODevice::WriteOnly);
    if (!m_process->waitForStarted(kWaitMs)) {
        const QString why = m_process->errorString();
        m_process.reset();
        return fail(error, QStringLiteral("video '%1': cannot start '%2': %3").arg(shown, program, why));
    }
    return true;
}

bool VideoEncoder::addFrame(const QImage& frame, QString* error)
{
    const QString shown = QDir::toNativeSeparators(m_def.path);
    if (!isRunning()) {
        const QString output = ffmpegOutput();
        cancel();
        return fail(error, QStringLiteral("video '%1': ffmpeg is not running%2").arg(shown, output));
    }
    if (frame.width() != m_def.width || frame.height() != m_def.height)
        return fail(error, QStringLiteral("video '%1': frame is %2x%3, expected %4x%5")
                               .arg(shown).arg(frame.width()).arg(frame.height()).arg(m_def.width)
                               .arg(m_def.height));
    // RGBX and RGBA share the byte layout ffmpeg's "rgba" expects; anything else is converted.
    const QImage rgba = (frame.format() == QImage::Format_RGBA8888 || frame.format() == QImage::Format_RGBX8888)
                            ? frame
                            : frame.convertToFormat(QImage::Format_RGBA8888);
    const qsizetype rowBytes = static_cast<qsizetype>(m_def.width) * 4;
    if (rgba.bytesPerLine() == rowBytes) {
        m_process->write(reinterpret_cast<const char*>(rgba.constBits()), rowBytes * m_def.height);
    } else {
        for (int y = 0; y < m_def.height; ++y)
            m_process->write(reinterpret_cast<const char*>(rgba.constScanLine(y)), rowBytes);
    }
    while (m_process->bytesToWrite() > kMaxQueuedBytes) {
        if (!m_process->waitForBytesWritten(kWaitMs)) {
            const QString output = ffmpegOutput();
            cancel();
            return fail(error, QStringLiteral("video '%1': ffmpeg stopped reading frames%2").arg(shown, output));
        }
    }
    ++m_frames;
    return true;
}

bool VideoEncoder::finish(QString* error)
{
    const QString shown = QDir::toNativeSeparators(m_def.path);
    if (!m_process)
        return fail(error, QStringLiteral("video '%1': not started").arg(shown));
    while (m_process->bytesToWrite() > 0 && m_process->state() == QProcess::Running)
        if (!m_process->waitForBytesWritten(kWaitMs))
            break;
    m_process->closeWriteChannel();
    const bool finished = m_process->waitForFinished(10 * kWaitMs);
    const QString output = ffmpegOutput();
    const bool ok = finished && m_process->exitStatus() == QProcess::NormalExit && m_process->exitCode() == 0;
    if (!ok) {
        const int code = m_process->exitCode();
        cancel();
        return fail(error, QStringLiteral("video '%1': ffmpeg failed (exit code %2)%3").arg(shown).arg(code).arg(output));
    }
    m_process.reset();
    // rename(2) replaces an existing video atomically; QFile::rename would refuse to.
    if (std::rename(QFile::encodeName(m_tempPath).constData(), QFile::encodeName(m_def.path).constData()) != 0) {
        QFile::remove(m_tempPath);
        return fail(error, QStringLiteral("video '%1': cannot move the finished video into place").arg(shown));
    }
    m_tempPath.clear();
    return true;
}

void VideoEncoder::cancel()
{
    if (m_process) {
        if (m_process->state() != QProcess::NotRunning) {
            m_process->kill();
            m_process->waitForFinished(kWaitMs);
        }
        m_process.reset();
    }
    if (!m_tempPath.isEmpty()) {
        QFile::remove(m_tempPath);
        m_tempPath.clear();
    }
}

} // namespace ks::render
