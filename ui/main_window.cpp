#include "main_window.h"

#include "action_help.h"
#include "autosave.h"
#include "canvas.h"
#include "document/asset_paths.h"
#include "document/commands/item_commands.h"
#include "document/commands/keyframe_commands.h"
#include "document/commands/camera_key_commands.h"
#include "document/commands/set_camera_command.h"
#include "document/commands/set_field_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/export_request.h"
#include "document/examples.h"
#include "document/fields/force_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "export_dialog.h"
#include "help_menu.h"
#include "inspector.h"
#include "item_actions.h"
#include "item_bounds.h"
#include "import_notice.h"
#include "item_adder.h"
#include "item_selection.h"
#include "number_format.h"
#include "outliner.h"
#include "playback_controller.h"
#include "template_gallery.h"
#include "timeline.h"
#include "timeline_lanes.h"
#include "timeline_keys.h"
#include "timeline_markers.h"
#include "audio_player.h"
#include "soundtrack.h"
#include "status_bar.h"
#include "graph_editor/graph_editor.h"
#include "undo_key_guard.h"
#include "window_layout.h"
#include "undo_gesture.h"
#include "variations_dialog.h"
#include "viewport.h"
#include "wheel_guard.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace ks::ui {

namespace {

constexpr int kMaxRecent = 8;
const QString kFileFilter = QObject::tr("Keyswarm projects (*.keyswarm);;All files (*)");

QString formatBytes(qint64 bytes)
{
    return QLocale().formattedDataSize(bytes, 1, QLocale::DataSizeTraditionalFormat);
}

constexpr double kNewKeyframeTravelFrames = 60.0;
constexpr double kNewKeyframeHoldFrames = 30.0;
/// How long a restored layout must live before it counts as restored (window shown, maximized by
/// the window manager, laid out and painted).
constexpr int kLayoutSettleMs = 1500;

/// The platform's bindings for `key` plus `extra`, each once: a sequence listed twice makes the
/// shortcut ambiguous, and Qt then triggers neither.
QList<QKeySequence> bindingsWith(QKeySequence::StandardKey key, const QList<QKeySequence>& extra)
{
    QList<QKeySequence> out;
    for (const QKeySequence& k : QKeySequence::keyBindings(key) + extra)
        if (!k.isEmpty() && !out.contains(k))
            out.push_back(k);
    return out;
}

/// An autosave's ISO time as the user reads it ("17 December 2026 03:14"), local time.
QString savedAtText(const QString& iso)
{
    const QDateTime t = QDateTime::fromString(iso, Qt::ISODate);
    return t.isValid() ? QLocale().toString(t.toLocalTime(), QLocale::LongFormat)
                       : QObject::tr("an unknown time");
}

/// The look the viewport previews at `frame` (issue 25): the document's, every animated look field
/// evaluated there, as the export evaluates it per frame (ExportDef::renderAt).
render::RenderSettings lookAt(const doc::Scene& scene, double frame)
{
    const doc::Settings& settings = scene.settings;
    if (settings.animations.empty())
        return doc::renderSettingsOf(settings);
    doc::Settings at = settings;
    for (const auto& [key, animation] : settings.animations)
        if (const doc::FieldInfo* field = doc::findField(doc::ItemKind::Settings, QString::fromStdString(key)))
            if (const auto value = doc::fieldValueAt(scene, doc::ItemKind::Settings, 0, *field, frame))
                doc::setField(at, *field, *value);
    return doc::renderSettingsOf(at);
}

} // namespace

MainWindow::MainWindow(const QString& recoveryFolder, QWidget* parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("KeyswarmMainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/keyswarm.svg")));
    setDockNestingEnabled(true);
    setStatusBar(new StatusBar(this)); // before anything holds statusBar(): long messages elided
    WheelGuard::install();
    m_document = new doc::Document(this);
    m_laneGesture = std::make_unique<UndoGesture>(m_document->undoStack());
    m_assetDir = QDir::current();
    m_autosave = new Autosave(m_document, recoveryFolder, this);
    m_autosave->setAssetDir([this] { return m_assetDir; });
    m_playback = new PlaybackController(this);
    m_playback->setThreads(2);

    QString why;
    if (Viewport::openGl33Available(&why)) {
        m_viewport = new Viewport(this);
        setCentralWidget(m_viewport);
        connect(m_playback, &PlaybackController::frameShown, m_viewport, &Viewport::setFrame);
        // The animated look follows the playhead (issue 25).
        connect(m_playback, &PlaybackController::currentFrameChanged, m_viewport, [this] {
            if (!m_document->scene().settings.animations.empty())
                updateLook();
        });
        connectViewportStatus();
    } else {
        m_noGlLabel = new QLabel(tr("The live viewport needs OpenGL 3.3.\n%1\n"
                                    "Editing, the timeline and export still work.")
                                     .arg(why),
                                 this);
        m_noGlLabel->setAlignment(Qt::AlignCenter);
        m_noGlLabel->setWordWrap(true);
        setCentralWidget(m_noGlLabel);
    }

    createDocks();
    createItemEditing();
    createActions();
    createTimelineActions();
    createMenus();
    createToolBars();
    createAddMenu();
    menuBar()->addMenu(new HelpMenu(this));
    createStatusBar();
    describeActions(this); // every menu and toolbar exists now
    restoreLayout();

    connect(m_document, &doc::Document::changed, this, &MainWindow::onDocumentChanged);
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
    connect(m_document->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::sayWhenSceneExtended);
    connect(m_playback, &PlaybackController::cacheStatsChanged, this, &MainWindow::showCacheStats);
    connect(m_playback, &PlaybackController::sceneRejected, this, [this](const QString& message) {
        m_sceneError = message;
        statusBar()->showMessage(tr("Scene refused: %1").arg(message), 8000);
    });
    connect(m_autosave, &Autosave::failed, this, [this](const QString& message) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(message), 8000);
    });
    rebuildSimulation(0);
    updateFinalLook();
    updateTitle();
}

MainWindow::~MainWindow()
{
    m_laneGesture.reset(); // closes an open drag while the undo stack still exists
}

