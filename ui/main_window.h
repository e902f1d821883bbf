#pragma once

#include "simulation_worker.h"

#include "sim/scene_def.h"

#include <QMainWindow>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QSpinBox;
class QUndoStack;
class QUndoView;

namespace ks::ui {

class PlaybackController;
class Timeline;
class Viewport;

/// The editor window: the viewport in the middle, timeline below, canvas and inspector docked at
/// the sides (dock layout and geometry saved with QSettings), menus and toolbars with the
/// platform's standard shortcuts, a title with the file name and a modified mark, and the
/// checkpoint cache shown and configurable in the status bar.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Show a scene: what the viewport plays and the timeline spans. `displayName` goes in the
    /// title; `lanes` are derived from the scene's keyframes and forces.
    void setScene(const sim::SceneDef& def, int frameCount, const QString& displayName);

    PlaybackController* playback() const { return m_playback; }
    Timeline* timeline() const { return m_timeline; }
    Viewport* viewport() const { return m_viewport; }
    QUndoStack* undoStack() const { return m_undoStack; }
    /// The action with this objectName (menus and tests find actions by name).
    QAction* action(const QString& name) const;

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createToolBars();
    void createDocks();
    void createStatusBar();
    void restoreLayout();
    void saveLayout() const;
    void updateTitle();
    void showCacheStats(const CacheStats& stats);
    void applyCacheConfig();

    PlaybackController* m_playback = nullptr;
    Viewport* m_viewport = nullptr;
    QLabel* m_noGlLabel = nullptr;
    Timeline* m_timeline = nullptr;
    QUndoStack* m_undoStack = nullptr;
    QUndoView* m_undoView = nullptr;
    QDockWidget* m_timelineDock = nullptr;
    QDockWidget* m_undoDock = nullptr;
    QMenu* m_viewMenu = nullptr;
    QLabel* m_cacheLabel = nullptr;
    QSpinBox* m_cacheInterval = nullptr;
    QSpinBox* m_cacheBudget = nullptr;
    QLabel* m_latencyLabel = nullptr;
    QString m_displayName;
    sim::SceneDef m_scene;
};

} // namespace ks::ui
