#include "py_simulation.h"

#include "py_convert.h"

#include "base/interrupt.h"
#include "document/export_request.h"
#include "document/run_stats.h"
#include "document/scene_builder.h"
#include "render/exr_writer.h"
#include "render/export_job.h"
#include "render/particle_view.h"
#include "render/png_writer.h"
#include "render/splat_renderer.h"
#include "sim/particle_buffer.h"
#include "sim/target_cache.h"
#include "sim/world.h"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <QFileInfo>
#include <QJsonObject>

#include <csignal>
#include <optional>

namespace ks::python {

namespace {

/// While the engine runs for Python (GIL released), Ctrl-C asks it to stop (base::Interrupted from
/// its long stages) instead of waiting for Python's own handler, which cannot run then.
extern "C" void onPythonInterrupt(int)
{
    base::g_interruptRequested.store(true);
}

class InterruptScope
{
public:
    InterruptScope()
    {
        struct sigaction action = {};
        action.sa_handler = onPythonInterrupt;
        sigemptyset(&action.sa_mask);
        m_installed = sigaction(SIGINT, &action, &m_previous) == 0;
    }
    ~InterruptScope()
    {
        if (m_installed)
            sigaction(SIGINT, &m_previous, nullptr);
        // The flag is the process's; the engine only polls it. Cleared so the next call runs.
        base::g_interruptRequested.store(false);
    }
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

private:
    struct sigaction m_previous = {};
    bool m_installed = false;
};

} // namespace

struct SimulationState
{
    doc::Scene scene;
    QDir baseDir;
    QString name;
    sim::SceneDef def;
    sim::WorldOptions options;
    std::shared_ptr<sim::World> world; ///< null after an interruption: rebuilt at step 0
    bool busy = false;

