#include "main_window.h"

#include "playback_controller.h"
#include "timeline.h"
#include "viewport.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>

#include <algorithm>
#include <cmath>

namespace ks::ui {

namespace {

/// Timeline lanes for a scene: one per keyframe (travel, hold) and per time-limited force.
QVector<TimelineLane> lanesOf(const sim::SceneDef& def, int frameCount)
{
    QVector<TimelineLane> lanes;
    const auto toFrame = [&](std::int64_t step) {
        return static_cast<int>(std::clamp<double>(std::floor(def.grid.stepToFrame(step)), 0.0, frameCount - 1.0));
    };
    for (const sim::KeyframeDef& k : def.keyframes) {
        TimelineLane lane;
        lane.id = QStringLiteral("keyframe:%1").arg(k.id);
        lane.label = k.name.empty() ? QObject::tr("keyframe %1").arg(k.id) : QString::fromStdString(k.name);
        lane.activation = toFrame(k.activation);
        lane.arrival = toFrame(k.arrival);
        lane.hold = std::max(0, static_cast<int>(k.hold.duration / std::max(1, def.grid.substeps)));
        lanes.push_back(lane);
    }
    for (const sim::ForceDef& f : def.forces) {
        TimelineLane lane;
        lane.id = QStringLiteral("force:%1").arg(f.id);
        lane.label = f.name.empty() ? QObject::tr("force %1").arg(f.id) : QString::fromStdString(f.name);
        lane.kind = TimelineLane::Kind::Force;
        lane.activation = toFrame(f.windowStart);
        lane.arrival = f.windowEnd == sim::kForever ? frameCount - 1 : toFrame(f.windowEnd);
        lanes.push_back(lane);
    }
    return lanes;
}

QString formatBytes(qint64 bytes)
{
    return QLocale().formattedDataSize(bytes, 1, QLocale::DataSizeTraditionalFormat);
}

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("KeyswarmMainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/keyswarm.svg")));
    setDockNestingEnabled(true);
    m_undoStack = new QUndoStack(this);
    m_playback = new PlaybackController(this);
    m_playback->setThreads(2);

    QString why;
    if (Viewport::openGl33Available(&why)) {
        m_viewport = new Viewport(this);
        setCentralWidget(m_viewport);
        connect(m_playback, &PlaybackController::frameShown, m_viewport, &Viewport::setFrame);
    } else {
        m_noGlLabel = new QLabel(tr("The live viewport needs OpenGL 3.3.\n%1\n"
                                    "Editing, the timeline and export still work.")
                                     .arg(why),
                                 this);
        m_noGlLabel->setAlignment(Qt::AlignCenter);
        m_noGlLabel->setWordWrap(true);
        setCentralWidget(m_noGlLabel);
    }

    createActions();
    createDocks();
    createMenus();
    createToolBars();
    createStatusBar();
    restoreLayout();

    connect(m_undoStack, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
    connect(m_playback, &PlaybackController::cacheStatsChanged, this, &MainWindow::showCacheStats);
    connect(m_playback, &PlaybackController::sceneRejected, this,
            [this](const QString& message) { statusBar()->showMessage(tr("Scene refused: %1").arg(message), 8000); });
    updateTitle();
}

MainWindow::~MainWindow() = default;

QAction* MainWindow::action(const QString& name) const
{
    return findChild<QAction*>(name);
}

