#include "viewport.h"

#include "instance_stream.h"
#include "number_format.h"

#include <QAction>
#include <QCoreApplication>
#include <QFile>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QOpenGLPaintDevice>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QPainter>
#include <QPainterPath>
#include <QStatusTipEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace ks::ui {

namespace {

/// The texture unit the sprite shader reads the instance stream's buffer texture from.
constexpr int kSpriteTextureUnit = 1;

QString shaderSource(const QString& name)
{
    QFile file(QStringLiteral(":/shaders/") + name);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(file.readAll());
}

/// How much the area outside the export frame is darkened (of 255).
constexpr int kOutsideDimAlpha = 110;

bool isAtLeast33(const QSurfaceFormat& format)
{
    // A compatibility profile of 3.3 or later has everything the core path uses.
    return format.renderableType() == QSurfaceFormat::OpenGL && format.version() >= qMakePair(3, 3);
}

} // namespace

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent), m_displayStride(kPaintBudgetMs, kMinSubset)
{
    setFormat(requestedFormat());
    setMinimumSize(160, 120);
    setFocusPolicy(Qt::ClickFocus);
    setToolTip(navigationHint());
    setStatusTip(navigationHint()); // the status bar says it on hover (Qt) and on focus (focusInEvent)
    createViewActions();
    m_settings.background = {0.01f, 0.01f, 0.015f, 1.0f};
    m_overlay = new QLabel(this);
    m_overlay->setObjectName(QStringLiteral("viewportOverlay"));
    m_overlay->setAttribute(Qt::WA_TransparentForMouseEvents);
    m_overlay->setStyleSheet(QStringLiteral("QLabel { background: rgba(0, 0, 0, 150); color: #ebebeb; "
                                            "padding: 3px 6px; font-family: monospace; }"));
    m_overlay->move(8, 8);
    m_fpsClock.start();
    m_finalLook = new FinalLook(this);
    connect(m_finalLook, &FinalLook::changed, this, [this] {
        drawOverlay();
        update();
    });
    connect(this, &QOpenGLWidget::frameSwapped, this, [this] {
        if (m_paintToScreen.isValid()) {
            adaptStride(static_cast<double>(m_paintToScreen.nsecsElapsed()) / 1e6);
            m_paintToScreen.invalidate();
        }
    });
}

Viewport::~Viewport()
{
    if (context()) {
        makeCurrent();
        releaseGl();
        doneCurrent();
    }
}

QSurfaceFormat Viewport::requestedFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(0);
    format.setStencilBufferSize(0);
    return format;
}

bool Viewport::openGl33Available(QString* why)
{
    QOpenGLContext context;
    context.setFormat(requestedFormat());
    if (!context.create()) {
        if (why)
            *why = tr("No OpenGL context could be created on this display.");
        return false;
    }
    const QSurfaceFormat got = context.format();
    if (!isAtLeast33(got)) {
        if (why)
            *why = tr("OpenGL 3.3 is required; this display offers %1.%2.")
                       .arg(got.majorVersion())
                       .arg(got.minorVersion());
        return false;
    }
    return true;
}

void Viewport::setFrame(SpriteFramePtr frame)
{
    m_frame = std::move(frame);
    m_finalLook->setFrame(m_frame);
    if (m_frame && m_frame->frame == m_progressTarget)
        m_progressTarget = -1; // arrived
    drawOverlay();
    update();
}

void Viewport::setDisplayLimit(DisplayLimit limit)
{
    m_displayLimit = limit;
    m_displayStride.reset();
    m_stride = 1;
    if (m_drawEveryAction->isChecked() != (limit == DisplayLimit::AllParticles))
        m_drawEveryAction->setChecked(limit == DisplayLimit::AllParticles);
    drawOverlay();
    update();
}

void Viewport::setPaintBudget(double ms)
{
    m_displayStride = DisplayStride(ms, kMinSubset);
    m_stride = 1;
    drawOverlay();
    update();
}

