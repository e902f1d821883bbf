#pragma once

#include "render/render_settings.h"
#include "display_stride.h"
#include "final_look.h"
#include "mesh_ghost.h"
#include "sprite_frame.h"
#include "view_camera.h"

#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <memory>

class QOpenGLShaderProgram;
class QOpenGLVertexArrayObject;
class QOpenGLExtraFunctions;
class QOpenGLFramebufferObject;
class QLabel;
class QAction;

namespace ks::ui {

class InstanceStream;

/// What the overlay says about playback.
struct PlaybackStatus
{
    bool playing = false;
    double shownFps = 0.0; ///< frames shown per second over the last second
    int sceneFps = 30;
    bool keepingUp = true; ///< false: frames are dropped to stay in real time, or (everyFrame) shown late
    bool everyFrame = false; ///< PlaybackController::Sync::EveryFrame: a slow simulation plays slow
};

/// The live simulation view: instanced soft sprites on an OpenGL 3.3 core context with the CPU
/// renderer's sprite profile, blending and sRGB resolve (so it shows what an export will contain).
/// The camera orbits (middle-drag, Ctrl+left-drag; Alt+left-drag where the window manager lets it
/// through), pans (left-drag, Shift+ or Alt+middle-drag) and dollies (wheel, Ctrl+ or Alt+right-drag);
/// the status bar says so on hover and focus (navigationHint); its view actions (front, top, side, perspective, frame particles)
/// carry Blender's numpad keys. Over it: the export frame with its safe area, what lies outside it
/// dimmed; an overlay with the playback state ("paused", fps, dropping frames), particle count and
/// frame; and while a far frame is simulated, "simulating frame N of M" with a progress bar over
/// the dimmed old frame, so an old frame never passes for the one asked for. When no 3.3 context
/// can be had it says so in plain words instead of drawing garbage.
class Viewport : public QOpenGLWidget
{
    Q_OBJECT
public:
    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;

    /// The viewport's mouse controls in words: its tooltip, and the status bar's on hover and focus.
    static QString navigationHint();

    /// The surface format the viewport asks for (3.3 core).
    static QSurfaceFormat requestedFormat();
    /// Whether this process can create a 3.3 context at all (probed without a window).
    static bool openGl33Available(QString* why = nullptr);

    /// Show these particles; the frame is shared, not copied.
    void setFrame(SpriteFramePtr frame);
    SpriteFramePtr frame() const { return m_frame; }

    /// The final-look preview (FinalLook): the export's look and camera, drawn over the export
    /// frame by the export's renderer in the front view, and the look through the view's own
    /// camera over the whole viewport in a turned view; empty: none (the GL discs only).
    void setFinalLook(std::optional<render::ExportDef> look);
    const FinalLook& finalLook() const { return *m_finalLook; }
    /// Where the final-look picture is drawn, in framebuffer pixels (y down): the export frame
    /// (front view) or the whole viewport (turned view) while there is a picture to show; empty
    /// when there is none (off, rendering).
    QRect finalLookRect() const;
    /// The look: background, blend mode, softness, exposure, size multiplier, minimum radius.
    void setRenderSettings(const render::RenderSettings& settings);
    const render::RenderSettings& renderSettings() const { return m_settings; }
    void setOverlayVisible(bool visible);
    /// The export frame in scene units (empty: none drawn). The safe area is kSafeArea of it.
    void setExportFrame(const QRectF& sceneRect);
    QRectF exportFrame() const { return m_exportFrame; }
    static constexpr double kSafeArea = 0.9;
    void setPlaybackStatus(const PlaybackStatus& status);
    /// The frame the playhead is on; a shown frame that differs is stale.
    void setWantedFrame(int frame);
    /// Progress of simulating toward `target` (from `from`, now at `reached`).
    void setSimulationProgress(int reached, int target, int from);
    /// Whether the progress of a long simulation toward the wanted frame is being shown (the frame
    /// on screen is not that frame yet).
    bool isShowingProgress() const;
    /// The overlay's text (also what tests read).
    QString overlayText() const;
    bool overlayVisible() const { return m_overlayVisible; }

    ViewCamera& camera() { return m_camera; }
    const ViewCamera& camera() const { return m_camera; }
    /// Frame a scene rectangle (e.g. the document's frame rect).
    void fitTo(const QRectF& sceneRect);
    /// The 2D export camera equivalent to the front orthographic view at the framebuffer's pixel size.
    render::Camera renderCamera() const;
    /// Look along an axis (keeps the target and zoom).
    void setAxisView(AxisView view);
    void setPerspective(bool perspective);
    /// Frame the shown particles (their box, sprite radii included) from the current direction.
    void frameParticles();
    /// Frame the scene box [lo, hi] (a selected item's bounds) from the current direction.
    void frameBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
    /// The selected mesh shape, drawn as a faint wireframe over the particles; nullptr: none.
    void setGhostMesh(const geometry::Mesh* mesh);
    /// Edges of the mesh ghost drawn (0: none).
    std::size_t ghostEdges() const { return m_ghost.edgeCount(); }
    /// Front, top, side, perspective (checkable) and frame particles, with their numpad shortcuts,
    /// and Draw Every Particle (checkable: DisplayLimit::AllParticles);
    /// they work while the viewport's window is active (the main window lists them in its View menu).
    QList<QAction*> viewActions() const { return m_viewActions; }