QAction* MainWindow::action(const QString& name) const
{
    return findChild<QAction*>(name);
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
    connect(m_timeline, &Timeline::laneEdited, this, &MainWindow::onLaneEdited);
    connect(m_timeline, &Timeline::addKeyframeRequested, this, &MainWindow::addKeyframeForSelection);
    connect(m_timeline, &Timeline::deleteLaneRequested, this, [this](const TimelineLane& lane) {
        if (const auto item = itemOfLane(lane))
            m_document->undoStack()->push(new doc::RemoveItem(m_document, item->kind, item->id));
    });
    m_timelineMarkers = new TimelineMarkers(m_document, m_timeline, statusBar(), this);
    new TimelineKeys(m_document, m_timeline, statusBar(), this); // move, select, delete, copy, paste keys
    m_soundtrack = new Soundtrack(m_document, m_timeline, m_playback, statusBar(), this);

    m_graphEditor = new GraphEditor(m_document, this);
    m_graphDock = new QDockWidget(tr("Graph Editor"), this);
    m_graphDock->setObjectName(QStringLiteral("GraphEditorDock"));
    m_graphDock->setWidget(m_graphEditor);
    addDockWidget(Qt::BottomDockWidgetArea, m_graphDock);
    tabifyDockWidget(m_timelineDock, m_graphDock);
    m_timelineDock->raise();
    connect(m_graphEditor, &GraphEditor::message, this,
            [this](const QString& text) { statusBar()->showMessage(text, 8000); });
    connect(m_playback, &PlaybackController::currentFrameChanged, m_graphEditor, &GraphEditor::setCurrentFrame);

    m_canvas = new Canvas(m_document, this);
    m_canvasDock = new QDockWidget(tr("Canvas"), this);
    m_canvasDock->setObjectName(QStringLiteral("CanvasDock"));
    m_canvasDock->setWidget(m_canvas);
    addDockWidget(Qt::LeftDockWidgetArea, m_canvasDock);
    connect(m_canvas, &Canvas::editRejected, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    connect(m_canvas, &Canvas::message, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    connect(m_canvas, &Canvas::importNoted, this,
            [this](const QString& file, const QStringList& notes) { showImportNotes(this, file, notes); });

    m_inspector = new Inspector(m_document, this);
    UndoKeyGuard::install(m_inspector);
    m_inspectorDock = new QDockWidget(tr("Inspector"), this);
    m_inspectorDock->setObjectName(QStringLiteral("InspectorDock"));
    m_inspectorDock->setWidget(m_inspector);
    addDockWidget(Qt::RightDockWidgetArea, m_inspectorDock);
    connect(m_playback, &PlaybackController::currentFrameChanged, m_inspector, &Inspector::setCurrentFrame);

    m_undoView = new QUndoView(m_document->undoStack(), this);
    m_undoView->setEmptyLabel(tr("<original>"));
    m_undoDock = new QDockWidget(tr("Undo History"), this);
    m_undoDock->setObjectName(QStringLiteral("UndoDock"));
    m_undoDock->setWidget(m_undoView);
    addDockWidget(Qt::RightDockWidgetArea, m_undoDock);
    tabifyDockWidget(m_inspectorDock, m_undoDock);
    m_inspectorDock->raise();
}

void MainWindow::createItemEditing()
{
    m_selection = new ItemSelection(m_document, this);
    m_itemActions = new ItemActions(m_document, m_selection, this);
    addActions(m_itemActions->windowActions()); // window-wide shortcuts
    connect(m_itemActions, &ItemActions::rejected, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });

    m_outliner = new Outliner(m_document, m_selection, m_itemActions, this);
    m_outlinerDock = new QDockWidget(tr("Outliner"), this);
    m_outlinerDock->setObjectName(QStringLiteral("OutlinerDock"));
    m_outlinerDock->setWidget(m_outliner);
    addDockWidget(Qt::RightDockWidgetArea, m_outlinerDock, Qt::Vertical); // below inspector + history
    connect(m_outliner, &Outliner::rejected, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    connectSelection();
}

void MainWindow::updateMeshGhost()
{
    if (!m_viewport)
        return;
    // The selected mesh shape, or the mesh a selected keyframe forms.
    const doc::Scene& scene = m_document->scene();
    std::optional<std::uint32_t> shapeId;
    if (const auto item = m_selection->current()) {
        if (item->kind == doc::ItemKind::Shape)
            shapeId = item->id;
        else if (const doc::Keyframe* k = item->kind == doc::ItemKind::Keyframe ? scene.findKeyframe(item->id) : nullptr;
                 k && k->target.kind == doc::TargetKind::Shape)
            shapeId = k->target.shape;
    }
    for (std::size_t i = 0; shapeId && i < scene.shapes.size(); ++i) {
        if (scene.shapes[i].id != *shapeId || scene.shapes[i].origin != doc::ShapeOrigin::Mesh)
            continue;
        if (m_ghostShape == scene.shapes[i] && m_ghostDir == m_assetDir.absolutePath())
            return;
        try {
            const doc::ResolvedShape resolved = doc::resolveShape(scene, i, m_assetDir);
            m_viewport->setGhostMesh(resolved.mesh ? &*resolved.mesh : nullptr);
            m_ghostShape = scene.shapes[i];
            m_ghostDir = m_assetDir.absolutePath();
            return;
        } catch (const doc::DocumentError&) {
            break; // a mesh that does not load shows no ghost
        }
    }
    m_viewport->setGhostMesh(nullptr);
    m_ghostShape.reset();
}

void MainWindow::connectSelection()
{
    // Every view reports what the user picked to the one ItemSelection and shows what it holds.
    connect(m_canvas, &Canvas::shapeSelected, this, [this](std::optional<std::uint32_t> id) {
        m_selection->select(id ? std::optional(ItemRef{doc::ItemKind::Shape, *id}) : std::nullopt);
    });
    connect(m_canvas, &Canvas::itemSelected, this, [this](doc::ItemKind kind, std::uint32_t id) {
        m_selection->select(ItemRef{kind, id});
    });
    connect(m_timeline, &Timeline::laneSelected, this, [this](const TimelineLane& lane) {
        if (const auto item = itemOfLane(lane))
            m_selection->select(*item);
    });
    // A timeline row picks the graph editor's curves: a field row's field only, a lane's row all of
    // its item's (the look's or the camera's fields for those lanes).
    connect(m_timeline, &Timeline::rowSelected, this, [this](const TimelineLane& lane, const QString& field) {
        if (lane.isScene()) {
            // The look and camera are the settings': no item selected, the inspector shows them.
            m_selection->select(std::nullopt);
            m_inspector->showItem(doc::ItemKind::Settings, 0);
            m_timeline->setSelectedLane(lane.id);
        }
        if (const auto owner = laneFields(m_document->scene(), lane)) {
            QStringList fields;
            if (!field.isEmpty())
                fields << field;
            else if (lane.isScene())
                for (const doc::FieldInfo* f : owner->fields)
                    fields << QString::fromLatin1(f->key);
            m_graphEditor->showItem(owner->item.kind, owner->item.id, fields);
        }
    });
    connect(m_document, &doc::Document::changed, this, [this] { updateMeshGhost(); });
    connect(m_selection, &ItemSelection::changed, this, [this](std::optional<ItemRef> item) {
        updateMeshGhost();
        const bool onCanvas =
            item && (item->kind == doc::ItemKind::Shape || item->kind == doc::ItemKind::Source ||
                     item->kind == doc::ItemKind::Obstacle);
        // A keyframe or force is not on the canvas: it keeps its shape selected, the one K forms. A
        // cleared selection needs nothing either: the canvas clears its own pick (an empty click, the
        // item removed, a new document) and a removed keyframe must not take the shape with it.
        if (onCanvas) {
            const QSignalBlocker quiet(m_canvas);
            m_canvas->select(Canvas::Selection{item->kind, item->id});
        }
        const bool onTimeline = item && (item->kind == doc::ItemKind::Keyframe || item->kind == doc::ItemKind::Force ||
                                         item->kind == doc::ItemKind::Source);
        m_timeline->setSelectedLane(onTimeline ? std::optional(item->id) : std::nullopt);
        if (item)
            m_inspector->showItem(item->kind, item->id);
        // The graph shows the selected item's curves, the scene's (the look) with none selected.
        if (item)
            m_graphEditor->showItem(item->kind, item->id);
        else
            m_graphEditor->showItem(doc::ItemKind::Settings, 0);
        if (item && item->kind == doc::ItemKind::Keyframe) {
            m_selectedKeyframe = item->id;
            m_canvas->setFocusKeyframe(item->id);
            updateDiagnostics();
        }
    });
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

    connect(make(QStringLiteral("actionNew"), tr("&New"), QKeySequence::New, QStyle::SP_FileIcon),
            &QAction::triggered, this, &MainWindow::newDocument);
    connect(
        make(QStringLiteral("actionOpen"), tr("&Open..."), QKeySequence::Open, QStyle::SP_DialogOpenButton),
        &QAction::triggered, this, &MainWindow::open);
    connect(make(QStringLiteral("actionSave"), tr("&Save"), QKeySequence::Save, QStyle::SP_DialogSaveButton),
            &QAction::triggered, this, &MainWindow::save);
    QAction* saveAsAction = make(QStringLiteral("actionSaveAs"), tr("Save &As..."));
    saveAsAction->setShortcuts(
        bindingsWith(QKeySequence::SaveAs, {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)}));
    connect(saveAsAction, &QAction::triggered, this, &MainWindow::saveAs);
    connect(make(QStringLiteral("actionExport"), tr("&Export..."), QKeySequence(Qt::CTRL | Qt::Key_E)),
            &QAction::triggered, this, &MainWindow::exportFrames);
    connect(make(QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit), &QAction::triggered, this,
            &QWidget::close);
    connect(make(QStringLiteral("actionImportSvg"), tr("Import &SVG...")), &QAction::triggered, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Import SVG"), QString(), tr("SVG (*.svg)"));
        if (!path.isEmpty())
            m_canvas->importFile(doc::ShapeOrigin::Svg, path);
    });
    connect(make(QStringLiteral("actionImportImage"), tr("Import &Image...")), &QAction::triggered, this,
            [this] {
                const QString path = QFileDialog::getOpenFileName(
                    this, tr("Import Image"), QString(), tr("Images (*.png *.jpg *.jpeg *.bmp *.webp)"));
                if (!path.isEmpty())
                    m_canvas->importFile(doc::ShapeOrigin::Image, path);
            });
    connect(make(QStringLiteral("actionImportAudio"), tr("Import &Audio...")), &QAction::triggered, m_soundtrack,
            &Soundtrack::chooseAndImport);
    // A mesh is a 3D target: Add > Keyframe > Position sends particles onto (or into) it.
    connect(make(QStringLiteral("actionImportMesh"), tr("Import &Mesh...")), &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Import Mesh"), QString(),
                                                          tr("Meshes (*.obj *.ply *.stl *.off)"));
        if (!path.isEmpty())
            m_canvas->importFile(doc::ShapeOrigin::Mesh, path);
    });

    QUndoStack* undo = m_document->undoStack();
    QAction* undoAction = undo->createUndoAction(this, tr("&Undo"));
    undoAction->setObjectName(QStringLiteral("actionUndo"));
    undoAction->setShortcut(QKeySequence::Undo);
    addAction(undoAction);
    QAction* redoAction = undo->createRedoAction(this, tr("&Redo"));
    redoAction->setObjectName(QStringLiteral("actionRedo"));
    redoAction->setShortcuts(bindingsWith(QKeySequence::Redo, {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z),
                                                               QKeySequence(Qt::CTRL | Qt::Key_Y)}));
    addAction(redoAction);

    QAction* playPause = make(QStringLiteral("actionPlayPause"), tr("&Play"), QKeySequence(Qt::Key_Space),
                              QStyle::SP_MediaPlay);
    playPause->setCheckable(true);
    connect(playPause, &QAction::triggered, m_playback, &PlaybackController::togglePlay);
    connect(m_playback, &PlaybackController::playingChanged, this, [this, playPause](bool playing) {
        playPause->setChecked(playing);
        playPause->setText(playing ? tr("&Pause") : tr("&Play"));
        playPause->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    });
    QAction* loop = make(QStringLiteral("actionLoop"), tr("&Loop"), QKeySequence(Qt::CTRL | Qt::Key_L),
                         QStyle::SP_BrowserReload);
    loop->setCheckable(true);
    loop->setChecked(m_playback->loops());
    connect(loop, &QAction::toggled, m_playback, &PlaybackController::setLoop);
    QAction* everyFrame = make(QStringLiteral("actionPlayEveryFrame"), tr("Play &Every Frame"));
    everyFrame->setCheckable(true);
    everyFrame->setToolTip(tr("Show every frame, slower than real time when the simulation cannot keep up; "
                              "off: keep real time by skipping frames"));
    connect(everyFrame, &QAction::toggled, m_playback, [this](bool on) {
        m_playback->setSync(on ? PlaybackController::Sync::EveryFrame : PlaybackController::Sync::RealTime);
    });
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
    connect(make(QStringLiteral("actionAddKeyframe"), tr("Add &Keyframe"), QKeySequence(Qt::Key_K)),
            &QAction::triggered, this, [this] { addKeyframeForSelection(m_playback->currentFrame()); });

    QAction* fit = make(QStringLiteral("actionFitView"), tr("&Frame Selected / Fit View"), QKeySequence(Qt::Key_F));
    fit->setToolTip(tr("Frames the selected item in the viewport; with nothing selected, the export frame "
                       "(a turned view: the particles)"));
    connect(fit, &QAction::triggered, this, [this] {
        if (const auto item = m_selection->current(); item && m_viewport)
            if (const auto box = itemBounds(m_document->scene(), *item, m_assetDir)) {
                m_viewport->frameBox((*box)[0], (*box)[1]);
                return;
            }
        if (m_viewport && !m_viewport->camera().isFrontOrthographic()) {
            // A turned or perspective view frames what it shows in 3D: the particles.
            m_viewport->frameParticles();
            m_canvas->fitFrame();
            return;
        }
        const doc::Settings& s = m_document->scene().settings;
        const double w = s.viewHeight * s.width / std::max(1, s.height);
        if (m_viewport)
            m_viewport->fitTo(
                QRectF(s.viewCenterX - w / 2, s.viewCenterY - s.viewHeight / 2, w, s.viewHeight));
        m_canvas->fitFrame();
    });
    connect(make(QStringLiteral("actionUseViewAsCamera"), tr("&Use This View as the Render Camera")),
            &QAction::triggered, this, [this] {
                if (!m_viewport)
                    return;
                try {
                    m_document->undoStack()->push(
                        new doc::SetCamera(m_document, m_viewport->camera().toCamera3D()));
                    if (!doc::settings_fields::cameraMotionOf(m_document->scene().settings).empty())
                        statusBar()->showMessage(tr("The camera has keys, which decide where it is at each frame: "
                                                    "use Key Camera at Current Frame to change them"),
                                                 8000);
                } catch (const doc::DocumentError& e) {
                    showError(tr("Cannot use this view as the render camera"),
                              doc::describeError(m_document->scene(), e));
                }
            });
    connect(make(QStringLiteral("actionSetCameraKey"), tr("Key &Camera at Current Frame")),
            &QAction::triggered, this, [this] {
                if (!m_viewport)
                    return;
                try {
                    m_document->undoStack()->push(doc::ChangeCameraKeys::setKey(
                        m_document, m_viewport->camera().toCamera3D(), m_playback->currentFrame()));
                } catch (const doc::DocumentError& e) {
                    showError(tr("Cannot set a camera key here"), doc::describeError(m_document->scene(), e));
                }
            });
    connect(make(QStringLiteral("actionRemoveCameraKey"), tr("Remove Camera &Key at Current Frame")),
            &QAction::triggered, this, [this] {
                const int frame = m_playback->currentFrame();
                try {
                    if (QUndoCommand* command = doc::ChangeCameraKeys::removeKey(m_document, frame))
                        m_document->undoStack()->push(command);
                    else
                        statusBar()->showMessage(tr("No camera key at frame %1").arg(frame), 4000);
                } catch (const doc::DocumentError& e) {
                    showError(tr("Cannot remove the camera key"), doc::describeError(m_document->scene(), e));
                }
            });
    QAction* overlay = make(QStringLiteral("actionOverlay"), tr("Show &Overlay"));
    overlay->setCheckable(true);
    overlay->setChecked(true);
    connect(overlay, &QAction::toggled, this, [this](bool on) {
        if (m_viewport)
            m_viewport->setOverlayVisible(on);
    });
    QAction* finalLook = make(QStringLiteral("actionPreviewFinalLook"), tr("Preview &Final Look"));
    finalLook->setCheckable(true);
    finalLook->setChecked(true);
    connect(finalLook, &QAction::toggled, this, &MainWindow::updateFinalLook);
    QAction* gizmos = make(QStringLiteral("actionLightGizmos"), tr("&Light Gizmos"));
    gizmos->setCheckable(true);
    gizmos->setChecked(true);
    connect(gizmos, &QAction::toggled, this, [this](bool on) { m_canvas->setLightGizmosVisible(on); });
    QAction* destinations =
        make(QStringLiteral("actionShowDestinations"), tr("Show &Destinations"), QKeySequence(Qt::Key_D));
    destinations->setCheckable(true);
    connect(destinations, &QAction::toggled, this, [this](bool on) {
        m_canvas->setDestinationsVisible(on);
        m_playback->setFocusKeyframe(on && m_selectedKeyframe ? *m_selectedKeyframe : 0);
    });
    connect(m_playback, &PlaybackController::frameShown, this, [this](const SpriteFramePtr& frame) {
        if (frame && m_canvas->destinationsVisible())
            m_canvas->setDestinations(frame->focusFrom, frame->focusTo);
        updateDiagnostics();
    });

    auto* tools = new QActionGroup(this);
    const auto tool = [&](const char* name, const QString& text, QKeySequence key, Canvas::Tool t) {
        QAction* a = make(QString::fromLatin1(name), text, key);
        a->setCheckable(true);
        tools->addAction(a);
        connect(a, &QAction::triggered, this, [this, t] { m_canvas->setTool(t); });
        // The canvas changes tool by itself too (back to Select after a one-shot tool, Escape).
        connect(m_canvas, &Canvas::toolChanged, a, [a, t](Canvas::Tool now) {
            if (now == t)
                a->setChecked(true);
        });
        return a;
    };
    tool("actionToolSelect", tr("Se&lect"), QKeySequence(Qt::Key_V), Canvas::Tool::Select)->setChecked(true);
    tool("actionToolPolygon", tr("&Polygon"), QKeySequence(Qt::Key_P), Canvas::Tool::Polygon);
    tool("actionToolPen", tr("Pe&n"), QKeySequence(Qt::Key_N), Canvas::Tool::Pen);
    tool("actionToolNodes", tr("E&dit Nodes"), QKeySequence(Qt::Key_A), Canvas::Tool::Nodes);
    tool("actionToolFreehand", tr("&Freehand"), QKeySequence(Qt::Key_F6), Canvas::Tool::Freehand);
    QAction* snap = make(QStringLiteral("actionSnap"), tr("S&nap"), QKeySequence(Qt::Key_G));
    snap->setCheckable(true);
    connect(snap, &QAction::toggled, this, [this](bool on) { m_canvas->setSnapping(on); });
    tool("actionToolRectangle", tr("&Rectangle"), QKeySequence(Qt::Key_R), Canvas::Tool::Rectangle);
    tool("actionToolEllipse", tr("&Ellipse"), QKeySequence(Qt::Key_E), Canvas::Tool::Ellipse);
    tool("actionToolText", tr("&Text"), QKeySequence(Qt::Key_T), Canvas::Tool::Text);
    tool("actionToolObstacle", tr("&Obstacle Circle"), QKeySequence(Qt::Key_O), Canvas::Tool::Obstacle);
    tool("actionToolSourceBall", tr("Draw &Ball Source"), QKeySequence(Qt::Key_B), Canvas::Tool::SourceBall);
    tool("actionToolSourceBox", tr("Draw Bo&x Source"), QKeySequence(Qt::Key_X), Canvas::Tool::SourceBox);

    connect(make(QStringLiteral("actionSourceFromShape"), tr("New &Source from Shape")), &QAction::triggered,
            this, [this] { m_canvas->addSourceFromSelectedShape(); });
    connect(make(QStringLiteral("actionDensityAreaFromShape"), tr("&Density Area from Shape")),
            &QAction::triggered, this, [this] {
                if (!m_selectedKeyframe) {
                    statusBar()->showMessage(tr("Select a density keyframe on the timeline first."), 6000);
                    return;
                }
                m_canvas->addDensityAreaFromSelectedShape(*m_selectedKeyframe);
            });
    connect(make(QStringLiteral("actionObstacleFromShape"), tr("Make Shape an O&bstacle")),
            &QAction::triggered, this, [this] { m_canvas->addObstacleFromSelectedShape(); });
}