void Viewport::adaptStride(double paintMs)
{
    if (m_displayLimit != DisplayLimit::Automatic || !m_frame)
        return;
    m_displayStride.observe(m_paintedSprites, paintMs);
    m_displayStride.update(m_frame->sprites.size());
    const std::size_t stride = strideFor(m_frame->sprites.size());
    if (stride == m_stride)
        return;
    m_stride = stride;
    drawOverlay();
    update();
}

std::size_t Viewport::strideFor(std::size_t total) const
{
    std::size_t stride = m_displayLimit == DisplayLimit::Automatic ? m_displayStride.stride() : 1;
    // More sprites than a buffer texture addresses here: every particle cannot be drawn at all.
    const std::size_t capacity = m_stream ? std::max<std::size_t>(m_stream->maxSprites(), 1) : total;
    while ((total + stride - 1) / stride > capacity)
        stride *= 2;
    return stride;
}

void Viewport::setRenderSettings(const render::RenderSettings& settings)
{
    m_settings = settings;
    update();
}

void Viewport::setExportFrame(const QRectF& sceneRect)
{
    m_exportFrame = sceneRect;
    update();
}

void Viewport::setFinalLook(std::optional<render::ExportDef> look)
{
    m_finalLook->setLook(std::move(look));
}

void Viewport::setPlaybackStatus(const PlaybackStatus& status)
{
    m_status = status;
    m_finalLook->setPlaying(status.playing);
    drawOverlay();
    update();
}

void Viewport::setWantedFrame(int frame)
{
    m_wanted = frame;
    drawOverlay();
    update();
}

void Viewport::setSimulationProgress(int reached, int target, int from)
{
    m_progressReached = reached;
    m_progressTarget = target;
    m_progressFrom = from;
    drawOverlay();
    update();
}

bool Viewport::isShowingProgress() const
{
    // Not "shown frame != wanted": after an edit the old frame has the wanted number but shows the
    // old scene. Progress comes before its frame, and setFrame() clears it when the frame arrives.
    return m_wanted >= 0 && m_progressTarget == m_wanted;
}

QString Viewport::overlayText() const
{
    const qsizetype count = m_frame ? static_cast<qsizetype>(m_frame->sprites.size()) : 0;
    QString state;
    if (!m_status.playing)
        state = tr("paused");
    else if (m_status.keepingUp)
        state = tr("playing %1 fps").arg(formatNumber(std::max(m_status.shownFps, 0.0), 0));
    else
        state = (m_status.everyFrame ? tr("playing %1 of %2 fps: slower than real time")
                                     : tr("playing %1 of %2 fps: dropping frames"))
                    .arg(formatNumber(m_status.shownFps, 0), formatFrames(m_status.sceneFps));
    const QString frameText =
        m_frame && m_frame->frame >= 0 ? formatFrames(m_frame->frame) : QStringLiteral("-");
    QString text = tr("%1   %2 particles   frame %3").arg(state, QLocale().toString(count), frameText);
    if (m_stride > 1 && count > 0)
        text += tr("   drawing 1 in %1 (the display is slow)").arg(m_stride);
    if (isShowingProgress())
        text += tr("   simulating frame %1 of %2")
                    .arg(formatFrames(m_progressReached), formatFrames(m_progressTarget));
    if (const QString look = m_finalLook->status(); !look.isEmpty())
        text += QStringLiteral("   ") + look;
    return text;
}

void Viewport::setOverlayVisible(bool visible)
{
    m_overlayVisible = visible;
    m_overlay->setVisible(visible);
    update();
}

void Viewport::fitTo(const QRectF& sceneRect)
{
    m_fitRect = sceneRect;
    m_autoFit = true;
    m_camera.fit(sceneRect, size().isEmpty() ? QSize(640, 360) : size(), 0.0);
    update();
    emit cameraChanged();
}

