#pragma once

#include "document/wedge.h"

#include <QDialog>
#include <QDir>
#include <QImage>

#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

class QComboBox;
class QLabel;
class QListWidget;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// Edit > Variations… (issue 27): the editor's `keyswarm wedge`. One line per varied field in the
/// wedge's own spelling (`forces[turbulence].strength=0.5:2:4`, `keyframes[6].arrival=58,100`,
/// `seed=1:3`); a field of the selected item can be added from the Field list. Run simulates every
/// combination on a worker thread (a copy of the document: the document is never touched while it
/// runs), with progress and Cancel (checked between frames, so it stops within a frame); each
/// variation is scored as the wedge scores it (doc::WedgeScorer) and shown ranked best first with
/// its score and a thumbnail of its formed frame. Apply sets the selected variation's values on the
/// document as one undo step.
class VariationsDialog : public QDialog
{
    Q_OBJECT
public:
    /// `selectedKind`/`selectedId`: the item whose fields the Field list offers (none for settings).
    VariationsDialog(doc::Document* document, const QDir& assetDir, QWidget* parent = nullptr,
                     std::optional<std::pair<doc::ItemKind, std::uint32_t>> selected = std::nullopt);
    ~VariationsDialog() override;

    /// One result, in rank order once finished.
    struct Result
    {
        int index = 0;
        QJsonObject values;
        QString label;
        doc::WedgeScores scores;
        std::optional<double> score;
        QImage thumbnail;
    };

    void setVaries(const QStringList& lines);
    void setFrameRange(int first, int last);
    void setRank(doc::WedgeRank rank);
    /// Starts the run; false with the reason in the status line when the lines are not a wedge.
    bool start();
    bool isRunning() const { return m_thread.joinable(); }
    void cancel();
    /// The results so far, best first once the run finished.
    const std::vector<Result>& results() const { return m_results; }
    /// Sets the values of results()[rank] on the document as one undo step; false (and why in the
    /// status line) when the document refuses them.
    bool apply(int rank);
    QString status() const;

signals:
    /// The run ended: finished every variation, was cancelled, or failed (the status says).
    void runFinished(bool completed);

private:
    void addFieldLine();
    void onVariationDone(Result result, int done, int total);
    void onRunEnded(bool completed, const QString& error);
    void showResults();
    void join();

    doc::Document* m_document;
    QDir m_assetDir;
    std::optional<std::pair<doc::ItemKind, std::uint32_t>> m_selected;
    QPlainTextEdit* m_vary = nullptr;
    QComboBox* m_field = nullptr;
    QSpinBox* m_first = nullptr;
    QSpinBox* m_last = nullptr;
    QComboBox* m_rank = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QListWidget* m_list = nullptr;
    QPushButton* m_runButton = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QPushButton* m_applyButton = nullptr;
    std::thread m_thread;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::vector<Result> m_results;
    doc::WedgeRank m_runRank = doc::WedgeRank::Plausibility;
};

} // namespace ks::ui