void MainWindow::connectViewportStatus()
{
    connect(m_playback, &PlaybackController::playbackStatusChanged, m_viewport, [this] {
        PlaybackStatus status;
        status.playing = m_playback->isPlaying();
        status.shownFps = m_playback->shownFps();
        status.sceneFps = m_playback->fps();
        status.keepingUp = m_playback->keepingUp();
        status.everyFrame = m_playback->sync() == PlaybackController::Sync::EveryFrame;
        m_viewport->setPlaybackStatus(status);
    });
    connect(m_playback, &PlaybackController::currentFrameChanged, m_viewport, &Viewport::setWantedFrame);
    connect(m_playback, &PlaybackController::simulating, m_viewport, &Viewport::setSimulationProgress);
    m_viewport->setWantedFrame(m_playback->currentFrame());
}

void MainWindow::createTimelineActions()
{
    const auto make = [this](const char* name, const QString& text, const QKeySequence& key) {
        auto* a = new QAction(text, this);
        a->setObjectName(QString::fromLatin1(name));
        a->setShortcut(key);
        addAction(a);
        return a;
    };
    connect(make("actionPreviousKey", tr("Pre&vious Keyframe"), QKeySequence(Qt::CTRL | Qt::Key_Left)),
            &QAction::triggered, m_timeline, &Timeline::goToPreviousKey);
    connect(make("actionNextKey", tr("Ne&xt Keyframe"), QKeySequence(Qt::CTRL | Qt::Key_Right)),
            &QAction::triggered, m_timeline, &Timeline::goToNextKey);
    connect(make("actionSetIn", tr("Set &In Point"), QKeySequence(Qt::Key_BracketLeft)), &QAction::triggered,
            m_timeline, &Timeline::setInAtCurrent);
    connect(make("actionSetOut", tr("Set O&ut Point"), QKeySequence(Qt::Key_BracketRight)),
            &QAction::triggered, m_timeline, &Timeline::setOutAtCurrent);
    connect(make("actionClearRange", tr("&Clear Play Range"), QKeySequence(Qt::ALT | Qt::Key_BracketLeft)),
            &QAction::triggered, m_timeline, &Timeline::clearPlayRange);
    connect(m_timeline, &Timeline::playRangeChanged, m_playback, &PlaybackController::setPlayRange);
    connect(make("actionAddMarker", tr("Add &Marker"), QKeySequence(Qt::Key_M)), &QAction::triggered,
            m_timelineMarkers, &TimelineMarkers::addAtPlayhead);
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(action(QStringLiteral("actionNew")));
    file->addAction(action(QStringLiteral("actionOpen")));
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    QMenu* examples = file->addMenu(tr("Open E&xample"));
    for (const QString& name : doc::exampleNames())
        examples->addAction(name, this, [this, name] {
            if (maybeSave() && openExample(name))
                m_playback->play();
        })->setStatusTip(tr("Opens the bundled example \u201c%1\u201d; Save As keeps a copy of it").arg(name));
    file->addSeparator();
    file->addAction(action(QStringLiteral("actionSave")));
    file->addAction(action(QStringLiteral("actionSaveAs")));
    file->addSeparator();
    file->addAction(action(QStringLiteral("actionImportSvg")));
    file->addAction(action(QStringLiteral("actionImportImage")));
    file->addAction(action(QStringLiteral("actionImportMesh")));
    file->addAction(action(QStringLiteral("actionImportAudio")));
    file->addAction(action(QStringLiteral("actionExport")));
    file->addSeparator();
    file->addAction(action(QStringLiteral("actionQuit")));
    updateRecentMenu();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(action(QStringLiteral("actionUndo")));
    edit->addAction(action(QStringLiteral("actionRedo")));
    edit->addSeparator();
    QAction* history = m_undoDock->toggleViewAction();
    history->setObjectName(QStringLiteral("actionUndoHistory"));
    history->setText(tr("Undo &History"));
    edit->addAction(history);
    edit->addSeparator();
    for (const char* name : {"actionCut", "actionCopy", "actionPaste", "actionDuplicate", "actionDelete"})
        edit->addAction(action(QString::fromLatin1(name)));
    edit->addSeparator();
    for (const char* name : {"actionMoveUp", "actionMoveDown"})
        edit->addAction(action(QString::fromLatin1(name)));
    edit->addSeparator();
    QAction* variations = edit->addAction(tr("&Variations..."), this, [this] {
        std::optional<std::pair<doc::ItemKind, std::uint32_t>> selected;
        if (const std::optional<ItemRef> item = m_selection->current())
            selected = std::pair{item->kind, item->id};
        VariationsDialog dialog(m_document, m_assetDir, this, selected);
        dialog.exec();
    });
    variations->setObjectName(QStringLiteral("actionVariations"));
    variations->setStatusTip(tr("Simulate combinations of field values, ranked by plausibility, smoothness or "
                                "travel, and apply one"));

    QMenu* draw = menuBar()->addMenu(tr("&Draw"));
    for (const char* name :
         {"actionToolSelect", "actionToolPolygon", "actionToolPen", "actionToolNodes", "actionToolRectangle",
          "actionToolEllipse", "actionToolText", "actionToolObstacle", "actionToolSourceBall", "actionToolSourceBox"})
        draw->addAction(action(QString::fromLatin1(name)));
    for (const char* name : {"actionToolFreehand", "actionSnap"})
        draw->addAction(action(QString::fromLatin1(name)));
    draw->addSeparator();
    draw->addAction(action(QStringLiteral("actionAddKeyframe")));
    for (const char* name :
         {"actionSourceFromShape", "actionDensityAreaFromShape", "actionObstacleFromShape"})
        draw->addAction(action(QString::fromLatin1(name)));

    // Path: Boolean operations and Object to Path (the canvas's actions, also its right-click menu).
    QMenu* pathMenu = menuBar()->addMenu(tr("Pat&h"));
    pathMenu->setObjectName(QStringLiteral("menuPath"));
    pathMenu->addActions(m_canvas->pathActions());
    pathMenu->addSeparator();
    QMenu* alignMenu = pathMenu->addMenu(tr("&Align and Distribute"));
    alignMenu->setObjectName(QStringLiteral("menuAlign"));
    alignMenu->addActions(m_canvas->alignActions());
    addActions(m_canvas->pathActions()); // window-wide shortcuts even when the menu bar is hidden

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addAction(action(QStringLiteral("actionFitView")));
    if (m_viewport) {
        m_viewMenu->addActions(m_viewport->viewActions());
        m_viewMenu->addAction(action(QStringLiteral("actionUseViewAsCamera")));
        m_viewMenu->addAction(action(QStringLiteral("actionSetCameraKey")));
        m_viewMenu->addAction(action(QStringLiteral("actionRemoveCameraKey")));
        m_viewMenu->addSeparator();
    }
    m_viewMenu->addAction(action(QStringLiteral("actionOverlay")));
    m_viewMenu->addAction(action(QStringLiteral("actionPreviewFinalLook")));
    m_viewMenu->addAction(action(QStringLiteral("actionShowDestinations")));
    m_viewMenu->addAction(action(QStringLiteral("actionLightGizmos")));
    m_viewMenu->addSeparator();
    for (QDockWidget* dock : {m_canvasDock, m_timelineDock, m_graphDock, m_inspectorDock, m_outlinerDock})
        m_viewMenu->addAction(dock->toggleViewAction());

    QMenu* play = menuBar()->addMenu(tr("&Playback"));
    for (const char* name : {"actionPlayPause", "actionLoop", "actionPlayEveryFrame", "actionStepBackward",
                             "actionStepForward", "actionGoToStart", "actionGoToEnd", "actionPreviousKey", "actionNextKey"})
        play->addAction(action(QString::fromLatin1(name)));
    play->addSeparator();
    for (const char* name : {"actionSetIn", "actionSetOut", "actionClearRange", "actionAddMarker"})
        play->addAction(action(QString::fromLatin1(name)));

    QMenu* sound = menuBar()->addMenu(tr("&Sound"));
    sound->addAction(action(QStringLiteral("actionImportAudio")));
    sound->addSeparator();
    sound->addAction(m_soundtrack->markersFromOnsetsAction());
    sound->addAction(m_soundtrack->markersFromBeatsAction());
}