void MainWindow::createActions()
{
    const auto make = [this](const QString& name, const QString& text, const QKeySequence& key = {},
                             QStyle::StandardPixmap icon = QStyle::SP_CustomBase) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        if (!key.isEmpty())
            a->setShortcut(key);
        if (icon != QStyle::SP_CustomBase)
            a->setIcon(style()->standardIcon(icon));
        addAction(a); // window-wide shortcuts even when a menu is hidden
        return a;
    };

    QAction* quit = make(QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    QAction* undo = m_undoStack->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("actionUndo"));
    undo->setShortcut(QKeySequence::Undo);
    addAction(undo);
    QAction* redo = m_undoStack->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("actionRedo"));
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
    addAction(redo);

    QAction* playPause = make(QStringLiteral("actionPlayPause"), tr("&Play"), QKeySequence(Qt::Key_Space),
                              QStyle::SP_MediaPlay);
    playPause->setCheckable(true);
    connect(playPause, &QAction::triggered, m_playback, &PlaybackController::togglePlay);
    connect(m_playback, &PlaybackController::playingChanged, this, [this, playPause](bool playing) {
        playPause->setChecked(playing);
        playPause->setText(playing ? tr("&Pause") : tr("&Play"));
        playPause->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    QAction* loop = make(QStringLiteral("actionLoop"), tr("&Loop"), QKeySequence(Qt::CTRL | Qt::Key_L));
    loop->setCheckable(true);
    loop->setChecked(m_playback->loops());
    connect(loop, &QAction::toggled, m_playback, &PlaybackController::setLoop);
    connect(make(QStringLiteral("actionStepForward"), tr("Step &Forward"), QKeySequence(Qt::Key_Right),
                 QStyle::SP_MediaSeekForward),
            &QAction::triggered, m_playback, &PlaybackController::stepForward);
    connect(make(QStringLiteral("actionStepBackward"), tr("Step &Backward"), QKeySequence(Qt::Key_Left),
                 QStyle::SP_MediaSeekBackward),
            &QAction::triggered, m_playback, &PlaybackController::stepBackward);
    connect(make(QStringLiteral("actionGoToStart"), tr("Go to &Start"), QKeySequence(Qt::Key_Home),
                 QStyle::SP_MediaSkipBackward),
            &QAction::triggered, m_playback, &PlaybackController::goToStart);
    connect(make(QStringLiteral("actionGoToEnd"), tr("Go to &End"), QKeySequence(Qt::Key_End),
                 QStyle::SP_MediaSkipForward),
            &QAction::triggered, m_playback, &PlaybackController::goToEnd);

    QAction* fit = make(QStringLiteral("actionFitView"), tr("&Fit View"), QKeySequence(Qt::Key_F));
    connect(fit, &QAction::triggered, this, [this] {
        if (m_viewport)
            m_viewport->fitTo(QRectF(-4.0, -2.25, 8.0, 4.5));
    });
    QAction* overlay = make(QStringLiteral("actionOverlay"), tr("Show &Overlay"));
    overlay->setCheckable(true);
    overlay->setChecked(true);
    connect(overlay, &QAction::toggled, this, [this](bool on) {
        if (m_viewport)
            m_viewport->setOverlayVisible(on);
    });
    auto* blendGroup = new QActionGroup(this);
    QAction* additive = make(QStringLiteral("actionBlendAdditive"), tr("&Additive (Smoke)"));
    QAction* alpha = make(QStringLiteral("actionBlendAlpha"), tr("Alpha (&Solid)"));
    for (QAction* a : {additive, alpha}) {
        a->setCheckable(true);
        blendGroup->addAction(a);
    }
    additive->setChecked(true);
    connect(blendGroup, &QActionGroup::triggered, this, [this, alpha](QAction* chosen) {
        const bool solid = chosen == alpha;
        m_playback->setBackToFront(solid);
        if (m_viewport) {
            render::RenderSettings s = m_viewport->renderSettings();
            s.blend = solid ? render::BlendMode::Alpha : render::BlendMode::Additive;
            m_viewport->setRenderSettings(s);
        }
        m_playback->seek(m_playback->currentFrame());
    });
}

void MainWindow::createDocks()
{
    m_timeline = new Timeline(this);
    m_timelineDock = new QDockWidget(tr("Timeline"), this);
    m_timelineDock->setObjectName(QStringLiteral("TimelineDock"));
    m_timelineDock->setWidget(m_timeline);
    addDockWidget(Qt::BottomDockWidgetArea, m_timelineDock);
    connect(m_timeline, &Timeline::currentFrameChanged, m_playback, &PlaybackController::seek);
    connect(m_playback, &PlaybackController::currentFrameChanged, m_timeline, &Timeline::setCurrentFrame);
    connect(m_timeline, &Timeline::playPauseRequested, m_playback, &PlaybackController::togglePlay);

    m_undoView = new QUndoView(m_undoStack, this);
    m_undoView->setEmptyLabel(tr("<original>"));
    m_undoDock = new QDockWidget(tr("Undo History"), this);
    m_undoDock->setObjectName(QStringLiteral("UndoDock"));
    m_undoDock->setWidget(m_undoView);
    addDockWidget(Qt::RightDockWidgetArea, m_undoDock);
    m_undoDock->hide();
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("menuFile"));
    file->addAction(action(QStringLiteral("actionQuit")));

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("menuEdit"));
    edit->addAction(action(QStringLiteral("actionUndo")));
    edit->addAction(action(QStringLiteral("actionRedo")));
    edit->addSeparator();
    QAction* history = m_undoDock->toggleViewAction();
    history->setObjectName(QStringLiteral("actionUndoHistory"));
    history->setText(tr("Undo &History"));
    edit->addAction(history);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->setObjectName(QStringLiteral("menuView"));
    m_viewMenu->addAction(action(QStringLiteral("actionFitView")));
    m_viewMenu->addAction(action(QStringLiteral("actionOverlay")));
    QMenu* blend = m_viewMenu->addMenu(tr("&Blending"));
    blend->addAction(action(QStringLiteral("actionBlendAdditive")));
    blend->addAction(action(QStringLiteral("actionBlendAlpha")));
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(m_timelineDock->toggleViewAction());

    QMenu* play = menuBar()->addMenu(tr("&Playback"));
    play->setObjectName(QStringLiteral("menuPlayback"));
    for (const char* name : {"actionPlayPause", "actionLoop", "actionStepBackward", "actionStepForward",
                             "actionGoToStart", "actionGoToEnd"})
        play->addAction(action(QString::fromLatin1(name)));
}

