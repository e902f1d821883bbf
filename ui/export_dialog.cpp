#include "export_dialog.h"

#include "document/export_request.h"
#include "document/scene_builder.h"
#include "document/scene_writer.h"
#include "render/export_manifest.h"
#include "render/video_encoder.h"
#include "sim/world.h"
#include "version.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>
#include <cmath>

namespace ks::ui {

namespace {

QString formatSeconds(double s)
{
    if (!std::isfinite(s) || s < 0)
        return QStringLiteral("?");
    const int total = static_cast<int>(std::lround(s));
    return QStringLiteral("%1:%2").arg(total / 60).arg(total % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

ExportDialog::ExportDialog(const doc::Scene& scene, const QDir& assetDir, const QString& sceneName,
                           QWidget* parent)
    : QDialog(parent), m_scene(scene), m_assetDir(assetDir), m_sceneName(sceneName)
{
    setWindowTitle(tr("Export"));
    const int lastFrame = static_cast<int>(scene.settings.durationFrames - 1);
    auto* form = new QFormLayout;
    m_outputDir = new QLineEdit(QDir::home().filePath(QStringLiteral("keyswarm-frames")), this);
    m_outputDir->setObjectName(QStringLiteral("exportOutputDir"));
    auto* browse = new QPushButton(tr("Browse..."), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Output Folder"), m_outputDir->text());
        if (!dir.isEmpty())
            m_outputDir->setText(dir);
    });
    auto* dirRow = new QHBoxLayout;
    dirRow->addWidget(m_outputDir, 1);
    dirRow->addWidget(browse);
    form->addRow(tr("Output folder"), dirRow);

    m_first = new QSpinBox(this);
    m_last = new QSpinBox(this);
    m_first->setObjectName(QStringLiteral("exportFirstFrame"));
    m_last->setObjectName(QStringLiteral("exportLastFrame"));
    for (QSpinBox* box : {m_first, m_last})
        box->setRange(0, std::max(0, lastFrame));
    m_first->setValue(static_cast<int>(scene.exportSettings.firstFrame.value_or(0)));
    m_last->setValue(static_cast<int>(
        std::min<std::int64_t>(scene.exportSettings.lastFrame.value_or(lastFrame), lastFrame)));
    auto* range = new QHBoxLayout;
    range->addWidget(m_first);
    range->addWidget(new QLabel(tr("to"), this));
    range->addWidget(m_last);
    form->addRow(tr("Frames"), range);

    m_width = new QSpinBox(this);
    m_height = new QSpinBox(this);
    for (QSpinBox* box : {m_width, m_height}) {
        box->setRange(1, render::Camera::kMaxSide);
        box->setSuffix(tr(" px"));
    }
    m_width->setValue(scene.settings.width);
    m_height->setValue(scene.settings.height);
    auto* size = new QHBoxLayout;
    size->addWidget(m_width);
    size->addWidget(new QLabel(QStringLiteral("\u00d7"), this));
    size->addWidget(m_height);
    form->addRow(tr("Size"), size);

    m_png = new QCheckBox(tr("PNG frames"), this);
    m_png->setObjectName(QStringLiteral("exportPng"));
    m_png->setChecked(scene.exportSettings.png);
    m_exr = new QCheckBox(tr("EXR frames (linear half float, premultiplied)"), this);
    m_exr->setObjectName(QStringLiteral("exportExr"));
    m_exr->setChecked(scene.exportSettings.exr);
    m_vdb = new QCheckBox(tr("VDB volumes (density and Cd grids)"), this);
    m_vdb->setObjectName(QStringLiteral("exportVdb"));
    m_vdb->setChecked(scene.exportSettings.vdb);
    // 0 stands for the default, one pixel of the view, which follows the size fields.
    m_voxelSize = new QDoubleSpinBox(this);
    m_voxelSize->setObjectName(QStringLiteral("exportVoxelSize"));
    m_voxelSize->setDecimals(6);
    m_voxelSize->setRange(0.0, 1e6);
    m_voxelSize->setSingleStep(0.001);
    m_voxelSize->setSuffix(tr(" u"));
    m_voxelSize->setSpecialValueText(tr("one pixel"));
    m_voxelSize->setValue(scene.exportSettings.voxelSize.value_or(0.0));
    m_voxelSize->setEnabled(m_vdb->isChecked());
    connect(m_vdb, &QCheckBox::toggled, m_voxelSize, &QWidget::setEnabled);
    m_ply = new QCheckBox(tr("PLY particle caches"), this);
    m_ply->setChecked(scene.exportSettings.ply);
    m_csv = new QCheckBox(tr("CSV particle tables"), this);
    m_csv->setChecked(scene.exportSettings.csv);
    form->addRow(tr("Write"), m_png);
    form->addRow(QString(), m_exr);
    form->addRow(QString(), m_vdb);
    form->addRow(tr("Voxel size"), m_voxelSize);
    form->addRow(QString(), m_ply);
    form->addRow(QString(), m_csv);
    m_video = new QLineEdit(scene.exportSettings.video, this);
    m_video->setPlaceholderText(tr("none (e.g. preview.mp4 or preview.gif, needs ffmpeg)"));
    form->addRow(tr("Preview video"), m_video);

    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(this);
    m_startButton = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
    m_cancelButton = buttons->addButton(QDialogButtonBox::Cancel);
    auto* close = buttons->addButton(QDialogButtonBox::Close);
    m_startButton->setObjectName(QStringLiteral("exportStart"));
    close->setObjectName(QStringLiteral("exportClose"));
    connect(m_startButton, &QPushButton::clicked, this, &ExportDialog::start);
    connect(m_cancelButton, &QPushButton::clicked, this, &ExportDialog::cancel);
    connect(close, &QPushButton::clicked, this, &QDialog::reject);
    m_cancelButton->setEnabled(false);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(buttons);
}

ExportDialog::~ExportDialog()
{
    if (m_thread) {
        m_job->cancel();
        m_thread->wait();
        delete m_thread;
    }
}

void ExportDialog::setOutputDir(const QString& dir)
{
    m_outputDir->setText(dir);
}

void ExportDialog::setFrameRange(int first, int last)
{
    m_first->setValue(first);
    m_last->setValue(last);
}

render::ExportDef ExportDialog::exportDef() const
{
    // The same mapping as `keyswarm render FILE -o DIR --frames A-B --size WxH [--ply] [--csv] [--exr]
    // [--no-png] [--vdb --voxel-size S]`.
    doc::ExportRequest request;
    request.outputDir = m_outputDir->text();
    request.firstFrame = m_first->value();
    request.lastFrame = m_last->value();
    request.size = QSize(m_width->value(), m_height->value());
    request.ply = m_ply->isChecked();
    request.csv = m_csv->isChecked();
    request.png = m_png->isChecked();
    request.exr = m_exr->isChecked();
    request.vdb = m_vdb->isChecked();
    request.voxelSize = m_voxelSize->value();
    const QString video = m_video->text().trimmed();
    request.videoPath = video.isEmpty() ? QString() : QDir(request.outputDir).filePath(video);
    request.sceneName = m_sceneName;
    request.baseDir = m_assetDir;
    return doc::exportDefOf(m_scene, request);
}

bool ExportDialog::start()
{
    if (m_thread)
        return false;
    render::ExportDef def;
    QString problem;
    try {
        def = exportDef();
        problem = def.validate();
    } catch (const std::exception& e) { // a sprite picture that is missing or cannot be decoded
        problem = QString::fromUtf8(e.what());
    }
    if (problem.isEmpty() && def.firstFrame > def.lastFrame)
        problem = tr("frames: the first frame is after the last");
    if (problem.isEmpty() && !def.videoPath.isEmpty() &&
        render::VideoEncoder::findFfmpeg(def.ffmpeg).isEmpty())
        problem = tr("video: ffmpeg is not installed; it is needed for MP4/GIF previews");
    if (problem.isEmpty() && !QDir().mkpath(def.outputDir))
        problem = tr("output folder: cannot create %1").arg(def.outputDir);
    sim::SceneDef simDef;
    if (problem.isEmpty()) {
        try {
            simDef = doc::toSceneDef(m_scene, m_assetDir);
        } catch (const std::exception& e) {
            problem = QString::fromUtf8(e.what());
        }
    }
    if (!problem.isEmpty()) {
        m_status->setText(problem);
        return false;
    }
    m_job = std::make_shared<render::ExportJob>(def);
    m_job->setProgressCallback([this](const render::ExportProgress& p) {
        QMetaObject::invokeMethod(
            this, [this, p] { onProgress(p); }, Qt::QueuedConnection);
    });
    m_progress->setRange(0, static_cast<int>(def.lastFrame - def.firstFrame + 1));
    m_progress->setValue(0);
    m_status->setText(tr("Starting..."));
    m_startButton->setEnabled(false);
    m_cancelButton->setEnabled(true);
    const int threads = def.render.threads;
    auto job = m_job;
    m_thread = QThread::create([this, job, simDef, threads, targets = m_targets] {
        sim::WorldOptions options;
        options.threads = threads;
        options.targets = targets;
        render::ExportResult result;
        try {
            sim::World world(simDef, options);
            result = job->run(world);
        } catch (const std::exception& e) {
            result.ok = false;
            result.error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(
            this, [this, result] { onFinished(result); }, Qt::QueuedConnection);
    });
    m_thread->start();
    return true;
}

void ExportDialog::cancel()
{
    if (m_job && m_thread) {
        m_job->cancel();
        m_status->setText(tr("Cancelling after the frame in flight..."));
    }
}

void ExportDialog::onProgress(const render::ExportProgress& p)
{
    m_progress->setValue(static_cast<int>(p.done));
    m_status->setText(tr("Frame %1: %2 of %3 written, %4 elapsed, about %5 left")
                          .arg(p.frame)
                          .arg(p.done)
                          .arg(p.total)
                          .arg(formatSeconds(p.elapsedSeconds), formatSeconds(p.etaSeconds)));
}

void ExportDialog::onFinished(const render::ExportResult& result)
{
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
        m_thread = nullptr;
    }
    m_result = result;
    m_startButton->setEnabled(true);
    m_cancelButton->setEnabled(false);
    if (result.ok)
        m_status->setText(
            tr("Done: %1 frames in %2 s.").arg(result.framesWritten).arg(result.seconds, 0, 'f', 1));
    else if (result.cancelled)
        m_status->setText(tr("Cancelled: %1 whole frames were written; manifest.json says where it stopped.")
                              .arg(result.framesWritten));
    else
        m_status->setText(tr("Export failed: %1").arg(result.error));
    emit finished(result);
}

} // namespace ks::ui