void MainWindow::createToolBars()
{
    QToolBar* fileBar = addToolBar(tr("File"));
    fileBar->setObjectName(QStringLiteral("FileToolBar"));
    for (const char* name : {"actionNew", "actionOpen", "actionSave"})
        fileBar->addAction(action(QString::fromLatin1(name)));

    QToolBar* playback = addToolBar(tr("Playback"));
    playback->setObjectName(QStringLiteral("PlaybackToolBar"));
    for (const char* name : {"actionGoToStart", "actionStepBackward", "actionPlayPause", "actionStepForward",
                             "actionGoToEnd", "actionLoop", "actionAddKeyframe"})
        playback->addAction(action(QString::fromLatin1(name)));
    playback->addWidget(m_soundtrack->player()->controls(playback)); // mute and monitor volume

    QToolBar* drawBar = addToolBar(tr("Draw"));
    drawBar->setObjectName(QStringLiteral("DrawToolBar"));
    for (const char* name :
         {"actionToolSelect", "actionToolPolygon", "actionToolPen", "actionToolNodes", "actionToolRectangle",
          "actionToolEllipse", "actionToolText", "actionToolObstacle", "actionToolSourceBall", "actionToolSourceBox"})
        drawBar->addAction(action(QString::fromLatin1(name)));
    // Short on the toolbar, so the row fits 1280 px; whole in the Draw menu and the tooltips. The
    // menu says "Draw Ball Source" (Add > Source > Add Ball Source is the other way to add one).
    action(QStringLiteral("actionToolSourceBall"))->setIconText(tr("Ball Source"));
    action(QStringLiteral("actionToolSourceBox"))->setIconText(tr("Box Source"));
    action(QStringLiteral("actionToolObstacle"))->setIconText(tr("Obstacle"));
    action(QStringLiteral("actionToolNodes"))->setIconText(tr("Nodes"));
    auto* text = new QLineEdit(QStringLiteral("Howdy"), drawBar);
    text->setObjectName(QStringLiteral("textToolText"));
    text->setMaximumWidth(90);
    text->setToolTip(tr("Text tool: the string"));
    auto* family = new QFontComboBox(drawBar);
    family->setObjectName(QStringLiteral("textToolFamily"));
    family->setCurrentFont(QFont(QStringLiteral("DejaVu Sans")));
    family->setToolTip(tr("Text tool: font family"));
    family->setMaximumWidth(130);
    auto* size = new QDoubleSpinBox(drawBar);
    size->setObjectName(QStringLiteral("textToolSize"));
    size->setRange(0.01, 1000.0);
    size->setDecimals(2);
    size->setValue(0.6);
    size->setSuffix(tr(" u"));
    size->setToolTip(tr("Text tool: height in scene units"));
    drawBar->addWidget(text);
    drawBar->addWidget(family);
    drawBar->addWidget(size);
    // The freehand tool and its stroke width, the rectangle's corner radius, snapping.
    drawBar->addAction(action(QStringLiteral("actionToolFreehand")));
    auto* strokeWidth = new QDoubleSpinBox(drawBar);
    strokeWidth->setObjectName(QStringLiteral("freehandWidth"));
    strokeWidth->setRange(0.001, 100.0);
    strokeWidth->setDecimals(3);
    strokeWidth->setSingleStep(0.01);
    strokeWidth->setValue(m_canvas->freehandOptions().width);
    strokeWidth->setSuffix(tr(" u"));
    strokeWidth->setToolTip(tr("Freehand tool: width of an open stroke in scene units (a stroke that ends at its "
                               "start, or is released with Shift, is a closed region)"));
    drawBar->addWidget(strokeWidth);
    connect(strokeWidth, &QDoubleSpinBox::valueChanged, this, [this](double w) {
        FreehandOptions o = m_canvas->freehandOptions();
        o.width = w;
        m_canvas->setFreehandOptions(o);
    });
    auto* radius = new QDoubleSpinBox(drawBar);
    radius->setObjectName(QStringLiteral("rectangleRadius"));
    radius->setRange(0.0, 100.0);
    radius->setDecimals(3);
    radius->setSingleStep(0.01);
    radius->setSuffix(tr(" u"));
    radius->setToolTip(tr("Rectangle tool: corner radius in scene units (0: square corners)"));
    drawBar->addWidget(radius);
    connect(radius, &QDoubleSpinBox::valueChanged, this, [this](double r) { m_canvas->setCornerRadius(r); });
    drawBar->addAction(action(QStringLiteral("actionSnap")));
    const auto apply = [this, text, family, size] {
        m_canvas->setTextOptions(text->text(), family->currentFont().family(), size->value());
    };
    connect(text, &QLineEdit::textChanged, this, apply);
    connect(family, &QFontComboBox::currentFontChanged, this, apply);
    connect(size, &QDoubleSpinBox::valueChanged, this, apply);
    apply();
    for (QToolBar* bar : {fileBar, playback, drawBar})
        m_viewMenu->addAction(bar->toggleViewAction());
}