void MainWindow::createToolBars()
{
    QToolBar* playback = addToolBar(tr("Playback"));
    playback->setObjectName(QStringLiteral("PlaybackToolBar"));
    for (const char* name : {"actionGoToStart", "actionStepBackward", "actionPlayPause", "actionStepForward",
                             "actionGoToEnd", "actionLoop"})
        playback->addAction(action(QString::fromLatin1(name)));
    m_viewMenu->addAction(playback->toggleViewAction());
}

void MainWindow::createStatusBar()
{
    m_latencyLabel = new QLabel(this);
    m_latencyLabel->setToolTip(tr("Time from asking for a frame to seeing it"));
    m_cacheLabel = new QLabel(this);
    m_cacheLabel->setToolTip(tr("Simulation checkpoints: scrubbing re-simulates from the nearest one"));
    m_cacheInterval = new QSpinBox(this);
    m_cacheInterval->setObjectName(QStringLiteral("cacheInterval"));
    m_cacheInterval->setRange(1, 1000);
    m_cacheInterval->setValue(5);
    m_cacheInterval->setPrefix(tr("every "));
    m_cacheInterval->setSuffix(tr(" frames"));
    m_cacheInterval->setToolTip(tr("Checkpoint interval K: smaller scrubs faster and uses more memory"));
    m_cacheBudget = new QSpinBox(this);
    m_cacheBudget->setObjectName(QStringLiteral("cacheBudget"));
    m_cacheBudget->setRange(16, 64 * 1024);
    m_cacheBudget->setSingleStep(64);
    m_cacheBudget->setValue(512);
    m_cacheBudget->setSuffix(tr(" MiB"));
    m_cacheBudget->setToolTip(tr("Memory budget of the checkpoint cache"));
    QSettings settings;
    m_cacheInterval->setValue(settings.value(QStringLiteral("cache/interval"), 5).toInt());
    m_cacheBudget->setValue(settings.value(QStringLiteral("cache/budgetMiB"), 512).toInt());
    connect(m_cacheInterval, &QSpinBox::valueChanged, this, &MainWindow::applyCacheConfig);
    connect(m_cacheBudget, &QSpinBox::valueChanged, this, &MainWindow::applyCacheConfig);
    statusBar()->addPermanentWidget(m_latencyLabel);
    statusBar()->addPermanentWidget(m_cacheLabel);
    statusBar()->addPermanentWidget(m_cacheInterval);
    statusBar()->addPermanentWidget(m_cacheBudget);
    connect(m_playback, &PlaybackController::frameShown, this, [this] {
        m_latencyLabel->setText(tr("frame in %1 ms").arg(m_playback->lastLatencyMs(), 0, 'f', 0));
    });
    applyCacheConfig();
}

void MainWindow::applyCacheConfig()
{
    m_playback->setCacheConfig(m_cacheInterval->value(), qint64(m_cacheBudget->value()) << 20);
    QSettings settings;
    settings.setValue(QStringLiteral("cache/interval"), m_cacheInterval->value());
    settings.setValue(QStringLiteral("cache/budgetMiB"), m_cacheBudget->value());
}

void MainWindow::showCacheStats(const CacheStats& stats)
{
    QString text = tr("cache: %1 checkpoints, %2 of %3")
                       .arg(stats.frames.size())
                       .arg(formatBytes(stats.bytes), formatBytes(stats.budget));
    if (stats.interval != stats.baseInterval)
        text += tr(" (thinned to every %1 frames)").arg(stats.interval);
    m_cacheLabel->setText(text);
    m_timeline->setCachedFrames(stats.frames);
}

void MainWindow::setScene(const sim::SceneDef& def, int frameCount, const QString& displayName)
{
    m_scene = def;
    m_displayName = displayName;
    m_timeline->setFps(def.grid.fps);
    m_timeline->setFrameCount(frameCount);
    m_timeline->setLanes(lanesOf(def, frameCount));
    m_playback->setFrameCount(frameCount);
    m_playback->setScene(def, 0);
    updateTitle();
}

void MainWindow::updateTitle()
{
    const QString name = m_displayName.isEmpty() ? tr("Untitled") : m_displayName;
    setWindowModified(!m_undoStack->isClean());
    setWindowTitle(tr("%1[*] \u2014 Keyswarm").arg(name));
}

void MainWindow::restoreLayout()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::saveLayout() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    saveLayout();
    event->accept();
}

} // namespace ks::ui