    /// Empty when GL initialised; otherwise the reason shown in the widget.
    QString unavailableReason() const { return m_unavailable; }
    /// Frames painted per second over the last second (the overlay shows the playback rate).
    double framesPerSecond() const { return m_fps; }
    /// CPU milliseconds the last new frame took to reach GL: written once into the instance
    /// buffer (InstanceStream), re-sorted first for alpha blending in a turned view.
    double lastUploadMs() const { return m_lastUploadMs; }
    /// CPU milliseconds of the last paintGL on the UI thread (upload, draw calls, resolve, overlay).
    double lastPaintMs() const { return m_lastPaintMs; }
    /// How instance data reaches GL: "persistent mapped" or "orphaned buffers" (empty before GL).
    QString instanceStreamMode() const;

    /// How many of a frame's particles are drawn. Automatic (the default) draws every one while a
    /// paint reaches the screen within kPaintBudgetMs (timed from paintGL to frameSwapped: with
    /// software GL the GPU's work is done there, on the UI thread's behalf), and an even subset,
    /// every 2nd, 4th, ... particle (DisplayStride), when it does not, so a display without a GPU
    /// stays responsive. The overlay says when a subset is drawn.
    enum class DisplayLimit
    {
        Automatic,
        AllParticles,
    };
    void setDisplayLimit(DisplayLimit limit);
    /// The automatic limit's budget per paint in milliseconds (kPaintBudgetMs unless set).
    void setPaintBudget(double ms);
    DisplayLimit displayLimit() const { return m_displayLimit; }
    /// Sprites of the shown frame the last paint drew (all of them, or the automatic subset).
    std::size_t drawnSprites() const { return m_drawnSprites; }
    /// The automatic limit draws every displayStride()-th particle (1: all).
    std::size_t displayStride() const { return m_stride; }
    static constexpr double kPaintBudgetMs = 30.0;
    /// The automatic limit never draws fewer sprites than this: a frame of up to kMinSubset
    /// particles is always drawn whole.
    static constexpr std::size_t kMinSubset = 30'000;

signals:
    /// The camera moved (pan, zoom, orbit, axis view, projection).
    void cameraChanged();

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void createViewActions();
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void focusInEvent(QFocusEvent* event) override;

private:
    bool buildPrograms();
    void drawSprites(QSize pixels);
    void uploadSprites();
    void adaptStride(double paintMs);
    std::size_t strideFor(std::size_t total) const;
    void setSpriteUniforms(QSize pixels);
    void resolve(QSize pixels);
    void drawOverlay();
    void drawExportFrame(class QPainter& painter);
    /// The export frame on screen in framebuffer pixels, rounded; empty in a turned view.
    QRect exportFramePixels() const;
    /// Where the final look goes: exportFramePixels() in the front view, the viewport when turned.
    QRect finalLookTarget() const;
    void drawFinalLook(class QPainter& painter);
    void drawProgress(class QPainter& painter);
    void drawUnavailable();
    void releaseGl();

    SpriteFramePtr m_frame;
    SpriteFramePtr m_uploaded;          // the frame currently in the instance buffer
    std::size_t m_uploadedStride = 1;   // every m_uploadedStride-th sprite of it
    std::size_t m_uploadedCount = 0;    // sprites in the instance buffer
    int m_uploadedFirst = 0;            // its first sprite in the instance stream's buffer texture
    bool m_uploadedInViewOrder = false; // re-sorted for a turned view (alpha blending), at these angles
    double m_uploadedYaw = 0.0;
    double m_uploadedPitch = 0.0;
    ViewCamera m_camera;
    render::RenderSettings m_settings;
    bool m_overlayVisible = true;
    QLabel* m_overlay = nullptr; // a child widget: composited over the GL frame by Qt
    QRectF m_fitRect;            // what fitTo() framed; kept framed on resize until the user pans or zooms
    bool m_autoFit = false;

    std::unique_ptr<QOpenGLShaderProgram> m_spriteProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_resolveProgram;
    std::unique_ptr<InstanceStream> m_stream;
    double m_lastUploadMs = 0.0;
    double m_lastPaintMs = 0.0;
    DisplayLimit m_displayLimit = DisplayLimit::Automatic;
    DisplayStride m_displayStride;
    std::size_t m_stride = 1; // the automatic limit's, or larger when the stream cannot hold a frame
    std::size_t m_drawnSprites = 0;
    QElapsedTimer m_paintToScreen;  // from paintGL to the frame on screen (frameSwapped)
    std::size_t m_paintedSprites = 0; // sprites drawn by the paint m_paintToScreen times
    std::unique_ptr<QOpenGLVertexArrayObject> m_emptyVao;
    std::unique_ptr<QOpenGLFramebufferObject> m_layer; // linear premultiplied RGBA16F
    QOpenGLExtraFunctions* m_gl = nullptr;
    QString m_unavailable;
    QRectF m_exportFrame;
    FinalLook* m_finalLook = nullptr;
    MeshGhost m_ghost;
    PlaybackStatus m_status;
    int m_wanted = -1;
    int m_progressReached = -1;
    int m_progressTarget = -1;
    int m_progressFrom = 0;

    enum class Drag
    {
        None,
        Pan,
        Orbit,
        Dolly
    };
    QPoint m_lastMouse;
    Drag m_drag = Drag::None;
    QList<QAction*> m_viewActions;
    QAction* m_perspectiveAction = nullptr;
    QAction* m_drawEveryAction = nullptr;
    QElapsedTimer m_fpsClock;
    int m_framesThisSecond = 0;
    double m_fps = 0.0;
};

} // namespace ks::ui