void MainWindow::createStatusBar()
{
    m_latencyLabel = new QLabel(this);
    m_latencyLabel->setObjectName(QStringLiteral("latencyLabel"));
    m_latencyLabel->setToolTip(tr("Time from asking for a frame to seeing it"));
    m_cacheLabel = new QLabel(this);
    m_cacheLabel->setObjectName(QStringLiteral("cacheLabel"));
    m_cacheLabel->setToolTip(tr("Simulation checkpoints: scrubbing re-simulates from the nearest one"));
    m_cacheInterval = new QSpinBox(this);
    m_cacheInterval->setObjectName(QStringLiteral("cacheInterval"));
    m_cacheInterval->setRange(1, 1000);
    m_cacheInterval->setPrefix(tr("every "));
    m_cacheInterval->setSuffix(tr(" frames"));
    m_cacheInterval->setToolTip(tr("Checkpoint interval K: smaller scrubs faster and uses more memory"));
    m_cacheBudget = new QSpinBox(this);
    m_cacheBudget->setObjectName(QStringLiteral("cacheBudget"));
    m_cacheBudget->setRange(16, 64 * 1024);
    m_cacheBudget->setSingleStep(64);
    m_cacheBudget->setSuffix(tr(" MiB"));
    m_cacheBudget->setToolTip(tr("Memory budget of the checkpoint cache"));
    QSettings settings;
    m_cacheInterval->setValue(settings.value(QStringLiteral("cache/interval"), 5).toInt());
    m_cacheBudget->setValue(settings.value(QStringLiteral("cache/budgetMiB"), 512).toInt());
    connect(m_cacheInterval, &QSpinBox::valueChanged, this, &MainWindow::applyCacheConfig);
    connect(m_cacheBudget, &QSpinBox::valueChanged, this, &MainWindow::applyCacheConfig);
    createPlaybackLabel();
    statusBar()->addPermanentWidget(m_latencyLabel);
    statusBar()->addPermanentWidget(m_cacheLabel);
    statusBar()->addPermanentWidget(m_cacheInterval);
    statusBar()->addPermanentWidget(m_cacheBudget);
    // A long message first hides the checkpoint settings, then the latency, then the cache figures.
    static_cast<StatusBar*>(statusBar())->setFoldOrder({m_cacheInterval, m_cacheBudget, m_latencyLabel, m_cacheLabel});
    connect(m_playback, &PlaybackController::frameShown, this, [this] {
        m_latencyLabel->setText(tr("frame in %1 ms").arg(m_playback->lastLatencyMs(), 0, 'f', 0));
    });
    applyCacheConfig();
}