render::Camera Viewport::renderCamera() const
{
    const qreal dpr = devicePixelRatioF();
    return m_camera.toRenderCamera(
        QSize(static_cast<int>(std::lround(width() * dpr)), static_cast<int>(std::lround(height() * dpr))));
}

void Viewport::createViewActions()
{
    const auto make = [this](const char* name, const QString& text, int key) {
        auto* a = new QAction(text, this);
        a->setObjectName(QString::fromLatin1(name));
        a->setShortcut(QKeySequence(static_cast<int>(Qt::KeypadModifier) | key));
        addAction(a);
        m_viewActions.push_back(a);
        return a;
    };
    connect(make("actionViewFront", tr("F&ront View"), Qt::Key_1), &QAction::triggered, this,
            [this] { setAxisView(AxisView::Front); });
    connect(make("actionViewTop", tr("&Top View"), Qt::Key_7), &QAction::triggered, this,
            [this] { setAxisView(AxisView::Top); });
    connect(make("actionViewSide", tr("&Side View"), Qt::Key_3), &QAction::triggered, this,
            [this] { setAxisView(AxisView::Side); });
    m_perspectiveAction = make("actionViewPerspective", tr("&Perspective"), Qt::Key_5);
    m_perspectiveAction->setCheckable(true);
    connect(m_perspectiveAction, &QAction::toggled, this, &Viewport::setPerspective);
    connect(make("actionFrameParticles", tr("Frame &Particles"), Qt::Key_Period), &QAction::triggered, this,
            &Viewport::frameParticles);
    auto* every = m_drawEveryAction = new QAction(tr("Draw &Every Particle"), this);
    every->setObjectName(QStringLiteral("actionDrawEveryParticle"));
    every->setCheckable(true);
    every->setToolTip(tr("Draw every particle however long it takes; otherwise the viewport draws an even "
                         "subset whenever a paint would take longer than %1 ms (software OpenGL)")
                          .arg(kPaintBudgetMs));
    every->setStatusTip(every->toolTip());
    connect(every, &QAction::toggled, this, [this](bool on) {
        setDisplayLimit(on ? DisplayLimit::AllParticles : DisplayLimit::Automatic);
    });
    addAction(every);
    m_viewActions.push_back(every);
}

void Viewport::setAxisView(AxisView view)
{
    m_camera.setAxisView(view);
    m_autoFit = m_autoFit && m_camera.isFrontOrthographic();
    update();
    emit cameraChanged();
}

void Viewport::setPerspective(bool perspective)
{
    m_camera.setPerspective(perspective);
    m_autoFit = m_autoFit && m_camera.isFrontOrthographic();
    if (m_perspectiveAction->isChecked() != perspective)
        m_perspectiveAction->setChecked(perspective);
    update();
    emit cameraChanged();
}

void Viewport::frameParticles()
{
    if (!m_frame || m_frame->sprites.empty())
        return;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const SpriteInstance& s : m_frame->sprites) {
        const Eigen::Vector3d p(s.x, s.y, s.z);
        const double r = std::abs(s.radius) * m_settings.sizeMultiplier;
        lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
        hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
    }
    frameBox(lo, hi);
}

void Viewport::setGhostMesh(const geometry::Mesh* mesh)
{
    m_ghost.set(mesh);
    update();
}

void Viewport::frameBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
    if (!lo.allFinite() || !hi.allFinite())
        return;
    m_autoFit = false;
    m_camera.frameBox(lo, hi, size().isEmpty() ? QSize(640, 360) : size());
    update();
    emit cameraChanged();
}

void Viewport::initializeGL()
{
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGl();
        doneCurrent();
    });
    const QSurfaceFormat got = context()->format();
    if (!isAtLeast33(got)) {
        m_unavailable = tr("The viewport needs OpenGL 3.3; this display offers %1.%2.\n"
                           "Editing and export still work: export renders on the CPU.")
                            .arg(got.majorVersion())
                            .arg(got.minorVersion());
        return;
    }
    m_gl = context()->extraFunctions();
    if (!buildPrograms())
        return;

    m_stream = std::make_unique<InstanceStream>(context());
    // Core profile draws nothing without a bound VAO, even when, as here, no pass reads vertex
    // attributes: the sprites come from the instance stream's buffer texture by gl_VertexID.
    m_emptyVao = std::make_unique<QOpenGLVertexArrayObject>();
    m_emptyVao->create();
    m_uploaded.reset();
}

