#pragma once

#include "frame_preview.h"
#include "render/export_job.h"
#include "sprite_frame.h"

#include <QImage>
#include <QObject>
#include <QSize>
#include <optional>

class QTimer;

namespace ks::ui {

/// What the viewport's final-look preview shows (View > Preview Final Look): the shown frame
/// rendered by the export's renderer (FramePreview) at the export frame's size on screen (at most
/// kMaxPixels, drawn scaled up beyond). Paused,
/// the full look once the frame, the look and the size have held still for kSettleMs; playing,
/// every shown frame at the reduced size (FramePreview::reducedLook) as fast as the worker draws
/// them. A change of the look or the size stops what is in flight, and so does a new frame while
/// paused (its picture would never be shown): a scrub does not wait for the frames it left.
class FinalLook : public QObject
{
    Q_OBJECT
public:
    explicit FinalLook(QObject* parent = nullptr);

    /// The export's look and camera; empty: no preview (the toggle is off, or the GL discs show the
    /// look already: needsRenderer()).
    void setLook(std::optional<render::ExportDef> look);
    bool enabled() const { return m_look.has_value(); }
    /// The frame the viewport shows.
    void setFrame(SpriteFramePtr frame);
    void setPlaying(bool playing);
    /// The full look's picture size (pictureSize() of the export frame on screen, or of the whole
    /// viewport in a turned view; empty: not shown).
    void setTargetSize(QSize pixels);
    /// A turned 3D view's camera: the look is drawn through it (held still: the export camera's
    /// motion is not used) instead of the export camera; empty: the export camera (front view).
    void setViewCamera(std::optional<render::Camera3D> view);

    /// The picture to draw over the export frame for the shown frame, or null: the frame's own
    /// while paused, the latest one while playing.
    QImage image() const;
    /// The picture is the reduced playing one.
    bool imageIsReduced() const { return m_reduced; }
    /// The overlay's words: "final look", "final look (reduced)", "rendering final look…",
    /// "final look: no export frame" (no size to draw at), or the renderer's refusal; empty when off.
    QString status() const;
    /// The renderer behind the picture (tests: its render counts and stop-point hook).
    FramePreview* preview() const { return m_preview; }

    /// Whether `look` has anything the viewport's GL discs do not draw (volumetric shading, motion
    /// blur, depth of field, glow, a Gaussian or picture sprite): the preview is needed to see it.
    static bool needsRenderer(const render::RenderSettings& look);
    /// The full look's picture size for an export frame of `onScreen` device pixels: the same, or
    /// scaled down (aspect kept) to at most kMaxPixels when the view is zoomed in on the frame.
    static QSize pictureSize(QSize onScreen);
    static constexpr double kMaxPixels = 4.0e6;
    /// Quiet time after the last change before the full look is rendered (paused).
    static constexpr int kSettleMs = 150;

signals:
    /// What image() or status() return changed: repaint.
    void changed();

private:
    void schedule();
    void requestNow();
    void restart();
    /// Cancels the preview's waiting and in-flight renders.
    void stopRendering();

    FramePreview* m_preview;
    QTimer* m_settle;
    std::optional<render::ExportDef> m_look;
    SpriteFramePtr m_frame;
    bool m_playing = false;
    QSize m_target;
    std::optional<render::Camera3D> m_view;
    QImage m_image;
    qint64 m_imageFrame = -1;
    // What was last asked of m_preview (cleared when it is cancelled): not asked again while busy.
    SpriteFramePtr m_requestedFrame;
    bool m_requestedReduced = false;
    bool m_reduced = false;
    QString m_error;
};

} // namespace ks::ui