void MainWindow::createPlaybackLabel()
{
    // The viewport overlay says it too; this one is there with or without GL.
    m_playbackLabel = new QLabel(this);
    m_playbackLabel->setObjectName(QStringLiteral("playbackLabel"));
    m_playbackLabel->setToolTip(tr("The simulation is slower than the scene's frame rate: playback keeps "
                                   "real time by skipping frames, or with Playback > Play Every Frame shows "
                                   "each frame and plays slower"));
    m_playbackLabel->hide();
    statusBar()->addPermanentWidget(m_playbackLabel);
    connect(m_playback, &PlaybackController::playbackStatusChanged, m_playbackLabel, [this] {
        const bool behind = m_playback->isPlaying() && !m_playback->keepingUp();
        m_playbackLabel->setVisible(behind);
        if (behind)
            m_playbackLabel->setText(
                (m_playback->sync() == PlaybackController::Sync::EveryFrame ? tr("slower than real time: %1 of %2 fps")
                                                                              : tr("dropping frames: %1 of %2 fps"))
                    .arg(formatNumber(m_playback->shownFps(), 0), formatFrames(m_playback->fps())));
    });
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
    // Over budget the cache keeps every 2nd, 4th, ... checkpoint: the interval box says so too, so
    // the two never name different intervals.
    const bool thinned = stats.interval != stats.baseInterval;
    if (thinned)
        text += tr(" (thinned to every %1 frames: the budget is full)").arg(stats.interval);
    m_cacheLabel->setText(text);
    m_cacheInterval->setSuffix(thinned ? tr(" frames (now %1: budget full)").arg(stats.interval) : tr(" frames"));
    m_timeline->setCachedFrames(stats.frames);
}

void MainWindow::onDocumentChanged(const doc::ChangeEvent& event)
{
    if (event.action == doc::ChangeAction::Reset) {
        m_selectedKeyframe.reset();
        m_playback->seek(0);
        const doc::Settings& s = m_document->scene().settings;
        const double w = s.viewHeight * s.width / std::max(1, s.height);
        if (m_viewport) {
            m_viewport->setAxisView(AxisView::Front); // a new document opens in the 2D view
            m_viewport->setPerspective(false);
            m_viewport->fitTo(
                QRectF(s.viewCenterX - w / 2, s.viewCenterY - s.viewHeight / 2, w, s.viewHeight));
        }
    }
    updateLanes();
    updateTitle();
    showExportFrame();
    if (event.kind == doc::ItemKind::Settings || event.action == doc::ChangeAction::Reset)
        updateFinalLook();
    if (event.affectsSimulation || event.action == doc::ChangeAction::Reset)
        rebuildSimulation(event.action == doc::ChangeAction::Reset ? 0 : event.firstFrame);
    else if (event.kind == doc::ItemKind::Settings)
        updateLook(); // a look edit (or its keys) changes the picture, not the simulation
}

void MainWindow::showExportFrame()
{
    if (!m_viewport)
        return;
    const doc::Settings& s = m_document->scene().settings;
    const double w = s.viewHeight * s.width / std::max(1, s.height);
    m_viewport->setExportFrame(
        QRectF(s.viewCenterX - w / 2, s.viewCenterY - s.viewHeight / 2, w, s.viewHeight));
}

void MainWindow::updateLook()
{
    if (!m_viewport)
        return;
    const render::RenderSettings look = lookAt(m_document->scene(), m_playback->currentFrame());
    m_viewport->setRenderSettings(look);
    m_playback->setBackToFront(look.blend == render::BlendMode::Alpha);
}

void MainWindow::updateFinalLook()
{
    if (!m_viewport)
        return;
    const doc::Scene& scene = m_document->scene();
    std::optional<render::ExportDef> look;
    if (action(QStringLiteral("actionPreviewFinalLook"))->isChecked() &&
        FinalLook::needsRenderer(doc::renderSettingsOf(scene.settings))) {
        doc::ExportRequest request;
        request.videoPath = QString(); // the picture only: no soundtrack is probed
        request.baseDir = m_assetDir;
        try {
            look = doc::exportDefOf(scene, request);
        } catch (const doc::DocumentError&) {
            // A look the export would refuse (a missing sprite picture): the inspector says why,
            // and the viewport shows the GL discs.
        }
    }
    m_viewport->setFinalLook(std::move(look));
}