bool Viewport::buildPrograms()
{
    const auto build = [this](std::unique_ptr<QOpenGLShaderProgram>& program, const char* vert,
                              const char* frag) {
        program = std::make_unique<QOpenGLShaderProgram>();
        if (program->addShaderFromSourceCode(QOpenGLShader::Vertex,
                                             shaderSource(QString::fromLatin1(vert))) &&
            program->addShaderFromSourceCode(QOpenGLShader::Fragment,
                                             shaderSource(QString::fromLatin1(frag))) &&
            program->link())
            return true;
        m_unavailable = tr("The viewport shaders failed to build:\n%1").arg(program->log());
        program.reset();
        return false;
    };
    return build(m_spriteProgram, "sprite.vert", "sprite.frag") &&
           build(m_resolveProgram, "resolve.vert", "resolve.frag");
}

void Viewport::releaseGl()
{
    m_emptyVao.reset();
    m_stream.reset();
    m_layer.reset();
    m_spriteProgram.reset();
    m_resolveProgram.reset();
    m_uploaded.reset();
    m_gl = nullptr;
}

void Viewport::resizeGL(int, int)
{
    m_displayStride.reset(); // the fixed part of a paint's cost grows with the window
    m_stride = 1;
    if (m_autoFit && m_fitRect.isValid())
        m_camera.fit(m_fitRect, size(), 0.0);
}

QString Viewport::instanceStreamMode() const
{
    if (!m_stream)
        return {};
    return m_stream->mode() == InstanceStream::Mode::PersistentMapped ? QStringLiteral("persistent mapped")
                                                                      : QStringLiteral("orphaned buffers");
}

void Viewport::paintGL()
{
    QElapsedTimer paintClock;
    paintClock.start();
    ++m_framesThisSecond;
    if (m_fpsClock.elapsed() >= 1000) {
        m_fps = m_framesThisSecond * 1000.0 / static_cast<double>(m_fpsClock.restart());
        m_framesThisSecond = 0;
    }
    if (!m_unavailable.isEmpty() || !m_gl) {
        m_overlay->hide();
        drawUnavailable();
        return;
    }
    const render::Camera cam = renderCamera();
    const QSize pixels(cam.width, cam.height);
    if (pixels.isEmpty())
        return;
    m_paintToScreen.start();
    drawSprites(pixels);
    resolve(pixels);
    // A turned view shows the look through its own camera, over the whole viewport.
    const bool turned = !m_camera.isFrontOrthographic();
    m_finalLook->setViewCamera(turned && m_finalLook->enabled() ? std::optional(m_camera.toCamera3D())
                                                                : std::nullopt);
    m_finalLook->setTargetSize(m_finalLook->enabled() ? FinalLook::pictureSize(finalLookTarget().size()) : QSize());
    const QImage finalLook = m_finalLook->image();
    if (!m_exportFrame.isEmpty() || isShowingProgress() || !m_ghost.empty() || !finalLook.isNull()) {
        // On the bound framebuffer, not on the widget: a painter on the widget would be redirected
        // by QWidget::grab() and the frame and progress would be missing from window grabs.
        QOpenGLPaintDevice device(pixels);
        device.setDevicePixelRatio(devicePixelRatioF());
        QPainter painter(&device);
        if (!finalLook.isNull())
            drawFinalLook(painter);
        if (!m_ghost.empty())
            m_ghost.draw(painter, m_camera, size());
        if (!m_exportFrame.isEmpty())
            drawExportFrame(painter);
        if (isShowingProgress())
            drawProgress(painter);
    }
    drawOverlay();
    m_lastPaintMs = static_cast<double>(paintClock.nsecsElapsed()) / 1e6;
}

