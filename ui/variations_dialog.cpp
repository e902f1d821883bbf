#include "variations_dialog.h"

#include "document/commands/set_field_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/export_request.h"
#include "document/field_path.h"
#include "document/fields/item_fields.h"
#include "document/scene_builder.h"
#include "geometry/shape_error.h"
#include "importers/import_error.h"
#include "render/export_job.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "sim/target_cache.h"
#include "sim/validation_error.h"
#include "sim/world.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace ks::ui {

namespace {

constexpr QSize kThumbnail(96, 54);

QString fieldValueText(const QJsonValue& v)
{
    return v.isDouble() || v.isBool() || v.isString() ? doc::wedgeValueText(v) : QString();
}

} // namespace

VariationsDialog::VariationsDialog(doc::Document* document, const QDir& assetDir, QWidget* parent,
                                   std::optional<std::pair<doc::ItemKind, std::uint32_t>> selected)
    : QDialog(parent), m_document(document), m_assetDir(assetDir), m_selected(selected)
{
    setWindowTitle(tr("Variations"));
    setObjectName(QStringLiteral("VariationsDialog"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_vary = new QPlainTextEdit(this);
    m_vary->setObjectName(QStringLiteral("varyLines"));
    m_vary->setPlaceholderText(tr("one field per line, as keyswarm wedge --vary spells it:\n"
                                  "forces[turbulence].strength=0.5:2:4\nkeyframes[6].arrival=58,100\nseed=1:3"));
    m_vary->setToolTip(tr("PATH=A:B:N (N values from A to B), PATH=A:B (whole numbers), PATH=X,Y,Z (a list)"));
    m_vary->setMinimumHeight(70);
    form->addRow(tr("Vary"), m_vary);

    auto* fieldRow = new QHBoxLayout;
    m_field = new QComboBox(this);
    m_field->setObjectName(QStringLiteral("fieldList"));
    const doc::Scene& scene = m_document->scene();
    const doc::ItemKind kind = m_selected ? m_selected->first : doc::ItemKind::Settings;
    for (const doc::FieldInfo* f : doc::fieldsOf(kind)) {
        if (f->fixed || f->cosmetic || f->strict)
            continue;
        if (f->type != doc::FieldType::Real && f->type != doc::FieldType::Integer && f->type != doc::FieldType::Frames &&
            f->type != doc::FieldType::Bool)
            continue;
        const QString path = kind == doc::ItemKind::Settings
                                 ? QStringLiteral("settings.") + QString::fromLatin1(f->key)
                                 : QStringLiteral("%1[%2].%3")
                                       .arg(doc::listName(kind))
                                       .arg(m_selected->second)
                                       .arg(QString::fromLatin1(f->key));
        QString current;
        try {
            current = fieldValueText(doc::fieldJson(scene, kind, m_selected ? m_selected->second : 0, *f));
        } catch (const doc::DocumentError&) {
            continue;
        }
        m_field->addItem(QString::fromUtf8(f->label), QStringList{path, current});
    }
    auto* addField = new QPushButton(tr("Add Field"), this);
    addField->setObjectName(QStringLiteral("addFieldButton"));
    addField->setEnabled(m_field->count() > 0);
    connect(addField, &QPushButton::clicked, this, &VariationsDialog::addFieldLine);
    fieldRow->addWidget(m_field, 1);
    fieldRow->addWidget(addField);
    form->addRow(tr("Field"), fieldRow);

    auto* frames = new QHBoxLayout;
    const int lastFrame = static_cast<int>(std::max<std::int64_t>(0, scene.settings.durationFrames - 1));
    m_first = new QSpinBox(this);
    m_first->setObjectName(QStringLiteral("firstFrame"));
    m_first->setRange(0, lastFrame);
    m_last = new QSpinBox(this);
    m_last->setObjectName(QStringLiteral("lastFrame"));
    m_last->setRange(0, lastFrame);
    m_last->setValue(lastFrame);
    frames->addWidget(m_first);
    frames->addWidget(new QLabel(tr("to"), this));
    frames->addWidget(m_last);
    frames->addStretch();
    form->addRow(tr("Frames"), frames);

    m_rank = new QComboBox(this);
    m_rank->setObjectName(QStringLiteral("rank"));
    m_rank->addItem(tr("Plausibility (mean g of the tested paths)"), QStringLiteral("plausibility"));
    m_rank->addItem(tr("Smoothness (worst velocity change)"), QStringLiteral("smoothness"));
    m_rank->addItem(tr("Travel (mean path length)"), QStringLiteral("travel"));
    if (!doc::wedgeTestsPlausibility(scene))
        m_rank->setCurrentIndex(1);
    form->addRow(tr("Rank by"), m_rank);
    layout->addLayout(form);

    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    layout->addWidget(m_progress);
    m_status = new QLabel(tr("Choose the fields and their values, then Run."), this);
    m_status->setObjectName(QStringLiteral("status"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("results"));
    m_list->setViewMode(QListView::IconMode);
    m_list->setIconSize(kThumbnail);
    m_list->setResizeMode(QListView::Adjust);
    m_list->setMovement(QListView::Static);
    m_list->setWordWrap(true);
    m_list->setGridSize(QSize(kThumbnail.width() + 60, kThumbnail.height() + 56));
    m_list->setMinimumSize(480, 220);
    layout->addWidget(m_list, 1);

    auto* buttons = new QDialogButtonBox(this);
    m_runButton = buttons->addButton(tr("Run"), QDialogButtonBox::ActionRole);
    m_runButton->setObjectName(QStringLiteral("runButton"));
    m_cancelButton = buttons->addButton(tr("Cancel Run"), QDialogButtonBox::ActionRole);
    m_cancelButton->setObjectName(QStringLiteral("cancelButton"));
    m_cancelButton->setEnabled(false);
    m_applyButton = buttons->addButton(tr("Apply"), QDialogButtonBox::ApplyRole);
    m_applyButton->setObjectName(QStringLiteral("applyButton"));
    m_applyButton->setEnabled(false);
    QPushButton* close = buttons->addButton(QDialogButtonBox::Close);
    layout->addWidget(buttons);
    connect(m_runButton, &QPushButton::clicked, this, [this] { start(); });
    connect(m_cancelButton, &QPushButton::clicked, this, &VariationsDialog::cancel);
    connect(m_applyButton, &QPushButton::clicked, this, [this] { apply(m_list->currentRow()); });
    connect(m_list, &QListWidget::itemDoubleClicked, this, [this] { apply(m_list->currentRow()); });
    connect(m_list, &QListWidget::currentRowChanged, this,
            [this](int row) { m_applyButton->setEnabled(!isRunning() && row >= 0 && row < int(m_results.size())); });
    connect(close, &QPushButton::clicked, this, &QDialog::reject);
    resize(640, 560);
}

VariationsDialog::~VariationsDialog()
{
    cancel();
    join();
}

void VariationsDialog::join()
{
    if (m_thread.joinable())
        m_thread.join();
}

void VariationsDialog::setVaries(const QStringList& lines)
{
    m_vary->setPlainText(lines.join(QLatin1Char('\n')));
}

void VariationsDialog::setFrameRange(int first, int last)
{
    m_first->setValue(first);
    m_last->setValue(last);
}

void VariationsDialog::setRank(doc::WedgeRank rank)
{
    m_rank->setCurrentIndex(m_rank->findData(doc::wedgeRankName(rank)));
}

QString VariationsDialog::status() const
{
    return m_status->text();
}

void VariationsDialog::addFieldLine()
{
    const QStringList data = m_field->currentData().toStringList();
    if (data.size() != 2)
        return;
    QString text = m_vary->toPlainText();
    if (!text.isEmpty() && !text.endsWith(QLatin1Char('\n')))
        text += QLatin1Char('\n');
    m_vary->setPlainText(text + data[0] + QLatin1Char('=') + data[1]);
    m_vary->setFocus();
    m_vary->moveCursor(QTextCursor::End);
}

bool VariationsDialog::start()
{
    if (isRunning())
        return false;
    join();
    const doc::Scene& scene = m_document->scene();
    std::vector<doc::WedgeVary> varies;
    std::vector<doc::WedgeVariation> variations;
    m_runRank = doc::wedgeRankOf(m_rank->currentData().toString()).value_or(doc::WedgeRank::Smoothness);
    const std::int64_t first = m_first->value();
    const std::int64_t last = m_last->value();
    try {
        for (const QString& line : m_vary->toPlainText().split(QLatin1Char('\n'))) {
            if (!line.trimmed().isEmpty())
                varies.push_back(doc::parseWedgeVary(line.trimmed(), scene));
        }
        if (varies.empty())
            throw doc::WedgeError(tr("Vary at least one field (a line such as forces[turbulence].strength=0.5:2:4)."));
        if (last < first)
            throw doc::WedgeError(tr("The last frame is before the first."));
        if (m_runRank == doc::WedgeRank::Plausibility && !doc::wedgeTestsPlausibility(scene))
            throw doc::WedgeError(tr("No keyframe tests plausibility: turn on a keyframe's plausibility, or rank by "
                                     "smoothness or travel."));
        const int count = doc::wedgeCombinationCount(varies);
        for (int i = 0; i < count; ++i)
            variations.push_back(doc::wedgeVariation(scene, varies, i));
    } catch (const doc::WedgeError& e) {
        m_status->setText(e.message());
        return false;
    }
    m_results.clear();
    m_list->clear();
    m_progress->setRange(0, static_cast<int>(variations.size()));
    m_progress->setValue(0);
    m_status->setText(tr("Running %n variation(s)…", nullptr, static_cast<int>(variations.size())));
    m_runButton->setEnabled(false);
    m_applyButton->setEnabled(false);
    m_cancelButton->setEnabled(true);
    m_vary->setReadOnly(true);

    m_cancel = std::make_shared<std::atomic<bool>>(false);
    const std::shared_ptr<std::atomic<bool>> cancelled = m_cancel;
    const QDir assetDir = m_assetDir;
    const int threads = std::max(1, QThread::idealThreadCount());
    m_thread = std::thread([this, cancelled, assetDir, threads, first, last, variations = std::move(variations)] {
        auto targets = std::make_shared<sim::TargetCache>();
        QString error;
        const int total = static_cast<int>(variations.size());
        try {
            for (int i = 0; i < total && !cancelled->load(); ++i) {
                const doc::WedgeVariation& v = variations[static_cast<std::size_t>(i)];
                const sim::SceneDef def = doc::toSceneDef(v.scene, assetDir);
                sim::WorldOptions options;
                options.threads = threads;
                options.targets = targets;
                sim::World world(def, options);
                doc::ExportRequest request;
                request.size = kThumbnail;
                const render::ExportDef look = doc::exportDefOf(v.scene, request);
                const std::int64_t shown = doc::wedgeThumbnailFrame(v.scene, first, last);
                doc::WedgeScorer scorer;
                Result result;
                for (std::int64_t frame = first; frame <= last && !cancelled->load(); ++frame) {
                    world.advanceTo(def.grid.frameToStep(frame));
                    scorer.addFrame(world.particles());
                    if (frame == shown) {
                        render::SplatRenderer renderer(look.render);
                        QString why;
                        result.thumbnail = renderer.render(render::ParticleView::fromBuffer(world.particles()),
                                                           look.cameraAt(frame), &why);
                    }
                }
                if (cancelled->load())
                    break;
                result.index = v.index;
                result.values = v.values;
                result.label = v.label;
                result.scores = scorer.finish(world, v.scene);
                QMetaObject::invokeMethod(
                    this, [this, result, i, total] { onVariationDone(result, i + 1, total); }, Qt::QueuedConnection);
            }
        } catch (const doc::DocumentError& e) {
            error = QString::fromStdString(e.what());
        } catch (const sim::ValidationError& e) {
            error = QString::fromStdString(e.what());
        } catch (const importers::ImportError& e) {
            error = QString::fromStdString(e.what());
        } catch (const geometry::ShapeError& e) {
            error = QString::fromStdString(e.what());
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        const bool completed = error.isEmpty() && !cancelled->load();
        QMetaObject::invokeMethod(this, [this, completed, error] { onRunEnded(completed, error); }, Qt::QueuedConnection);
    });
    return true;
}

void VariationsDialog::cancel()
{
    if (m_cancel)
        m_cancel->store(true);
}

void VariationsDialog::onVariationDone(Result result, int done, int total)
{
    result.score = result.scores.score(m_runRank);
    m_results.push_back(std::move(result));
    m_progress->setValue(done);
    m_status->setText(tr("Variation %1 of %2: %3").arg(done).arg(total).arg(m_results.back().label));
}

void VariationsDialog::onRunEnded(bool completed, const QString& error)
{
    join();
    m_runButton->setEnabled(true);
    m_cancelButton->setEnabled(false);
    m_vary->setReadOnly(false);
    if (!error.isEmpty()) {
        m_results.clear();
        m_status->setText(tr("The variations stopped: %1").arg(error));
    } else if (!completed) {
        m_results.clear();
        m_status->setText(tr("Cancelled; the document is unchanged."));
    } else {
        std::vector<std::optional<double>> scores;
        for (const Result& r : m_results)
            scores.push_back(r.score);
        std::vector<Result> ranked;
        for (const std::size_t i : doc::wedgeRanking(scores))
            ranked.push_back(m_results[i]);
        m_results = std::move(ranked);
        m_status->setText(tr("%n variation(s) ranked by %1, best first. Select one and Apply it.", nullptr,
                             static_cast<int>(m_results.size()))
                              .arg(doc::wedgeRankName(m_runRank)));
    }
    showResults();
    emit runFinished(completed);
}

void VariationsDialog::showResults()
{
    m_list->clear();
    for (std::size_t r = 0; r < m_results.size(); ++r) {
        const Result& result = m_results[r];
        const QString score = result.score ? QString::number(*result.score, 'f', 4) : tr("n/a");
        auto* item = new QListWidgetItem(QStringLiteral("#%1  %2\n%3").arg(r + 1).arg(score, result.label), m_list);
        if (!result.thumbnail.isNull())
            item->setIcon(QIcon(QPixmap::fromImage(result.thumbnail)));
        item->setToolTip(QString::fromUtf8(QJsonDocument(result.values).toJson(QJsonDocument::Compact)));
    }
    if (!m_results.empty())
        m_list->setCurrentRow(0);
}

bool VariationsDialog::apply(int rank)
{
    if (isRunning() || rank < 0 || rank >= static_cast<int>(m_results.size()))
        return false;
    const Result& result = m_results[static_cast<std::size_t>(rank)];
    QUndoStack* undo = m_document->undoStack();
    undo->beginMacro(tr("Apply Variation %1").arg(result.label));
    int pushed = 0;
    try {
        for (auto it = result.values.begin(); it != result.values.end(); ++it) {
            const doc::FieldAddress field = doc::resolveFieldPath(m_document->scene(), it.key());
            undo->push(doc::SetField::fromJson(m_document, field.kind, field.id, QString::fromLatin1(field.field->key),
                                               it.value()));
            ++pushed;
        }
    } catch (const doc::DocumentError& e) {
        undo->endMacro();
        if (pushed > 0)
            undo->undo(); // nothing of a refused variation stays
        m_status->setText(tr("Cannot apply it: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    undo->endMacro();
    m_status->setText(tr("Applied #%1 (%2); Undo takes it back.").arg(rank + 1).arg(result.label));
    return true;
}

} // namespace ks::ui