void MainWindow::rebuildSimulation(std::int64_t firstFrame)
{
    const doc::Scene& scene = m_document->scene();
    m_timeline->setFps(scene.settings.fps);
    m_timeline->setFrameCount(static_cast<int>(scene.settings.durationFrames));
    m_playback->setFrameCount(static_cast<int>(scene.settings.durationFrames));
    updateLook();
    try {
        const sim::SceneDef def = doc::toSceneDef(scene, m_assetDir);
        m_sceneError.clear();
        const sim::TimeGrid grid = def.grid;
        m_playback->setScene(def, grid.frameToStep(std::max<std::int64_t>(0, firstFrame)));
    } catch (const std::exception& e) {
        // The document is valid but the engine cannot run it yet (e.g. a shape with no area):
        // keep showing the last good simulation and say why.
        m_sceneError = QString::fromUtf8(e.what());
        statusBar()->showMessage(tr("Cannot simulate: %1").arg(m_sceneError), 10000);
    }
}

void MainWindow::sayWhenSceneExtended(int index)
{
    // A keyframe time past the end extends the scene in the same step (doc::SetField), from the
    // inspector and the timeline alike: the status bar says so when the step is done or redone.
    const int before = std::exchange(m_undoIndexSeen, index);
    const QUndoCommand* done = index > before && index > 0 ? m_document->undoStack()->command(index - 1) : nullptr;
    const std::function<std::optional<std::int64_t>(const QUndoCommand*)> extension =
        [&](const QUndoCommand* c) -> std::optional<std::int64_t> {
        if (const auto* set = dynamic_cast<const doc::SetField*>(c); set && set->extendedTo())
            return set->extendedTo();
        for (int i = c->childCount() - 1; i >= 0; --i)
            if (const auto found = extension(c->child(i)))
                return found;
        return std::nullopt;
    };
    if (const auto frames = done ? extension(done) : std::nullopt)
        statusBar()->showMessage(
            tr("The scene was extended to %1 frames to hold the keyframe.").arg(formatFrames(*frames)), 8000);
}

void MainWindow::updateLanes()
{
    m_timeline->setLanes(lanesOf(m_document->scene()));
    m_timelineMarkers->sync();
}

void MainWindow::onLaneEdited(const TimelineLane& lane, bool finished)
{
    // Every intermediate edit is pushed (the viewport follows live) into one gesture: the drag is
    // one undo step, and the next drag of the same lane is another.
    try {
        if (QUndoCommand* command = laneEditCommand(m_document, lane, m_laneGesture->id()))
            m_laneGesture->push(command, tr("Retime %1").arg(lane.label));
    } catch (const doc::DocumentError& e) {
        statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
        updateLanes(); // put the lane back where the document has it
    }
    if (finished)
        m_laneGesture->end();
}

void MainWindow::updateDiagnostics()
{
    if (m_inspector->kind() != doc::ItemKind::Keyframe)
        return;
    std::optional<sim::KeyframeDiagnostics> found;
    if (const SpriteFramePtr frame = m_playback->shownFrame())
        for (const sim::KeyframeDiagnostics& d : frame->diagnostics)
            if (d.keyframeId == m_inspector->itemId())
                found = d;
    m_inspector->setDiagnostics(found);
}

bool MainWindow::addKeyframeForSelection(int frame)
{
    const auto shapeId = m_canvas->selectedShape();
    if (!shapeId) {
        statusBar()->showMessage(tr("Select a shape on the canvas first: the keyframe forms it."), 6000);
        return false;
    }
    const doc::Scene& scene = m_document->scene();
    doc::Keyframe k;
    k.id = scene.nextId();
    const doc::Shape* shape = scene.findShape(*shapeId);
    k.name = shape && !shape->name.empty() ? "form " + shape->name : "form";
    k.kind = sim::KeyframeKind::Position;
    k.activation = std::max(0, frame);
    k.arrival = k.activation + kNewKeyframeTravelFrames;
    k.hold.durationFrames = kNewKeyframeHoldFrames;
    k.rMin = 0.2;
    k.target.kind = doc::TargetKind::Shape;
    k.target.shape = *shapeId;
    pushKeyframeExtendingScene(k);
    m_selection->select(ItemRef{doc::ItemKind::Keyframe, k.id});
    return true;
}

void MainWindow::pushKeyframeExtendingScene(const doc::Keyframe& k)
{
    const std::int64_t duration = m_document->scene().settings.durationFrames;
    const auto extended = pushExtendingScene(m_document, k, tr("Add %1").arg(QString::fromStdString(k.name)));
    if (!extended)
        return;
    const int fps = std::max(1, m_document->scene().settings.fps);
    statusBar()->showMessage(tr("The scene was %1 frames, too short for the keyframe to arrive and hold: "
                                "extended to %2 frames (%3 s). Ctrl+Z undoes both.")
                                 .arg(formatFrames(duration), formatFrames(*extended),
                                      formatNumber(static_cast<double>(*extended) / fps)),
                             10000);
}

void MainWindow::updateTitle()
{
    QString name;
    if (!m_document->filePath().isEmpty())
        name = QFileInfo(m_document->filePath()).fileName();
    else if (!m_exampleName.isEmpty())
        name = tr("%1 (example)").arg(m_exampleName);
    else
        name = tr("Untitled");
    setWindowModified(!m_document->undoStack()->isClean());
    setWindowTitle(tr("%1[*] \u2014 Keyswarm").arg(name));
    setWindowFilePath(m_document->filePath());
}

void MainWindow::showError(const QString& title, const QString& message)
{
    // Window-modal and non-blocking: the event loop (and tests) keep running while it is open.
    if (m_lastError)
        m_lastError->deleteLater();
    m_lastError = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, this);
    m_lastError->setObjectName(QStringLiteral("errorDialog"));
    m_lastError->setAttribute(Qt::WA_DeleteOnClose);
    connect(m_lastError, &QObject::destroyed, this, [this, box = m_lastError] {
        if (m_lastError == box)
            m_lastError = nullptr;
    });
    m_lastError->open();
}

void MainWindow::openDefaultScene()
{
    openExample(QStringLiteral("howdy"));
    m_playback->play();
}

void MainWindow::openStartupDocument()
{
    // The last document when it is still there; otherwise (a fresh machine) the default scene.
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    const bool reopened = !recent.isEmpty() && QFileInfo::exists(recent.first()) && openFile(recent.first());
    if (!reopened)
        openExample(QStringLiteral("howdy"));
    // Either way the effect plays at once: what a start looks like does not depend on history.
    m_playback->play();
    const QAction* fresh = action(QStringLiteral("actionNew"));
    statusBar()->showMessage(
        tr("%1: new from template").arg(fresh->shortcut().toString(QKeySequence::NativeText)));
}