void Viewport::drawSprites(QSize pixels)
{
    if (!m_layer || m_layer->size() != pixels) {
        QOpenGLFramebufferObjectFormat format;
        format.setInternalTextureFormat(GL_RGBA16F);
        format.setAttachment(QOpenGLFramebufferObject::NoAttachment);
        m_layer = std::make_unique<QOpenGLFramebufferObject>(pixels, format);
    }
    m_layer->bind();
    m_gl->glViewport(0, 0, pixels.width(), pixels.height());
    m_gl->glClearColor(0.f, 0.f, 0.f, 0.f);
    m_gl->glClear(GL_COLOR_BUFFER_BIT);
    m_drawnSprites = 0;
    if (m_frame && !m_frame->sprites.empty()) {
        m_emptyVao->bind();
        uploadSprites();
        m_drawnSprites = m_uploadedCount;
        m_gl->glEnable(GL_BLEND);
        if (m_settings.blend == render::BlendMode::Additive) {
            // colour += c w; coverage += w (1 - coverage), as SplatRenderer::drawBand.
            m_gl->glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);
        } else {
            // Porter-Duff "over" of premultiplied sprites, drawn back to front.
            m_gl->glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        }
        m_spriteProgram->bind();
        setSpriteUniforms(pixels);
        m_spriteProgram->setUniformValue("uSprites", kSpriteTextureUnit);
        m_spriteProgram->setUniformValue("uFirst", m_uploadedFirst);
        m_gl->glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * m_drawnSprites));
        m_stream->drawn();
        m_spriteProgram->release();
        m_emptyVao->release();
        m_gl->glDisable(GL_BLEND);
    }
    m_layer->release();
    m_paintedSprites = m_drawnSprites;
}

void Viewport::uploadSprites()
{
    // Alpha blending draws back to front: the frame comes ordered by z (the front view's depth); a
    // turned view re-sorts it by its own depth.
    const bool inViewOrder =
        m_settings.blend == render::BlendMode::Alpha && (m_camera.yaw() != 0.0 || m_camera.pitch() != 0.0);
    m_stride = strideFor(m_frame->sprites.size());
    const bool current =
        m_uploaded == m_frame && m_uploadedStride == m_stride && m_uploadedInViewOrder == inViewOrder &&
        (!inViewOrder || (m_uploadedYaw == m_camera.yaw() && m_uploadedPitch == m_camera.pitch()));
    if (current)
        return;
    QElapsedTimer clock;
    clock.start();
    const std::vector<SpriteInstance>& all = m_frame->sprites;
    // A subset is every m_stride-th sprite: spread evenly, since neighbours in the frame's order
    // (by id, or by depth) are not neighbours on screen.
    const std::size_t count = (all.size() + m_stride - 1) / m_stride;
    SpriteInstance* out = m_stream->begin(count);
    if (out && inViewOrder) {
        std::vector<SpriteInstance> subset;
        if (m_stride > 1) {
            subset.reserve(count);
            for (std::size_t i = 0; i < all.size(); i += m_stride)
                subset.push_back(all[i]);
        }
        const Eigen::Vector3d back = m_camera.back();
        writeInViewDepthOrder(m_stride > 1 ? subset : all, back.x(), back.y(), back.z(), out);
    } else if (out && m_stride == 1) {
        std::copy(all.begin(), all.end(), out);
    } else if (out) {
        for (std::size_t i = 0, j = 0; i < all.size(); i += m_stride, ++j)
            out[j] = all[i];
    }
    m_uploadedFirst = m_stream->commit(kSpriteTextureUnit);
    m_lastUploadMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    m_uploadedCount = count;
    m_uploaded = m_frame;
    m_uploadedStride = m_stride;
    m_uploadedInViewOrder = inViewOrder;
    m_uploadedYaw = m_camera.yaw();
    m_uploadedPitch = m_camera.pitch();
}

