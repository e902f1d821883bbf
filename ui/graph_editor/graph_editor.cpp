#include "graph_editor/graph_editor.h"

#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "graph_editor/animated_fields.h"
#include "graph_editor/graph_view.h"
#include "undo_gesture.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>

namespace ks::ui {

namespace {

const char* presetObjectName(Easing e)
{
    switch (e) {
    case Easing::Linear: return "graphEaseLinear";
    case Easing::EaseIn: return "graphEaseIn";
    case Easing::EaseOut: return "graphEaseOut";
    case Easing::EaseInOut: return "graphEaseInOut";
    case Easing::Hold: return "graphEaseHold";
    }
    return "";
}

} // namespace

GraphEditor::GraphEditor(doc::Document* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_gesture(std::make_unique<UndoGesture>(document->undoStack()))
{
    setObjectName(QStringLiteral("graphEditor"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    for (const Easing e : {Easing::Linear, Easing::EaseIn, Easing::EaseOut, Easing::EaseInOut, Easing::Hold}) {
        auto* b = new QToolButton(this);
        b->setText(easingName(e));
        b->setObjectName(QString::fromLatin1(presetObjectName(e)));
        b->setToolTip(tr("%1: the curve leaving each selected key").arg(easingName(e)));
        connect(b, &QToolButton::clicked, this, [this, e] { applyPreset(e); });
        bar->addWidget(b);
        m_presets.push_back(b);
    }
    bar->addSpacing(12);
    m_keyLabel = new QLabel(tr("Key:"), this);
    bar->addWidget(m_keyLabel);
    m_frameBox = new QDoubleSpinBox(this);
    m_frameBox->setObjectName(QStringLiteral("graphKeyFrame"));
    m_frameBox->setPrefix(tr("frame "));
    m_frameBox->setDecimals(0);
    m_frameBox->setRange(0, 1e6);
    m_frameBox->setKeyboardTracking(false);
    m_frameBox->setToolTip(tr("The selected key's frame"));
    m_valueBox = new QDoubleSpinBox(this);
    m_valueBox->setObjectName(QStringLiteral("graphKeyValue"));
    m_valueBox->setPrefix(tr("value "));
    m_valueBox->setDecimals(4);
    m_valueBox->setRange(-1e9, 1e9);
    m_valueBox->setKeyboardTracking(false);
    m_valueBox->setToolTip(tr("The selected key's value"));
    bar->addWidget(m_frameBox);
    bar->addWidget(m_valueBox);
    connect(m_frameBox, &QDoubleSpinBox::valueChanged, this, [this] { typeKey(true); });
    connect(m_valueBox, &QDoubleSpinBox::valueChanged, this, [this] { typeKey(false); });
    bar->addStretch(1);
    auto* frameAll = new QToolButton(this);
    frameAll->setObjectName(QStringLiteral("graphFrameAll"));
    frameAll->setText(tr("Frame All"));
    frameAll->setToolTip(tr("Fits every curve into the view (F in the graph)"));
    bar->addWidget(frameAll);
    layout->addLayout(bar);
    m_view = new GraphView(this);
    layout->addWidget(m_view, 1);
    connect(frameAll, &QToolButton::clicked, m_view, &GraphView::frameAll);
    connect(m_view, &GraphView::channelEdited, this, [this](int channel, const sim::Animation& a) {
        pushAnimation(channel, a, m_gesture->id(), tr("Edit %1 Curve").arg(QString::fromUtf8(m_fields[channel]->label)));
    });
    connect(m_view, &GraphView::gestureFinished, this, [this] {
        m_gesture->end();
        refresh();
    });
    connect(m_view, &GraphView::selectionChanged, this, &GraphEditor::showSelectedKey);
    connect(m_document, &doc::Document::changed, this, [this] { refresh(); });
    refresh();
}

GraphEditor::~GraphEditor() = default;

QToolButton* GraphEditor::presetButton(Easing easing) const
{
    return m_presets[static_cast<std::size_t>(easing)];
}

void GraphEditor::showItem(doc::ItemKind kind, std::uint32_t id, const QStringList& fields)
{
    if (kind == m_kind && id == m_id && fields == m_filter)
        return;
    m_kind = kind;
    m_id = id;
    m_filter = fields;
    m_view->setSelection({});
    refresh();
    m_view->frameAll();
}

void GraphEditor::setCurrentFrame(int frame)
{
    m_view->setCurrentFrame(frame);
}

void GraphEditor::refresh()
{
    const doc::Scene& scene = m_document->scene();
    QVector<GraphChannel> channels;
    m_fields.clear();
    const bool exists = m_kind == doc::ItemKind::Settings || fieldValue(scene, m_kind, m_id, *doc::fieldsOf(m_kind).front());
    if (exists)
        for (const doc::FieldInfo* f : animatableFields(scene, m_kind, m_id)) {
            if (!m_filter.isEmpty() && !m_filter.contains(QLatin1String(f->key)))
                continue; // a field row selected on the timeline: its curves only
            if (const sim::Animation* a = editableKeys(scene, m_kind, m_id, *f)) { // a driver: no curve
                GraphChannel ch;
                ch.label = QString::fromUtf8(f->label);
                ch.animation = *a;
                ch.componentNames = componentNames(*f);
                ch.lo = f->lo;
                ch.hi = f->hi;
                channels.push_back(ch);
                m_fields.push_back(f);
            }
        }
    QVector<int> markers;
    for (const doc::Marker& m : scene.settings.markers)
        markers.push_back(static_cast<int>(m.frame));
    m_view->setMarkers(markers);
    m_view->setChannels(channels);
    showSelectedKey();
}

void GraphEditor::pushAnimation(int channel, const sim::Animation& animation, int gesture, const QString& text)
{
    try {
        if (QUndoCommand* c = setAnimationCommand(m_document, m_kind, m_id, *m_fields[static_cast<std::size_t>(channel)],
                                                  animation, text, gesture))
            m_gesture->push(c, text);
    } catch (const doc::DocumentError& e) {
        emit message(describeError(m_document->scene(), e));
    }
}

void GraphEditor::applyPreset(Easing easing)
{
    bool any = false;
    for (int ch = 0; ch < static_cast<int>(m_fields.size()); ++ch) {
        const std::vector<int> keys = m_view->selectedKeys(ch);
        if (keys.empty())
            continue;
        const sim::Animation eased = applyEasing(m_view->channels()[ch].animation, keys, easing);
        if (!(eased == m_view->channels()[ch].animation)) {
            pushAnimation(ch, eased, m_gesture->id(), tr("%1 on %2 Keys").arg(easingName(easing)).arg(keys.size()));
            any = true;
        }
    }
    m_gesture->end();
    if (!any && m_view->selection().isEmpty())
        emit message(tr("Select keys in the graph first: the preset shapes the curve leaving each."));
    refresh();
}

void GraphEditor::showSelectedKey()
{
    // The boxes show (and type) the one selected key; with none or several they are off.
    const auto& sel = m_view->selection();
    const bool one = sel.size() == 1 && sel[0].channel < m_view->channels().size();
    m_refreshing = true;
    m_frameBox->setEnabled(one);
    m_valueBox->setEnabled(one);
    if (one) {
        const GraphChannel& ch = m_view->channels()[sel[0].channel];
        const sim::AnimationKey& k = ch.animation.keys[static_cast<std::size_t>(sel[0].key)];
        m_frameBox->setValue(k.time);
        m_valueBox->setRange(std::max(-1e9, ch.lo), std::min(1e9, ch.hi));
        m_valueBox->setValue(k.value[static_cast<std::size_t>(sel[0].component)]);
    }
    m_refreshing = false;
}

void GraphEditor::typeKey(bool frame)
{
    if (m_refreshing)
        return;
    const auto sel = m_view->selection();
    if (sel.size() != 1)
        return;
    sim::Animation a = m_view->channels()[sel[0].channel].animation;
    sim::AnimationKey& k = a.keys[static_cast<std::size_t>(sel[0].key)];
    if (frame)
        k.time = std::round(m_frameBox->value());
    else
        k.value[static_cast<std::size_t>(sel[0].component)] = m_valueBox->value();
    const QString field = QString::fromUtf8(m_fields[static_cast<std::size_t>(sel[0].channel)]->label);
    // A typed frame between other keys' frames is refused by the document (keys stay in order).
    pushAnimation(sel[0].channel, a, 0, frame ? tr("Move %1 Key to Frame %2").arg(field).arg(k.time)
                                             : tr("Set %1 Key Value").arg(field));
    m_gesture->end();
    refresh();
}

} // namespace ks::ui