bool MainWindow::openExample(const QString& name)
{
    try {
        doc::Scene scene = doc::exampleScene(name);
        m_exampleName = name;
        m_assetDir = doc::exampleDir();
        m_canvas->setAssetDir(m_assetDir);
        doc::makeAssetPathsAbsolute(scene, m_assetDir); // Save As embeds what only the resources hold
        m_document->resetScene(std::move(scene));
        return true;
    } catch (const doc::DocumentError& e) {
        showError(tr("Cannot open the example"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::openFile(const QString& path)
{
    doc::Scene scene;
    try {
        // Read first, reset after: a bad file never touches the open document.
        scene = doc::SceneReader::readFile(path);
    } catch (const doc::DocumentError& e) {
        showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()),
                  tr("%1\n\nThe open document was not changed.").arg(QString::fromStdString(e.what())));
        return false;
    }
    m_exampleName.clear();
    m_assetDir = QFileInfo(path).absoluteDir();
    m_canvas->setAssetDir(m_assetDir);
    doc::makeAssetPathsAbsolute(scene, m_assetDir); // the same files wherever it is saved next
    m_document->resetScene(std::move(scene), QFileInfo(path).absoluteFilePath());
    addRecent(QFileInfo(path).absoluteFilePath());
    return true;
}

bool MainWindow::saveTo(const QString& path)
{
    QStringList outside;
    try {
        outside = m_document->save(path);
    } catch (const doc::DocumentError& e) {
        showError(tr("Cannot save"), QString::fromStdString(e.what()));
        return false;
    }
    m_exampleName.clear();
    m_assetDir = QFileInfo(path).absoluteDir();
    m_canvas->setAssetDir(m_assetDir);
    m_autosave->discard();
    addRecent(QFileInfo(path).absoluteFilePath());
    updateTitle();
    if (outside.isEmpty()) {
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 4000);
    } else {
        QStringList names;
        for (const QString& f : outside)
            names << QDir::toNativeSeparators(f);
        // Not an error: the paths are kept absolute, but moving the folder alone would lose them.
        statusBar()->showMessage(tr("Saved %1. It refers to files outside its folder (kept as absolute paths; "
                                    "copy them beside the document to move it): %2")
                                     .arg(QDir::toNativeSeparators(path), names.join(QStringLiteral(", "))),
                                 15000);
    }
    return true;
}

void MainWindow::newDocument()
{
    if (!maybeSave())
        return;
    TemplateGallery gallery(this);
    if (gallery.exec() != QDialog::Accepted)
        return;
    newFromScene(gallery.scene());
}

void MainWindow::newFromScene(doc::Scene scene)
{
    m_exampleName.clear();
    m_assetDir = QDir::current();
    m_canvas->setAssetDir(m_assetDir);
    m_document->resetScene(std::move(scene));
    m_playback->play(); // a new document starts the way every document opens: playing
}

void MainWindow::createAddMenu()
{
    AddContext context;
    context.currentFrame = [this] { return m_playback->currentFrame(); };
    context.selectedShape = [this] { return m_canvas->selectedShape(); };
    context.shapeArea = [this](std::uint32_t id) { return m_canvas->shapeArea(id); };
    m_adder = new ItemAdder(m_document, std::move(context), this);
    menuBar()->insertMenu(m_viewMenu->menuAction(), m_adder->createMenu(this));
    QToolBar* bar = m_adder->createToolBar(this);
    // Two rows that fit 1280 px: File, Playback and Add above; the Draw tools and their options,
    // the widest, on a row of their own.
    auto* drawBar = findChild<QToolBar*>(QStringLiteral("DrawToolBar"));
    insertToolBar(drawBar, bar);
    insertToolBarBreak(drawBar);
    m_viewMenu->addAction(bar->toggleViewAction());
    connect(m_adder, &ItemAdder::message, this,
            [this](const QString& text) { statusBar()->showMessage(text, 8000); });
    connect(m_adder, &ItemAdder::added, this, [this](doc::ItemKind kind, std::uint32_t id) {
        m_selection->select(ItemRef{kind, id});
    });
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Project"), QString(), kFileFilter);
    if (!path.isEmpty() && openFile(path))
        m_playback->play(); // every document opens the way the default scene does: playing
}

bool MainWindow::save()
{
    if (m_document->filePath().isEmpty())
        return saveAs();
    return saveTo(m_document->filePath());
}

bool MainWindow::saveAs()
{
    QString path = QFileDialog::getSaveFileName(
        this, tr("Save Project"), m_exampleName.isEmpty() ? QString() : m_exampleName + ".keyswarm",
        kFileFilter);
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".keyswarm")))
        path += QStringLiteral(".keyswarm");
    return saveTo(path);
}

bool MainWindow::maybeSave()
{
    if (m_document->undoStack()->isClean())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                    tr("The document has unsaved changes. Save them?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QString::fromLatin1(kUnsavedChangesDialog));
    box.setDefaultButton(QMessageBox::Save);
    box.setEscapeButton(QMessageBox::Cancel);
    const auto answer = static_cast<QMessageBox::StandardButton>(box.exec());
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::exportFrames()
{
    const QString name = !m_document->filePath().isEmpty() ? QFileInfo(m_document->filePath()).fileName()
                         : !m_exampleName.isEmpty()        ? m_exampleName + QStringLiteral(".keyswarm")
                                                           : QStringLiteral("untitled.keyswarm");
    ExportDialog dialog(m_document->scene(), m_assetDir, name, this);
    dialog.setTargetCache(m_playback->targetCache());
    dialog.exec();
}

void MainWindow::addRecent(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    settings.setValue(QStringLiteral("recentFiles"), recent);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& path : recent) {
        QAction* a = m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave() && openFile(path))
                m_playback->play();
        });
        a->setToolTip(path);
        a->setStatusTip(path);
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::offerRecovery()
{
    const QList<RecoveryFile> orphans = Autosave::orphans(m_autosave->folder());
    for (const RecoveryFile& r : orphans) {
        const QString what = r.originalPath.isEmpty() ? tr("an unsaved document") : r.originalPath;
        QMessageBox box(QMessageBox::Question, tr("Recover unsaved work?"),
                        tr("Keyswarm did not exit cleanly. A recovery copy of %1 from %2 exists.")
                            .arg(what, savedAtText(r.savedAt)),
                        QMessageBox::NoButton, this);
        box.setObjectName(QString::fromLatin1(kRecoveryDialog));
        QPushButton* restore = box.addButton(tr("&Restore"), QMessageBox::AcceptRole);
        restore->setObjectName(QStringLiteral("restoreButton"));
        QPushButton* discard = box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
        discard->setObjectName(QStringLiteral("discardButton"));
        box.setDefaultButton(restore);
        box.exec();
        if (box.clickedButton() == restore) {
            if (restoreRecovery(r.path, r.originalPath)) {
                // The copy goes only once this session has written its own: a second crash right
                // after restoring must not lose the restored work.
                m_autosave->adopt(r);
                return;
            }
        } else if (box.clickedButton() == discard) {
            Autosave::remove(r);
        } // closed without an answer: the copy stays for the next start
    }
}

bool MainWindow::restoreRecovery(const QString& recoveryPath, const QString& originalPath)
{
    doc::Scene scene;
    try {
        scene = doc::SceneReader::readFile(recoveryPath);
    } catch (const doc::DocumentError& e) {
        showError(tr("Cannot recover"), QString::fromStdString(e.what()));
        return false;
    }
    m_exampleName.clear();
    m_assetDir = originalPath.isEmpty() ? QDir::current() : QFileInfo(originalPath).absoluteDir();
    // The copy names assets absolutely (Autosave), as the open document does; saving makes those
    // beside the document relative again.
    m_canvas->setAssetDir(m_assetDir);
    doc::makeAssetPathsAbsolute(scene, m_assetDir);
    m_document->resetScene(std::move(scene), originalPath);
    // Recovered work is not on disk under its own name yet: mark it modified.
    m_document->undoStack()->resetClean();
    updateTitle();
    return true;
}

void MainWindow::restoreLayout()
{
    // First start: the viewport gets most of the room; the docks their useful minimum.
    resizeDocks({m_canvasDock, m_inspectorDock}, {420, 320}, Qt::Horizontal);
    resizeDocks({m_timelineDock}, {200}, Qt::Vertical);
    QSettings settings;
    m_layout = std::make_unique<WindowLayout>(settings);
    m_layout->applyGeometry(this);
}

void MainWindow::showWithLayout()
{
    if (m_layout->maximized())
        showMaximized();
    else
        show();
    // The docks' state only once the window is up (and maximized, when it was): restoring it into a
    // window still being shown is what Qt's layout code crashed on. A crash before confirm() leaves
    // the marker, and the next start drops the layout instead of crashing again.
    QTimer::singleShot(0, this, [this] {
        QSettings settings;
        m_layout->applyState(this, settings);
        if (!m_layout->note().isEmpty())
            statusBar()->showMessage(m_layout->note(), 10000);
        QTimer::singleShot(kLayoutSettleMs, this, [] {
            QSettings confirmed;
            WindowLayout::confirm(confirmed);
        });
    });
}

void MainWindow::saveLayout() const
{
    QSettings settings;
    WindowLayout::save(this, settings);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveLayout();
    m_autosave->discard();
    event->accept();
}

} // namespace ks::ui