void Viewport::setSpriteUniforms(QSize pixels)
{
    const render::Camera cam = renderCamera();
    const Eigen::Vector3d axes[] = {m_camera.right(), m_camera.up(), m_camera.back()};
    GLfloat rotation[9]; // column-major: the columns are the camera's axes
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            rotation[3 * c + r] = static_cast<GLfloat>(axes[c][r]);
    m_gl->glUniformMatrix3fv(m_spriteProgram->uniformLocation("uRotation"), 1, GL_FALSE, rotation);
    const Eigen::Vector3d& target = m_camera.target();
    m_spriteProgram->setUniformValue("uTarget",
                                     QVector3D(static_cast<float>(target.x()), static_cast<float>(target.y()),
                                               static_cast<float>(target.z())));
    m_spriteProgram->setUniformValue("uViewportPx", QVector2D(pixels.width(), pixels.height()));
    m_spriteProgram->setUniformValue("uPixelsPerUnit", static_cast<float>(cam.pixelsPerUnit()));
    m_spriteProgram->setUniformValue("uPerspective", m_camera.isPerspective());
    m_spriteProgram->setUniformValue("uDistance", static_cast<float>(m_camera.distance()));
    m_spriteProgram->setUniformValue("uFocalPx", static_cast<float>(m_camera.focalPixels(pixels.height())));
    m_spriteProgram->setUniformValue("uNear", static_cast<float>(1e-3 * m_camera.distance()));
    m_spriteProgram->setUniformValue("uSizeMultiplier", m_settings.sizeMultiplier);
    m_spriteProgram->setUniformValue("uMinRadiusPx", m_settings.minRadiusPx);
    m_spriteProgram->setUniformValue("uSoftness", m_settings.softness);
    m_spriteProgram->setUniformValue("uExposure", m_settings.exposure);
}

void Viewport::resolve(QSize pixels)
{
    m_gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    m_gl->glViewport(0, 0, pixels.width(), pixels.height());
    m_gl->glActiveTexture(GL_TEXTURE0);
    m_gl->glBindTexture(GL_TEXTURE_2D, m_layer->texture());
    m_resolveProgram->bind();
    m_resolveProgram->setUniformValue("uLayer", 0);
    const auto& bg = m_settings.background;
    m_resolveProgram->setUniformValue("uBackground", QVector4D(bg[0], bg[1], bg[2], bg[3]));
    m_emptyVao->bind();
    m_gl->glDrawArrays(GL_TRIANGLES, 0, 3);
    m_emptyVao->release();
    m_resolveProgram->release();
    m_gl->glBindTexture(GL_TEXTURE_2D, 0);
}

QRect Viewport::exportFramePixels() const
{
    if (m_exportFrame.isEmpty() || !m_camera.isFrontOrthographic())
        return {};
    const qreal dpr = devicePixelRatioF();
    const QPointF a = m_camera.sceneToWidget(m_exportFrame.topLeft(), size()) * dpr;
    const QPointF b = m_camera.sceneToWidget(m_exportFrame.bottomRight(), size()) * dpr;
    const QRectF frame = QRectF(a, b).normalized();
    return QRect(QPoint(static_cast<int>(std::lround(frame.left())), static_cast<int>(std::lround(frame.top()))),
                 QSize(static_cast<int>(std::lround(frame.width())), static_cast<int>(std::lround(frame.height()))));
}

QRect Viewport::finalLookTarget() const
{
    if (m_camera.isFrontOrthographic())
        return exportFramePixels();
    const render::Camera cam = renderCamera();
    return QRect(0, 0, cam.width, cam.height);
}

QRect Viewport::finalLookRect() const
{
    return m_finalLook->image().isNull() ? QRect() : finalLookTarget();
}

