#pragma once

#include "audio/audio_analysis.h"
#include "sim/animation.h"
#include "sim/audio_driver.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QThread;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// What a sound-driven field (issue 28) is at a frame, for the inspector's read-only box: the
/// document's soundtrack analysed as the scene builder analyses it (doc::Soundtrack, on the
/// document's fps, offset, length and band cut-offs), on a worker thread, once per soundtrack and
/// analysis settings, and the driver's value there (sim::audioDriverFrames, the frames the baked
/// keys hold). Until the analysis is ready, or when the sound cannot be analysed, valueAt() is
/// nothing and problem() says why ("" while analysing); ready() is emitted when it finishes.
class DriverPreview : public QObject
{
    Q_OBJECT
public:
    explicit DriverPreview(doc::Document* document, QObject* parent = nullptr);
    ~DriverPreview() override; ///< waits for a running analysis

    /// `driver`'s value at `frame` (its components as the field has them), or nothing while the
    /// analysis for the document's soundtrack as it is now runs (started by this call) or failed.
    std::optional<sim::AnimationValue> valueAt(const sim::AudioDriver& driver, int frame);
    /// Why there is no value ("" while analysing or when there is one).
    QString problem() const { return m_problem; }
    /// Whether an analysis is running (tests wait on it).
    bool isAnalysing() const { return m_worker != nullptr; }

signals:
    void ready();

private:
    /// The soundtrack and analysis settings of the document now, as one comparable text.
    QString wantedKey() const;
    void start(const QString& key);
    void onFinished();

    doc::Document* m_document;
    QString m_key; ///< what m_analysis / m_problem are of
    std::shared_ptr<const audio::AudioAnalysis> m_analysis;
    QString m_problem;
    QThread* m_worker = nullptr;
    QString m_workerKey;
    struct Result;
    std::shared_ptr<Result> m_result;
};

} // namespace ks::ui
