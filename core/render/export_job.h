#pragma once

#include "render/camera.h"
#include "render/camera_motion.h"
#include "render/export_manifest.h"
#include "render/particle_view.h"
#include "render/png_writer.h"
#include "render/render_settings.h"
#include "sim/animation.h"

#include <QString>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace ks::sim {
class World;
}

namespace ks::render {

/// What an export writes and how. Frames are numbered like the timeline; files are named
/// `<prefix><frame, zero padded to at least 4 digits>.<ext>` in `outputDir`.
struct ExportDef
{
    QString outputDir;
    std::int64_t firstFrame = 0; ///< inclusive
    std::int64_t lastFrame = 0;  ///< inclusive
    bool png = true;
    bool ply = false;
    bool csv = false;
    /// Linear half-float RGBA OpenEXR frames, premultiplied (SplatRenderer::linearFrame()).
    bool exr = false;
    /// An OpenVDB fog volume per frame (`density` and `Cd` grids, see encodeVdb).
    bool vdb = false;
    /// The VDB voxel edge in scene units; 0 = one pixel of the camera (defaultVoxelSize).
    double voxelSize = 0.0;
    QString videoPath; ///< .mp4 or .gif preview; empty for none
    /// The soundtrack (issue 28), muxed into an .mp4 (a .gif has no sound) and recorded in the
    /// manifest with or without a video: the file, the frame of the shot at which it starts, and
    /// its gain. The video of frames A..B carries the sound from (A - audioOffsetFrames) / fps
    /// seconds into the file. Empty: a silent video.
    QString audioFile;
    std::int64_t audioOffsetFrames = 0;
    double audioGain = 1.0;
    QString filePrefix = QStringLiteral("frame_");
    /// Digits of the frame number in file names; 0: ExportJob::frameDigits(lastFrame). Farm chunks
    /// name their frames as the whole shot does, so one sequence has one padding.
    int frameDigits = 0;
    Camera camera;
    /// A moving 3D camera (issue 25; camera.view3d is the base and gives the projection); empty:
    /// camera at every frame.
    CameraMotion cameraMotion;
    RenderSettings render;
    /// Animated look (issue 25; times in frames): `render`'s exposure and size multiplier follow
    /// these where set (renderAt).
    std::optional<sim::Animation> exposureCurve;
    std::optional<sim::Animation> sizeMultiplierCurve;
    int pngCompression = kDefaultPngCompression;
    int fps = 30;
    QString ffmpeg = QStringLiteral("ffmpeg");
    bool writeManifest = true;
    /// The manifest's file name in outputDir; a farm chunk writes its own (render/farm_plan.h).
    QString manifestName = QStringLiteral("manifest.json");

    // Plain data for manifest.json.
    QString generator;
    QString sceneName;
    QString sceneHash;
    std::vector<ManifestKeyframe> keyframes;

    /// The camera of `frame`: `camera`, its 3D view following cameraMotion.
    Camera cameraAt(std::int64_t frame) const;
    /// The same at a fractional frame (motion blur's sub-frame instants).
    Camera cameraAtTime(double frame) const;
    /// The look of `frame`: `render` with the animated exposure and size multiplier evaluated at
    /// the frame (clamped at 0 where a Bézier overshoots below it).
    RenderSettings renderAt(std::int64_t frame) const;

    /// The voxel edge the VDB files get: voxelSize, or one camera pixel when it is 0.
    double effectiveVoxelSize() const;

    /// Empty when usable, else a message naming the offending field.
    QString validate() const;
};

/// Progress after a frame landed on disk: `done` of `total` frames are written.
struct ExportProgress
{
    std::int64_t frame = 0; ///< the frame just written
    std::int64_t done = 0;
    std::int64_t total = 0;
    double elapsedSeconds = 0.0;
    double etaSeconds = 0.0; ///< estimate of the time left
};

/// Outcome of ExportJob::run().
struct ExportResult
{
    bool ok = false;
    bool cancelled = false;
    QString error;
    /// The input asked for more than the limits allow (a frame's particles too many voxels for
    /// the VDB's voxel size): a bad request, not a failure of the machine.
    bool inputRefused = false;
    std::int64_t framesWritten = 0;
    double seconds = 0.0;
};

/// Renders and writes a frame range, the one export path the command line and the editor share.
/// The calling thread produces frames (steps the simulation and renders); a second thread encodes
/// PNGs and EXRs, splats VDB volumes, writes PLY/CSV files and feeds the video, so the two overlap. Every file appears whole
/// or not at all (QSaveFile), and manifest.json is rewritten as frames land, so an interrupted
/// export leaves whole frames and a manifest that says where it stopped.
class ExportJob
{
public:
    /// Supplies the particles of `frame`; called once per frame in increasing order. The view
    /// must stay valid until the next call. Return false (with *error set) to abort.
    using FrameSource = std::function<bool(std::int64_t frame, ParticleView& view, QString* error)>;
    using ProgressCallback = std::function<void(const ExportProgress&)>;

    explicit ExportJob(ExportDef def);

    const ExportDef& def() const { return m_def; }
    /// Called on the thread that runs the job once per frame written to disk, in frame order
    /// (done = 1, 2, ...); the last call has done == framesWritten.
    void setProgressCallback(ProgressCallback callback) { m_progress = std::move(callback); }

    /// Asks a running export to stop after the frame in flight. Safe from any thread and from a
    /// signal handler (a lock-free atomic store).
    void cancel() { m_cancelled.store(true, std::memory_order_relaxed); }
    bool isCancelled() const { return m_cancelled.load(std::memory_order_relaxed); }

    /// Runs the export with frames from `source`.
    ExportResult run(const FrameSource& source);
    /// Runs the export stepping `world` to each frame (World::advanceTo(grid.frameToStep(f))).
    ExportResult run(sim::World& world);

    /// File name (no folder) of `frame` with extension `ext`, e.g. "frame_0042.png".
    QString fileName(std::int64_t frame, const char* ext) const;
    /// The padding of an export that ends at `lastFrame`: its digits, at least 4.
    static int frameDigits(std::int64_t lastFrame);

private:
    ExportDef m_def;
    ProgressCallback m_progress;
    std::atomic<bool> m_cancelled{false};
    static_assert(std::atomic<bool>::is_always_lock_free);
};

} // namespace ks::render