void Viewport::drawFinalLook(QPainter& painter)
{
    const QImage image = m_finalLook->image();
    const QRect pixels = finalLookTarget();
    if (pixels.isEmpty())
        return;
    const qreal dpr = devicePixelRatioF();
    const QRectF target(QPointF(pixels.topLeft()) / dpr, QSizeF(pixels.size()) / dpr);
    if (image.hasAlphaChannel())
        painter.fillRect(target, Qt::black); // a transparent background shows as black, not as the discs under it
    painter.setRenderHint(QPainter::SmoothPixmapTransform, image.size() != pixels.size());
    painter.drawImage(target, image);
}

void Viewport::drawExportFrame(QPainter& painter)
{
    const QColor dim(0, 0, 0, kOutsideDimAlpha);
    const QPen edgePen(QColor(235, 235, 235, 230), 1.0);
    const QPen safePen(QColor(235, 235, 235, 140), 1.0, Qt::DashLine);
    const double inset = (1.0 - kSafeArea) / 2.0;
    QPainterPath outside;
    outside.addRect(QRectF(rect()));
    painter.setBrush(Qt::NoBrush);
    if (m_camera.isFrontOrthographic()) {
        const QPointF a = m_camera.sceneToWidget(m_exportFrame.topLeft(), size());
        const QPointF b = m_camera.sceneToWidget(m_exportFrame.bottomRight(), size());
        const QRectF frame = QRectF(a, b).normalized();
        // Outside the frame: dimmed, as it will not be in the export.
        QPainterPath inside;
        inside.addRect(frame);
        painter.fillPath(outside.subtracted(inside), dim);
        painter.setPen(edgePen);
        painter.drawRect(frame);
        const QRectF safe = frame.adjusted(frame.width() * inset, frame.height() * inset,
                                           -frame.width() * inset, -frame.height() * inset);
        painter.setPen(safePen);
        painter.drawRect(safe);
        return;
    }
    // A turned view: the frame lies in the drawing plane (z = 0) and shows as a quadrilateral; not
    // drawn when part of it is behind a perspective eye.
    const auto outline = [this](const QRectF& scene, QPolygonF* widget) {
        for (const QPointF corner :
             {scene.topLeft(), scene.topRight(), scene.bottomRight(), scene.bottomLeft()}) {
            QPointF pixel;
            if (!m_camera.project({corner.x(), corner.y(), 0.0}, size(), &pixel))
                return false;
            *widget << pixel;
        }
        return true;
    };
    const QRectF safeScene =
        m_exportFrame.adjusted(m_exportFrame.width() * inset, m_exportFrame.height() * inset,
                               -m_exportFrame.width() * inset, -m_exportFrame.height() * inset);
    QPolygonF frame;
    QPolygonF safe;
    if (!outline(m_exportFrame, &frame) || !outline(safeScene, &safe))
        return;
    QPainterPath inside;
    inside.addPolygon(frame);
    inside.closeSubpath();
    painter.fillPath(outside.subtracted(inside), dim);
    painter.setPen(edgePen);
    painter.drawPolygon(frame);
    painter.setPen(safePen);
    painter.drawPolygon(safe);
}

void Viewport::drawProgress(QPainter& painter)
{
    // The old frame stays visible, dimmed, under the bar: context, not a claim.
    painter.fillRect(rect(), QColor(0, 0, 0, 120));
    const double span = std::max(1, m_progressTarget - m_progressFrom);
    const double done = std::clamp((m_progressReached - m_progressFrom) / span, 0.0, 1.0);
    const QRectF bar(width() * 0.2, height() * 0.5 - 4, width() * 0.6, 8);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 60));
    painter.drawRoundedRect(bar, 4, 4);
    painter.setBrush(QColor(90, 160, 240));
    painter.drawRoundedRect(QRectF(bar.left(), bar.top(), bar.width() * done, bar.height()), 4, 4);
    painter.setPen(QColor(235, 235, 235));
    painter.drawText(
        QRectF(bar.left(), bar.top() - 28, bar.width(), 22), Qt::AlignCenter,
        tr("simulating frame %1 of %2").arg(formatFrames(m_progressReached), formatFrames(m_progressTarget)));
}