    std::int64_t lastFrame() const { return scene.settings.durationFrames - 1; }
};
using SimulationPtr = std::shared_ptr<SimulationState>;

/// The particles of one frame: every array a read-only NumPy view of the engine's own buffer,
/// whose base is this object, which keeps that engine (World) alive.
struct Particles
{
    std::shared_ptr<const sim::World> world;
    std::int64_t frame = 0;
};

namespace {

void checkFrame(const SimulationState& s, std::int64_t frame)
{
    if (frame < 0 || frame > s.lastFrame())
        throw py::value_error(QStringLiteral("frame: %1 is outside the scene (frames 0-%2)")
                                  .arg(frame)
                                  .arg(s.lastFrame())
                                  .toStdString());
}

class BusyGuard
{
public:
    explicit BusyGuard(SimulationState& s) : m_s(s)
    {
        if (s.busy)
            throw py::value_error("the simulation is already running in another thread");
        s.busy = true;
    }
    ~BusyGuard() { m_s.busy = false; }
    BusyGuard(const BusyGuard&) = delete;
    BusyGuard& operator=(const BusyGuard&) = delete;

private:
    SimulationState& m_s;
};

/// Steps the simulation to `frame` with the GIL released. Particles of an earlier frame that a
/// script still holds keep viewing that frame: the engine continues in a copy (its checkpoint).
void stepTo(SimulationState& s, std::int64_t frame)
{
    checkFrame(s, frame);
    const BusyGuard busy(s);
    if (!s.world) {
        py::gil_scoped_release release;
        s.world = std::make_shared<sim::World>(s.def, s.options);
    }
    const std::int64_t step = s.def.grid.frameToStep(frame);
    if (s.world->currentStep() == step)
        return;
    if (s.world.use_count() > 1) {
        py::gil_scoped_release release;
        auto fresh = std::make_shared<sim::World>(s.def, s.options);
        fresh->restoreState(s.world->saveState());
        s.world = std::move(fresh);
    }
    std::shared_ptr<sim::World> world = s.world;
    bool interrupted = false;
    {
        py::gil_scoped_release release;
        const InterruptScope scope;
        try {
            world->advanceTo(step);
        } catch (const base::Interrupted&) {
            interrupted = true;
        }
    }
    if (interrupted) {
        s.world.reset(); // only fit to be dropped; the next call starts again from frame 0
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        throw py::error_already_set();
    }
}

py::array view(const py::object& owner, const float* data, std::size_t n)
{
    py::array_t<float> a({static_cast<py::ssize_t>(n)}, {static_cast<py::ssize_t>(sizeof(float))}, data, owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

py::array viewIds(const py::object& owner, const std::uint32_t* data, std::size_t n)
{
    py::array_t<std::uint32_t> a({static_cast<py::ssize_t>(n)}, {static_cast<py::ssize_t>(sizeof(std::uint32_t))},
                                 data, owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

/// A component block as a read-only N x K view: row i is particle i, column c its component c, one
/// stride() of floats apart (sim/component_block.h).
template <std::size_t K>
py::array viewRows(const py::object& owner, const sim::ComponentBlock<K>& block)
{
    constexpr auto kFloat = static_cast<py::ssize_t>(sizeof(float));
    py::array_t<float> a({static_cast<py::ssize_t>(block.size()), static_cast<py::ssize_t>(K)},
                         {kFloat, static_cast<py::ssize_t>(block.stride()) * kFloat}, block.data(), owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

render::ExportDef exportDefFor(const SimulationState& s, std::optional<int> width, std::optional<int> height)
{
    doc::ExportRequest request;
    request.outputDir = QStringLiteral("."); // nothing is written through it
    request.png = true;
    request.threads = s.options.threads;
    request.sceneName = s.name;
    if (width || height)
        request.size = QSize(width.value_or(s.scene.settings.width), height.value_or(s.scene.settings.height));
    render::ExportDef def = doc::exportDefOf(s.scene, request);
    if (const QString problem = def.validate(); !problem.isEmpty())
        throw py::value_error(problem.toStdString());
    // The command line's limit (a frame of floats is 16 bytes a pixel).
    constexpr std::int64_t kMaxPixels = 64LL * 1024 * 1024;
    if (static_cast<std::int64_t>(def.camera.width) * def.camera.height > kMaxPixels)
        throw py::value_error(QStringLiteral("settings: a %1x%2 frame is too large to render (at most 64 megapixels)")
                                  .arg(def.camera.width)
                                  .arg(def.camera.height)
                                  .toStdString());
    return def;
}

py::object render(const SimulationPtr& s, std::int64_t frame, std::optional<int> width, std::optional<int> height,
                  const std::optional<std::string>& path)
{
    const render::ExportDef def = exportDefFor(*s, width, height);
    stepTo(*s, frame);
    const BusyGuard busy(*s);
    const render::Camera camera = def.cameraAt(frame);
    const int w = camera.width;
    const int h = camera.height;
    QString error;
    std::vector<float> linear;
    QImage image;
    bool interrupted = false;
    {
        py::gil_scoped_release release;
        const InterruptScope scope;
        render::SplatRenderer renderer(def.render);
        image = renderer.render(render::ParticleView::fromBuffer(s->world->particles()), camera, &error);
        if (!image.isNull())
            linear = renderer.linearFrame();
        // The splatting does not stop part way (one frame is short): Ctrl-C during it discards the
        // frame, so no file is written after it.
        interrupted = base::interruptRequested();
    }
    if (interrupted) {
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        throw py::error_already_set();
    }
    if (image.isNull())
        throw py::value_error(error.toStdString());
    if (path) {
        const QString file = QString::fromStdString(*path);
        const QString suffix = QFileInfo(file).suffix().toLower();
        bool ok = false;
        if (suffix == QLatin1String("png"))
            ok = render::writePng(image, file, &error);
        else if (suffix == QLatin1String("exr"))
            ok = render::writeExr(linear.data(), w, h, file, &error);
        else
            throw py::value_error(QStringLiteral("path: %1: expected a .png or .exr file").arg(file).toStdString());
        if (!ok)
            throw py::value_error(QStringLiteral("%1: %2").arg(file, error).toStdString());
    }
    auto* owned = new std::vector<float>(std::move(linear));
    py::capsule free(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
    return py::array_t<float>({h, w, 4}, owned->data(), free);
}

py::dict diagnostics(const SimulationState& s)
{
    py::dict out;
    out["scene"] = toPy(s.name);
    const std::int64_t step = s.world ? s.world->currentStep() : 0;
    out["frame"] = py::int_(step / s.def.grid.stepsPerFrame());
    out["particles"] = py::int_(s.world ? s.world->particles().size() : 0);
    out["keyframes"] = s.world ? toPython(doc::keyframeStats(s.scene, *s.world)) : py::list();
    return out;
}

py::dict exportFrames(const SimulationPtr& s, const std::string& outDir, std::optional<std::pair<std::int64_t, std::int64_t>> frames,
                      bool png, bool ply, bool exr, bool csv, std::optional<std::pair<int, int>> size,
                      const std::function<void(std::int64_t, std::int64_t, std::int64_t)>& progress)
{
    doc::ExportRequest request;
    request.outputDir = QString::fromStdString(outDir);
    if (frames) {
        checkFrame(*s, frames->first);
        checkFrame(*s, frames->second);
        request.firstFrame = frames->first;
        request.lastFrame = frames->second;
    }
    if (size)
        request.size = QSize(size->first, size->second);
    request.png = png;
    request.ply = ply;
    request.exr = exr;
    request.csv = csv;
    request.videoPath = QString();
    request.threads = s->options.threads;
    request.sceneName = s->name;
    const render::ExportDef def = doc::exportDefOf(s->scene, request);
    if (const QString problem = def.validate(); !problem.isEmpty())
        throw py::value_error(problem.toStdString());
    if (!QDir().mkpath(def.outputDir))
        throw py::value_error(QStringLiteral("out_dir: %1: cannot create the folder").arg(def.outputDir).toStdString());
    const BusyGuard busy(*s);
    // Its own engine from frame 0, so the export is what `keyswarm render` writes whatever this
    // simulation stepped to before.
    render::ExportResult result;
    std::optional<py::error_already_set> callbackError;
    {
        py::gil_scoped_release release;
        const InterruptScope scope;
        render::ExportJob job(def);
        if (progress)
            job.setProgressCallback([&](const render::ExportProgress& p) {
                py::gil_scoped_acquire acquire;
                if (callbackError)
                    return;
                try {
                    progress(p.frame, p.done, p.total);
                } catch (py::error_already_set& e) {
                    callbackError = std::move(e);
                    job.cancel();
                }
            });
        try {
            sim::World world(s->def, s->options);
            const sim::TimeGrid grid = world.def().grid;
            result = job.run([&](std::int64_t frame, render::ParticleView& view, QString*) {
                if (base::interruptRequested())
                    job.cancel();
                world.advanceTo(grid.frameToStep(frame));
                view = render::ParticleView::fromBuffer(world.particles());
                return true;
            });
        } catch (const base::Interrupted&) {
            result.cancelled = true;
        }
    }
    if (callbackError)
        throw std::move(*callbackError);
    if (result.cancelled) {
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        throw py::error_already_set();
    }
    if (!result.ok)
        throw (result.inputRefused ? py::value_error(result.error.toStdString())
                                   : py::value_error(result.error.toStdString()));
    py::dict out;
    out["frames_written"] = result.framesWritten;
    out["seconds"] = result.seconds;
    out["out_dir"] = toPy(def.outputDir);
    return out;
}

} // namespace

py::object simulationOf(const DocumentPtr& doc, int threads)
{
    if (threads < 1 || threads > 256)
        throw py::value_error(QStringLiteral("threads: %1 is not in [1, 256]").arg(threads).toStdString());
    ensureApplication();
    auto s = std::make_shared<SimulationState>();
    s->scene = doc->scene;
    s->baseDir = doc->baseDir;
    s->name = doc->path.isEmpty() ? QStringLiteral("untitled") : QFileInfo(doc->path).fileName();
    s->options.threads = threads;
    s->options.targets = std::make_shared<sim::TargetCache>();
    {
        py::gil_scoped_release release;
        s->def = doc::toSceneDef(s->scene, s->baseDir);
        s->world = std::make_shared<sim::World>(s->def, s->options);
    }
    return py::cast(s);
}

void bindSimulation(py::module_& m)
{
    py::class_<Particles>(m, "Particles",
                          "The particles of one frame. Every attribute array is a read-only view of the "
                          "engine's own buffer (no copy) whose base is this object; positions, velocities "
                          "and colors are N x 3 (N x 4) views of one block each, strided by component.")
        .def_property_readonly("frame", [](const Particles& p) { return p.frame; })
        .def("__len__", [](const Particles& p) { return p.world->particles().size(); })
#define KS_VIEW(name, member)                                                                                      \
    .def_property_readonly(name, [](const py::object& self) {                                                     \
        const sim::ParticleBuffer& b = self.cast<const Particles&>().world->particles();                           \
        return view(self, b.member.data(), b.size());                                                              \
    })
        KS_VIEW("x", x()) KS_VIEW("y", y()) KS_VIEW("z", z())
        KS_VIEW("vx", vx()) KS_VIEW("vy", vy()) KS_VIEW("vz", vz())
        KS_VIEW("r", r()) KS_VIEW("g", g()) KS_VIEW("b", b()) KS_VIEW("a", a())
        KS_VIEW("sizes", sizes) KS_VIEW("age", age)
#undef KS_VIEW
#define KS_ROWS(name, member)                                                                                      \
    .def_property_readonly(name, [](const py::object& self) {                                                     \
        return viewRows(self, self.cast<const Particles&>().world->particles().member);                            \
    })
        KS_ROWS("positions", position) KS_ROWS("velocities", velocity) KS_ROWS("colors", colour)
#undef KS_ROWS
        .def_property_readonly("ids", [](const py::object& self) {
            const sim::ParticleBuffer& b = self.cast<const Particles&>().world->particles();
            return viewIds(self, b.id.data(), b.size());
        })
        .def_property_readonly("groups", [](const py::object& self) {
            const sim::ParticleBuffer& b = self.cast<const Particles&>().world->particles();
            return viewIds(self, b.group.data(), b.size());
        });

    py::class_<SimulationState, SimulationPtr>(m, "Simulation", "The engine running a snapshot of a document.")
        .def("step_to", [](const SimulationPtr& s, std::int64_t frame) { stepTo(*s, frame); }, py::arg("frame"),
             "Steps to the frame (a frame in the past re-simulates from 0). The GIL is released; Ctrl-C "
             "raises KeyboardInterrupt.")
        .def_property_readonly("frame", [](const SimulationPtr& s) -> std::int64_t {
            return s->world ? s->world->currentStep() / s->def.grid.stepsPerFrame() : 0;
        })
        .def_property_readonly("last_frame", [](const SimulationPtr& s) { return s->lastFrame(); })
        .def_property_readonly("fps", [](const SimulationPtr& s) { return s->scene.settings.fps; })
        .def("particles", [](const SimulationPtr& s) {
            if (s->busy)
                throw py::value_error("the simulation is running in another thread");
            if (!s->world)
                stepTo(*s, 0);
            return Particles{s->world, s->world->currentStep() / s->def.grid.stepsPerFrame()};
        }, "The particles of the current frame (views of the engine's buffers).")
        .def("diagnostics", [](const SimulationPtr& s) { return diagnostics(*s); },
             "What `keyswarm render --stats` prints: each keyframe's plausibility and smoothness figures so far.")
        .def("state_hash", [](const SimulationPtr& s) { return s->world ? s->world->stateHash() : 0; })
        .def("render", &render, py::arg("frame"), py::arg("width") = py::none(), py::arg("height") = py::none(),
             py::arg("path") = py::none(),
             "The frame as an H x W x 4 float32 array (premultiplied linear RGBA over the background, what "
             "an EXR frame holds); with path also writes it as .png or .exr.")
        .def("export", &exportFrames, py::arg("out_dir"), py::arg("frames") = py::none(), py::arg("png") = true,
             py::arg("ply") = false, py::arg("exr") = false, py::arg("csv") = false, py::arg("size") = py::none(),
             py::arg("progress") = py::none(),
             "What `keyswarm render` writes, into out_dir; progress(frame, done, total) after each frame.");
}

} // namespace ks::python
