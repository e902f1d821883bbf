#pragma once

#include "render/export_job.h"
#include "sprite_frame.h"

#include <QImage>
#include <QObject>
#include <QSize>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>

namespace ks::ui {

/// The final-look preview's renderer: draws a frame's particles with an export's look on a worker
/// thread, through render::LookRenderer (what ExportJob draws every frame with), so the viewport
/// shows the pixels an export of that frame would contain. One request is rendered at a time; a
/// newer request replaces one still waiting and stops the one in flight (render::RenderStop: it
/// ends at its next stop point, a few milliseconds away, and delivers nothing), so the preview
/// keeps up with a scrubbing hand instead of finishing frames nobody will see. cancel() (the
/// look, camera or size changed) drops the waiting request and stops the one in flight. The GUI
/// thread never waits.
class FramePreview : public QObject
{
    Q_OBJECT
public:
    struct Request
    {
        render::ExportDef look; ///< the export's look and camera; its camera size is the image size
        SpriteFramePtr frame;
        /// Playing: a quarter of the pixels and a quarter of the attenuation map's side
        /// (reducedLook), so lights and shadows keep up with playback.
        bool reduced = false;
    };

    explicit FramePreview(QObject* parent = nullptr);
    ~FramePreview() override;

    /// Renders `request` next, replacing any that waits and stopping the one in flight.
    void request(Request request);
    /// Drops the waiting request and stops the one in flight (nothing of it is delivered).
    void cancel();
    /// A request waits or is being rendered.
    bool busy() const;

    /// Renders drawn to their end, and renders stopped before it (superseded or cancelled), since
    /// construction.
    int finishedRenders() const { return m_finished.load(); }
    int abandonedRenders() const { return m_abandoned.load(); }
    /// Tests: runs at every stop point of every render (render::RenderStop), on the render's
    /// threads, with the frame being drawn; set it while nothing is being rendered.
    void setStopPointHook(std::function<void(qint64 frame)> hook);

    /// `look` as the playing preview draws it: half the width and height (at least one pixel)
    /// and a quarter of the attenuation map's side (at least kMinReducedMap texels).
    static render::ExportDef reducedLook(render::ExportDef look);
    static constexpr int kMinReducedMap = 64;

signals:
    /// The picture of `frame` (straight alpha, as SplatRenderer::render gives it); `reduced` as
    /// requested.
    void ready(const QImage& image, qint64 frame, bool reduced);
    /// The look or camera was refused by the renderer (a one-line message).
    void failed(const QString& message);
    /// The render of `frame` was stopped before its end (request() or cancel()): nothing of it
    /// comes.
    void abandoned(qint64 frame);

private:
    void run();
    void deliver(std::uint64_t generation, const QImage& image, qint64 frame, bool reduced,
                 const QString& error);

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::optional<Request> m_waiting;
    bool m_rendering = false;
    bool m_stop = false;
    std::uint64_t m_generation = 0; // bumped by cancel(); a result must match it
    std::stop_source m_inFlight;    // stops the render in flight
    std::function<void(qint64)> m_stopPointHook;
    std::atomic<int> m_finished{0};
    std::atomic<int> m_abandoned{0};
    std::thread m_thread;
};

} // namespace ks::ui