void Viewport::drawOverlay()
{
    if (!m_overlayVisible)
        return;
    const QString text = overlayText();
    if (m_overlay->text() != text) {
        m_overlay->setText(text);
        m_overlay->adjustSize();
    }
}

void Viewport::drawUnavailable()
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().window());
    painter.setPen(palette().windowText().color());
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                     m_unavailable.isEmpty() ? tr("OpenGL is not available.") : m_unavailable);
}

QString Viewport::navigationHint()
{
    return tr("3D view: middle-drag or Ctrl+left-drag to orbit, drag or Shift+middle-drag to pan, wheel or "
              "Ctrl+right-drag to zoom; numpad 1, 7, 3: front, top, side; numpad 5: perspective");
}

void Viewport::focusInEvent(QFocusEvent* event)
{
    QStatusTipEvent tip(statusTip());
    QCoreApplication::sendEvent(this, &tip);
    QOpenGLWidget::focusInEvent(event);
}

void Viewport::mousePressEvent(QMouseEvent* event)
{
    // Blender's middle and Shift+middle (orbit, pan), the 2D view's plain left-drag pan, and Ctrl
    // with the left / right button (orbit, dolly) for a mouse or touchpad without a middle button.
    // Ctrl, because no common window manager takes Ctrl+drag: Alt+drag moves the window in Openbox,
    // Xfce, KDE and many tiling managers, Super+drag in GNOME. Maya's Alt+left / middle / right
    // still work wherever the window manager lets Alt through.
    const Qt::KeyboardModifiers mods = event->modifiers();
    const bool alt = mods & Qt::AltModifier;
    const bool ctrl = mods & Qt::ControlModifier;
    Drag drag = Drag::None;
    if (event->button() == Qt::LeftButton)
        drag = alt || ctrl ? Drag::Orbit : Drag::Pan;
    else if (event->button() == Qt::MiddleButton)
        drag = alt || (mods & Qt::ShiftModifier) ? Drag::Pan : Drag::Orbit;
    else if (event->button() == Qt::RightButton && (alt || ctrl))
        drag = Drag::Dolly;
    if (drag == Drag::None) {
        QOpenGLWidget::mousePressEvent(event);
        return;
    }
    m_drag = drag;
    m_lastMouse = event->position().toPoint();
    setCursor(drag == Drag::Pan ? Qt::ClosedHandCursor : Qt::SizeAllCursor);
    event->accept();
}

void Viewport::mouseMoveEvent(QMouseEvent* event)
{
    if (m_drag == Drag::None) {
        QOpenGLWidget::mouseMoveEvent(event);
        return;
    }
    const QPoint now = event->position().toPoint();
    const QPoint delta = now - m_lastMouse;
    m_autoFit = false;
    switch (m_drag) {
    case Drag::Pan:
        m_camera.panByPixels(delta, size());
        break;
    case Drag::Orbit:
        m_camera.orbitByPixels(delta, size());
        break;
    case Drag::Dolly: // right or up moves in, toward the target at the view centre
        m_camera.zoomAt(QPointF(width() * 0.5, height() * 0.5), std::exp((delta.x() - delta.y()) * 0.01),
                        size());
        break;
    case Drag::None:
        break;
    }
    m_lastMouse = now;
    update();
    emit cameraChanged();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_drag != Drag::None) {
        m_drag = Drag::None;
        unsetCursor();
        event->accept();
        return;
    }
    QOpenGLWidget::mouseReleaseEvent(event);
}

void Viewport::wheelEvent(QWheelEvent* event)
{
    // 120 units per notch; 1.15x per notch feels neither sluggish nor jumpy.
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0)
        return;
    m_autoFit = false;
    m_camera.zoomAt(event->position(), std::pow(1.15, notches), size());
    update();
    emit cameraChanged();
}

} // namespace ks::ui
