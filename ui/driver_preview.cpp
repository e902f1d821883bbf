#include "driver_preview.h"

#include "document/document.h"
#include "document/document_error.h"
#include "document/scene.h"
#include "document/soundtrack.h"

#include <QThread>

#include <algorithm>
#include <exception>

namespace ks::ui {

struct DriverPreview::Result
{
    std::shared_ptr<const audio::AudioAnalysis> analysis;
    QString error;
};

DriverPreview::DriverPreview(doc::Document* document, QObject* parent) : QObject(parent), m_document(document) {}

DriverPreview::~DriverPreview()
{
    if (m_worker) {
        m_worker->wait();
        delete m_worker;
    }
}

QString DriverPreview::wantedKey() const
{
    const doc::Settings& s = m_document->scene().settings;
    if (s.audioFile.isEmpty())
        return {};
    const audio::AnalysisSettings a = doc::soundtrackAnalysisSettings(s);
    return QStringLiteral("%1|%2|%3|%4|%5|%6")
        .arg(doc::soundtrackPath(s, m_document->baseDir()))
        .arg(a.fps, 0, 'g', 17)
        .arg(a.offsetFrames)
        .arg(a.frameCount)
        .arg(a.lowHz, 0, 'g', 17)
        .arg(a.highHz, 0, 'g', 17);
}

std::optional<sim::AnimationValue> DriverPreview::valueAt(const sim::AudioDriver& driver, int frame)
{
    const QString key = wantedKey();
    if (key.isEmpty())
        return std::nullopt;
    if (key != m_key) {
        if (!m_worker)
            start(key);
        return std::nullopt;
    }
    if (!m_analysis)
        return std::nullopt;
    const auto signal = audio::audioSignalFromName(driver.signal);
    if (!signal)
        return std::nullopt;
    const std::vector<sim::DriverValue> frames
        = sim::audioDriverFrames(driver, m_analysis->signal(*signal), m_document->scene().settings.fps);
    if (frames.empty())
        return driver.min;
    return frames[static_cast<std::size_t>(std::clamp<qsizetype>(frame, 0, static_cast<qsizetype>(frames.size()) - 1))];
}

void DriverPreview::start(const QString& key)
{
    m_workerKey = key;
    auto result = std::make_shared<Result>();
    m_result = result;
    m_worker = QThread::create([settings = m_document->scene().settings, baseDir = m_document->baseDir(), result] {
        try {
            doc::Soundtrack soundtrack(settings, baseDir);
            result->analysis = std::make_shared<const audio::AudioAnalysis>(soundtrack.analysis(QString()));
        } catch (const doc::DocumentError& e) {
            result->error = e.message();
        } catch (const std::exception& e) {
            result->error = QString::fromStdString(e.what());
        }
    });
    connect(m_worker, &QThread::finished, this, &DriverPreview::onFinished);
    m_worker->start(QThread::LowPriority);
}

void DriverPreview::onFinished()
{
    m_worker->deleteLater();
    m_worker = nullptr;
    m_key = m_workerKey;
    m_analysis = m_result->analysis;
    m_problem = m_result->error;
    m_result.reset();
    emit ready(); // the inspector asks again: a soundtrack changed meanwhile starts the next analysis
}

} // namespace ks::ui
