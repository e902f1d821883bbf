#pragma once

#include "document/scene.h"
#include "render/export_job.h"

#include <QDialog>
#include <QDir>
#include <QElapsedTimer>
#include <memory>

namespace ks::sim {
class TargetCache;
}

class QCheckBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QThread;

namespace ks::ui {

/// The export dialog: frame range, size, PNG / EXR / VDB (and its voxel size) / PLY / CSV / video. The export runs on a worker
/// thread through render::ExportJob (the path `keyswarm render` uses, with the same ExportDef),
/// with a progress bar, an ETA and Cancel; the editor stays usable meanwhile.
class ExportDialog : public QDialog
{
    Q_OBJECT
public:
    ExportDialog(const doc::Scene& scene, const QDir& assetDir, const QString& sceneName,
                 QWidget* parent = nullptr);
    ~ExportDialog() override;

    /// The ExportDef the current fields describe (what `keyswarm render` builds for the same
    /// options, the scene's export settings as defaults).
    render::ExportDef exportDef() const;
    void setOutputDir(const QString& dir);
    void setFrameRange(int first, int last);
    /// Samples and assignments to share with the editor's simulation (null: the export computes
    /// its own); frames are the same bits either way.
    void setTargetCache(std::shared_ptr<sim::TargetCache> targets) { m_targets = std::move(targets); }
    /// Starts the export; false with a message when the fields are not usable.
    bool start();
    bool isRunning() const { return m_thread != nullptr; }
    void cancel();
    /// Result of the last finished export.
    const render::ExportResult& result() const { return m_result; }

signals:
    void finished(const ks::render::ExportResult& result);

private:
    void onProgress(const render::ExportProgress& progress);
    void onFinished(const render::ExportResult& result);

    doc::Scene m_scene;
    QDir m_assetDir;
    QString m_sceneName;
    QLineEdit* m_outputDir = nullptr;
    QSpinBox* m_first = nullptr;
    QSpinBox* m_last = nullptr;
    QSpinBox* m_width = nullptr;
    QSpinBox* m_height = nullptr;
    QCheckBox* m_png = nullptr;
    QCheckBox* m_exr = nullptr;
    QCheckBox* m_vdb = nullptr;
    QDoubleSpinBox* m_voxelSize = nullptr; ///< 0 = one pixel
    QCheckBox* m_ply = nullptr;
    QCheckBox* m_csv = nullptr;
    QLineEdit* m_video = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QPushButton* m_startButton = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QThread* m_thread = nullptr;
    std::shared_ptr<render::ExportJob> m_job;
    std::shared_ptr<sim::TargetCache> m_targets;
    render::ExportResult m_result;
};

} // namespace ks::ui
