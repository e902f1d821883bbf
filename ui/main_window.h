#pragma once

#include "document/change_event.h"
#include "document/scene.h"
#include "simulation_worker.h"

#include <QDir>
#include <QMainWindow>
#include <memory>
#include <optional>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QMessageBox;
class QSpinBox;
class QUndoView;

namespace ks::doc {
class Document;
struct Keyframe;
struct Scene;
}

namespace ks::ui {

class Autosave;
class Canvas;
class Inspector;
class ItemAdder;
class ItemActions;
class ItemSelection;
class Outliner;
class PlaybackController;
class Timeline;
class TimelineMarkers;
class Soundtrack;
class GraphEditor;
class UndoGesture;
class WindowLayout;
class Viewport;

/// The editor window: the viewport in the middle, timeline below, canvas and inspector docked at
/// the sides (dock layout and geometry saved with QSettings), menus and toolbars with the
/// platform's standard shortcuts, a title with the file name and a modified mark, the checkpoint
/// cache shown and configurable in the status bar. It owns the doc::Document; every edit is a
/// command on the document's undo stack, and every change rebuilds the engine scene and
/// invalidates cached frames from the change's first frame on.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    /// `recoveryFolder` empty: the default app data folder (tests pass a temporary one).
    explicit MainWindow(const QString& recoveryFolder = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Shows the window as the saved layout has it (maximized or at its size, then the docks'
    /// state; see WindowLayout), or at the default size on a first start.
    void showWithLayout();
    /// Opens the bundled default scene ("howdy") and starts playing it.
    void openDefaultScene();
    /// What a start without a file opens: the last document (the first recent file, when it still
    /// exists) or, on a fresh machine, the default scene; playing, with the New shortcut hinted in
    /// the status bar.
    void openStartupDocument();
    /// Opens a bundled example by name.
    bool openExample(const QString& name);
    /// Loads a file. On error shows a dialog with the message and JSON path and leaves the
    /// current document untouched; returns false then.
    bool openFile(const QString& path);
    /// Saves to `path` atomically; false (and a dialog) on error.
    bool saveTo(const QString& path);
    /// Offers orphaned recovery files (from a crash) and restores the chosen one.
    void offerRecovery();
    /// Restores one recovery file into the document (marked modified, original path kept).
    bool restoreRecovery(const QString& recoveryPath, const QString& originalPath);

    doc::Document* document() const { return m_document; }
    PlaybackController* playback() const { return m_playback; }
    Timeline* timeline() const { return m_timeline; }
    Soundtrack* soundtrack() const { return m_soundtrack; }
    Canvas* canvas() const { return m_canvas; }
    Viewport* viewport() const { return m_viewport; }
    Autosave* autosave() const { return m_autosave; }
    Inspector* inspector() const { return m_inspector; }
    GraphEditor* graphEditor() const { return m_graphEditor; }
    QDockWidget* graphDock() const { return m_graphDock; }
    Outliner* outliner() const { return m_outliner; }
    ItemSelection* selection() const { return m_selection; }
    ItemActions* itemActions() const { return m_itemActions; }
    /// The action with this objectName (menus and tests find actions by name).
    QAction* action(const QString& name) const;
    /// The last error dialog shown (tests read it), or null.
    QMessageBox* lastError() const { return m_lastError; }
    /// Object names of the modal questions (tests find them with QApplication::activeModalWidget).
    static constexpr const char* kUnsavedChangesDialog = "unsavedChangesDialog";
    static constexpr const char* kRecoveryDialog = "recoveryDialog";
    /// The engine refused the scene built from the document ("" when it is fine).
    QString sceneError() const { return m_sceneError; }
    /// Adds a keyframe at `frame` forming the selected shape; false with a message when no shape
    /// is selected.
    bool addKeyframeForSelection(int frame);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createItemEditing();
    void connectSelection();
    /// Shows the selected mesh shape (or the one a selected keyframe forms) as the viewport's ghost.
    void updateMeshGhost();
    void createActions();
    void createTimelineActions();
    void connectViewportStatus();
    void showExportFrame();
    void createMenus();
    void createToolBars();
    void createDocks();
    void createStatusBar();
    void createPlaybackLabel();
    void restoreLayout();
    void saveLayout() const;
    void updateTitle();
    void updateRecentMenu();
    void addRecent(const QString& path);
    void showCacheStats(const CacheStats& stats);
    void applyCacheConfig();
    void onDocumentChanged(const doc::ChangeEvent& event);
    void rebuildSimulation(std::int64_t firstFrame);
    /// The viewport's look: the document's at the playhead (animated look fields evaluated there).
    void updateLook();
    /// The viewport's final-look preview: the export's look (doc::exportDefOf) when View > Preview
    /// Final Look is on and the look needs the renderer (FinalLook::needsRenderer), else none.
    void updateFinalLook();
    void updateLanes();
    void sayWhenSceneExtended(int undoIndex);
    void onLaneEdited(const struct TimelineLane& lane, bool finished);
    void updateDiagnostics();
    void pushKeyframeExtendingScene(const doc::Keyframe& k);
    void showError(const QString& title, const QString& message);
    bool maybeSave();
    void newDocument();
    void newFromScene(doc::Scene scene);
    void createAddMenu();
    void open();
    bool save();
    bool saveAs();
    void exportFrames();

    doc::Document* m_document = nullptr;
    QDir m_assetDir;
    QString m_exampleName; // set while showing an unsaved example
    Autosave* m_autosave = nullptr;
    PlaybackController* m_playback = nullptr;
    Viewport* m_viewport = nullptr;
    /// The mesh shape the viewport ghosts, as it was read from m_ghostDir: an edit elsewhere does
    /// not read its file again.
    std::optional<doc::Shape> m_ghostShape;
    QString m_ghostDir;
    QLabel* m_noGlLabel = nullptr;
    Timeline* m_timeline = nullptr;
    TimelineMarkers* m_timelineMarkers = nullptr; // the document's markers and play range on it
    Soundtrack* m_soundtrack = nullptr; // the soundtrack: import, waveform, playback (issue 28)
    GraphEditor* m_graphEditor = nullptr;
    QDockWidget* m_graphDock = nullptr;
    Canvas* m_canvas = nullptr;
    Inspector* m_inspector = nullptr;
    ItemAdder* m_adder = nullptr;
    QUndoView* m_undoView = nullptr;
    QDockWidget* m_timelineDock = nullptr;
    QDockWidget* m_canvasDock = nullptr;
    QDockWidget* m_inspectorDock = nullptr;
    QDockWidget* m_undoDock = nullptr;
    ItemSelection* m_selection = nullptr;
    ItemActions* m_itemActions = nullptr;
    Outliner* m_outliner = nullptr;
    QDockWidget* m_outlinerDock = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_cacheLabel = nullptr;
    QSpinBox* m_cacheInterval = nullptr;
    QSpinBox* m_cacheBudget = nullptr;
    QLabel* m_latencyLabel = nullptr;
    QLabel* m_playbackLabel = nullptr; // shown while playback drops frames
    QMessageBox* m_lastError = nullptr;
    QString m_sceneError;
    std::optional<std::uint32_t> m_selectedKeyframe;
    std::unique_ptr<UndoGesture> m_laneGesture; // one undo step per timeline drag
    std::unique_ptr<WindowLayout> m_layout;     // the saved layout read at start
    int m_undoIndexSeen = 0;                    // the undo index last seen (a step done or undone)
};

} // namespace ks::ui
