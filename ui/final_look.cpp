#include "final_look.h"

#include <QTimer>
#include <algorithm>
#include <cmath>

namespace ks::ui {

FinalLook::FinalLook(QObject* parent)
    : QObject(parent), m_preview(new FramePreview(this)), m_settle(new QTimer(this))
{
    m_settle->setSingleShot(true);
    m_settle->setInterval(kSettleMs);
    connect(m_settle, &QTimer::timeout, this, &FinalLook::requestNow);
    connect(m_preview, &FramePreview::ready, this, [this](const QImage& image, qint64 frame, bool reduced) {
        m_image = image;
        m_imageFrame = frame;
        m_reduced = reduced;
        m_error.clear();
        emit changed();
        if (m_playing)
            requestNow(); // the newest shown frame, if it is not this one
    });
    connect(m_preview, &FramePreview::failed, this, [this](const QString& message) {
        m_error = message;
        emit changed();
    });
    connect(m_preview, &FramePreview::abandoned, this, [this] {
        if (m_playing && !m_preview->busy())
            requestNow(); // cancelled while playing: no picture comes to ask for the next one
    });
}

bool FinalLook::needsRenderer(const render::RenderSettings& look)
{
    return look.shading == render::Shading::Volumetric || look.motionBlur.enabled() ||
           look.depthOfField.enabled() || look.glow.enabled() || look.sprite.kind != render::SpriteKind::Disc;
}

QSize FinalLook::pictureSize(QSize onScreen)
{
    if (onScreen.isEmpty())
        return {};
    const double area = static_cast<double>(onScreen.width()) * onScreen.height();
    const double scale = area > kMaxPixels ? std::sqrt(kMaxPixels / area) : 1.0;
    return QSize(std::max(1, static_cast<int>(std::lround(onScreen.width() * scale))),
                 std::max(1, static_cast<int>(std::lround(onScreen.height() * scale))));
}

void FinalLook::setLook(std::optional<render::ExportDef> look)
{
    m_look = std::move(look);
    restart();
}

void FinalLook::setFrame(SpriteFramePtr frame)
{
    if (!m_playing && frame != m_frame)
        stopRendering(); // paused, only the shown frame's picture is shown: the one in flight is stale
    m_frame = std::move(frame);
    schedule();
}

void FinalLook::setPlaying(bool playing)
{
    if (playing == m_playing)
        return;
    m_playing = playing;
    schedule();
}

void FinalLook::setTargetSize(QSize pixels)
{
    if (pixels == m_target)
        return;
    m_target = pixels;
    restart();
}

void FinalLook::setViewCamera(std::optional<render::Camera3D> view)
{
    if (view == m_view)
        return;
    m_view = std::move(view);
    restart();
}

void FinalLook::stopRendering()
{
    m_preview->cancel();
    m_requestedFrame.reset();
}

void FinalLook::restart()
{
    stopRendering();
    m_image = QImage();
    m_imageFrame = -1;
    m_error.clear();
    emit changed();
    schedule();
}

void FinalLook::schedule()
{
    if (!m_look || !m_frame || m_target.isEmpty()) {
        m_settle->stop();
        return;
    }
    if (m_playing) {
        m_settle->stop();
        if (!m_preview->busy())
            requestNow();
    } else {
        m_settle->start(); // restarted by every change: the full look once they settle
    }
    emit changed();
}

void FinalLook::requestNow()
{
    if (!m_look || !m_frame || m_target.isEmpty())
        return;
    if (m_imageFrame == m_frame->frame && m_reduced == m_playing && !m_image.isNull())
        return; // already on screen
    if (m_requestedFrame == m_frame && m_requestedReduced == m_playing && m_preview->busy())
        return; // already being drawn: asking again would stop it and start it over
    m_requestedFrame = m_frame;
    m_requestedReduced = m_playing;
    FramePreview::Request request;
    request.look = *m_look;
    request.look.camera.width = std::clamp(m_target.width(), 1, render::Camera::kMaxSide);
    request.look.camera.height = std::clamp(m_target.height(), 1, render::Camera::kMaxSide);
    if (m_view) {
        request.look.camera.view3d = *m_view;
        request.look.cameraMotion = {};
    }
    request.frame = m_frame;
    request.reduced = m_playing;
    m_preview->request(std::move(request));
}

QImage FinalLook::image() const
{
    if (!m_look || m_image.isNull() || !m_frame)
        return {};
    if (!m_playing && m_imageFrame != m_frame->frame)
        return {};
    return m_image;
}

QString FinalLook::status() const
{
    if (!m_look)
        return {};
    if (!m_error.isEmpty())
        return tr("final look: %1").arg(m_error);
    if (m_target.isEmpty())
        return tr("final look: no export frame");
    if (image().isNull() || (!m_playing && m_reduced))
        return tr("rendering final look…");
    return m_reduced ? tr("final look (reduced)") : tr("final look");
}

} // namespace ks::ui
