#include "frame_preview.h"

#include "render/look_renderer.h"

#include <QMetaObject>
#include <algorithm>
#include <vector>

namespace ks::ui {

namespace {

/// The frame's sprites as the structure of arrays the renderer reads.
struct Arrays
{
    std::vector<float> x, y, z, r, g, b, a, size, vx, vy, vz;
    std::vector<std::uint32_t> id;

    render::ParticleView fill(const SpriteFrame& frame)
    {
        const std::size_t n = frame.sprites.size();
        for (auto* v : {&x, &y, &z, &r, &g, &b, &a, &size, &vx, &vy, &vz})
            v->resize(n);
        id.resize(n);
        const bool moving = frame.motion.size() == n;
        for (std::size_t i = 0; i < n; ++i) {
            const SpriteInstance& s = frame.sprites[i];
            x[i] = s.x;
            y[i] = s.y;
            z[i] = s.z;
            r[i] = s.r;
            g[i] = s.g;
            b[i] = s.b;
            a[i] = s.a;
            size[i] = s.radius;
            const SpriteMotion m = moving ? frame.motion[i] : SpriteMotion{static_cast<std::uint32_t>(i)};
            id[i] = m.id;
            vx[i] = m.vx;
            vy[i] = m.vy;
            vz[i] = m.vz;
        }
        render::ParticleView view;
        view.x = x.data();
        view.y = y.data();
        view.z = z.data();
        view.r = r.data();
        view.g = g.data();
        view.b = b.data();
        view.a = a.data();
        view.size = size.data();
        view.id = id.data();
        view.vx = vx.data();
        view.vy = vy.data();
        view.vz = vz.data();
        view.count = n;
        return view;
    }
};

} // namespace

FramePreview::FramePreview(QObject* parent) : QObject(parent), m_thread([this] { run(); }) {}

FramePreview::~FramePreview()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
        m_waiting.reset();
        ++m_generation;
        m_inFlight.request_stop();
    }
    m_wake.notify_all();
    m_thread.join();
}

void FramePreview::request(Request request)
{
    {
        std::lock_guard lock(m_mutex);
        m_waiting = std::move(request);
        m_inFlight.request_stop(); // superseded (a no-op when nothing is in flight)
    }
    m_wake.notify_all();
}

void FramePreview::cancel()
{
    std::lock_guard lock(m_mutex);
    m_waiting.reset();
    ++m_generation;
    m_inFlight.request_stop();
}

void FramePreview::setStopPointHook(std::function<void(qint64 frame)> hook)
{
    std::lock_guard lock(m_mutex);
    m_stopPointHook = std::move(hook);
}

bool FramePreview::busy() const
{
    std::lock_guard lock(m_mutex);
    return m_waiting.has_value() || m_rendering;
}

render::ExportDef FramePreview::reducedLook(render::ExportDef look)
{
    look.camera.width = std::max(1, look.camera.width / 2);
    look.camera.height = std::max(1, look.camera.height / 2);
    look.render.attenuationMapSize = std::max(kMinReducedMap, look.render.attenuationMapSize / 4);
    return look;
}

void FramePreview::run()
{
    render::LookRenderer renderer;
    Arrays arrays;
    for (;;) {
        Request job;
        std::uint64_t generation = 0;
        std::stop_token stop;
        std::function<void()> atStopPoint;
        {
            std::unique_lock lock(m_mutex);
            m_rendering = false;
            m_wake.wait(lock, [this] { return m_stop || m_waiting.has_value(); });
            if (m_stop)
                return;
            job = std::move(*m_waiting);
            m_waiting.reset();
            generation = m_generation;
            m_rendering = true;
            m_inFlight = std::stop_source(); // a fresh one: the last one may have been stopped
            stop = m_inFlight.get_token();
            if (m_stopPointHook && job.frame)
                atStopPoint = [hook = m_stopPointHook, frame = static_cast<qint64>(job.frame->frame)] {
                    hook(frame);
                };
        }
        if (!job.frame)
            continue;
        const render::ExportDef look = job.reduced ? reducedLook(job.look) : job.look;
        const render::ParticleView view = arrays.fill(*job.frame);
        QString error;
        const QImage image = renderer.render(look, view, job.frame->frame, &error,
                                             render::RenderStop(stop, std::move(atStopPoint)));
        if (image.isNull() && stop.stop_requested()) {
            ++m_abandoned; // superseded or cancelled: a newer request waits, or none is wanted
            QMetaObject::invokeMethod(
                this, [this, frame = static_cast<qint64>(job.frame->frame)] { emit abandoned(frame); },
                Qt::QueuedConnection);
            continue;
        }
        ++m_finished;
        deliver(generation, image, static_cast<qint64>(job.frame->frame), job.reduced, error);
    }
}

void FramePreview::deliver(std::uint64_t generation, const QImage& image, qint64 frame, bool reduced,
                           const QString& error)
{
    QMetaObject::invokeMethod(
        this,
        [this, generation, image, frame, reduced, error] {
            {
                std::lock_guard lock(m_mutex);
                if (generation != m_generation)
                    return; // cancelled while it was drawn
            }
            if (image.isNull())
                emit failed(error);
            else
                emit ready(image, frame, reduced);
        },
        Qt::QueuedConnection);
}

} // namespace ks::ui
