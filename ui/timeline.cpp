#include "timeline.h"

#include "number_format.h"
#include "timeline_waveform.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStyle>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <utility>

namespace ks::ui {

namespace {

constexpr double kMinPixelsPerFrame = 0.5;
/// How far past the scene's end a keyframe's arrival or hold may be dragged (the document's limit).
constexpr int kFarthestFrame = 100'000;
constexpr double kMaxPixelsPerFrame = 60.0;

/// Lanes under one group header: of one kind, or the scene's look and camera.
bool sameGroup(const TimelineLane& a, const TimelineLane& b)
{
    return a.kind == b.kind || (a.isScene() && b.isScene());
}

/// Ruler label spacing: the smallest "nice" step that keeps labels at least `minPixels` apart.
int labelStep(double pixelsPerFrame, double minPixels)
{
    static const int kSteps[] = {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1200, 3000, 6000};
    for (int step : kSteps)
        if (step * pixelsPerFrame >= minPixels)
            return step;
    return 12000;
}

} // namespace

QColor Timeline::segmentColor(int which, const QPalette& palette)
{
    // travel, hold, release, emission: distinct hues that read on light and dark palettes.
    static const QColor kColors[] = {QColor(70, 130, 220), QColor(60, 170, 110), QColor(220, 150, 60),
                                     QColor(150, 110, 210)};
    QColor c = kColors[std::clamp(which, 0, 3)];
    if (palette.base().color().lightness() < 128)
        c = c.lighter(125);
    return c;
}

Timeline::Timeline(QWidget* parent) : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumHeight(kRulerHeight + kLaneHeight * 2);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_frameBox = new QSpinBox(this);
    m_frameBox->setObjectName(QStringLiteral("timelineFrameBox"));
    m_frameBox->setRange(0, m_frameCount - 1);
    m_frameBox->setKeyboardTracking(false); // typing "120" visits 120, not 1 and 12 first
    m_frameBox->setToolTip(tr("Current frame: type a frame and press Enter"));
    m_frameBox->setGeometry(4, 4, 62, kScaleHeight - 8);
    // While the user types a frame, playback must not overwrite the digits: the box follows the
    // playhead only when it is not being typed in, and Enter (or leaving the box) jumps.
    // textEdited is the line edit's: only the user's keys (QSpinBox::textChanged comes with
    // valueChanged, not while typing without keyboard tracking).
    connect(m_frameBox->findChild<QLineEdit*>(), &QLineEdit::textEdited, this, [this] { m_frameBoxTyped = true; });
    connect(m_frameBox, &QSpinBox::valueChanged, this, [this](int frame) {
        m_frameBoxTyped = false;
        setCurrentFrame(frame);
    });
    connect(m_frameBox, &QSpinBox::editingFinished, this, [this] {
        if (!std::exchange(m_frameBoxTyped, false))
            return;
        setCurrentFrame(m_frameBox->value());
        const QSignalBlocker block(m_frameBox);
        m_frameBox->setValue(m_current);
    });
    m_vScroll = new QScrollBar(Qt::Vertical, this);
    m_vScroll->setObjectName(QStringLiteral("timelineLaneScroll"));
    m_vScroll->hide();
    connect(m_vScroll, &QScrollBar::valueChanged, this, qOverload<>(&QWidget::update));
    // Renaming a marker in place: Enter renames, Escape (or leaving it unchanged) keeps the name.
    m_markerEditor = new QLineEdit(this);
    m_markerEditor->setObjectName(QStringLiteral("timelineMarkerName"));
    m_markerEditor->hide();
    connect(m_markerEditor, &QLineEdit::editingFinished, this, [this] {
        if (m_renamingMarker < 0)
            return;
        const int frame = std::exchange(m_renamingMarker, -1);
        const QString name = m_markerEditor->text().trimmed();
        m_markerEditor->hide();
        setFocus();
        const auto it = std::find_if(m_markers.begin(), m_markers.end(),
                                     [&](const TimelineMarker& m) { return m.frame == frame; });
        if (it != m_markers.end() && !name.isEmpty() && name != it->name)
            emit markerRenamed(frame, name);
    });
}

void Timeline::setMarkers(const QVector<TimelineMarker>& markers)
{
    if (markers == m_markers)
        return;
    m_markers = markers;
    if (m_selectedMarker && std::none_of(m_markers.begin(), m_markers.end(),
                                         [&](const TimelineMarker& m) { return m.frame == *m_selectedMarker; }))
        m_selectedMarker.reset();
    update();
}

QRectF Timeline::markerFlag(int i) const
{
    const TimelineMarker& m = m_markers[i];
    const double x = frameToX(m.frame);
    const double w = std::min(140, fontMetrics().horizontalAdvance(m.name) + 10);
    return {x, double(kScaleHeight + 1), std::max(12.0, w), double(kMarkerStripHeight - 2)};
}

int Timeline::markerAtPoint(QPointF pos) const
{
    if (pos.y() < kScaleHeight || pos.y() >= kRulerHeight || pos.x() < kHeaderWidth)
        return -1;
    // The flag's pole (its frame) first, then its label; later markers are drawn over earlier ones.
    for (int i = static_cast<int>(m_markers.size()) - 1; i >= 0; --i)
        if (std::abs(pos.x() - frameToX(m_markers[i].frame)) <= 4.0)
            return i;
    for (int i = static_cast<int>(m_markers.size()) - 1; i >= 0; --i)
        if (markerFlag(i).contains(pos))
            return i;
    return -1;
}

void Timeline::startRenamingMarker(int frame)
{
    const auto it = std::find_if(m_markers.begin(), m_markers.end(),
                                 [&](const TimelineMarker& m) { return m.frame == frame; });
    if (it == m_markers.end())
        return;
    m_renamingMarker = frame;
    const QRectF flag = markerFlag(static_cast<int>(it - m_markers.begin()));
    m_markerEditor->setText(it->name);
    m_markerEditor->setGeometry(QRect(int(flag.left()), kScaleHeight - 6, 140, kMarkerStripHeight + 8));
    m_markerEditor->show();
    m_markerEditor->selectAll();
    m_markerEditor->setFocus();
}

int Timeline::snapToMarkers(int delta, std::initializer_list<int> frames) const
{
    int best = delta;
    double bestPixels = kSnapPixels + 1.0;
    for (const int f : frames)
        for (const TimelineMarker& m : m_markers) {
            const double pixels = std::abs(m.frame - (f + delta)) * m_pixelsPerFrame;
            if (pixels <= kSnapPixels && pixels < bestPixels) {
                bestPixels = pixels;
                best = m.frame - f;
            }
        }
    return best;
}

void Timeline::layoutRows()
{
    // Lanes come grouped by kind (keyframes, forces, sources, the scene's look and camera); each
    // group gets a header row. An expanded lane's field rows follow it.
    m_laneRow.clear();
    m_fieldRow.clear();
    m_headers.clear();
    int row = 0;
    for (int i = 0; i < m_lanes.size(); ++i) {
        if (i == 0 || !sameGroup(m_lanes[i], m_lanes[i - 1]))
            m_headers.push_back({row++, m_lanes[i].kind});
        m_laneRow.push_back(row++);
        QVector<int>& fields = m_fieldRow.emplace_back();
        if (isLaneExpanded(m_lanes[i].id))
            for (int f = 0; f < m_lanes[i].fields.size(); ++f)
                fields.push_back(row++);
    }
    m_rowCount = row;
}

void Timeline::setLaneExpanded(std::uint32_t id, bool expanded)
{
    if (expanded == isLaneExpanded(id))
        return;
    if (expanded)
        m_expanded.insert(id);
    else
        m_expanded.remove(id);
    // Selected keys in rows that are hidden now leave the selection.
    if (!expanded)
        m_selectedKeys.removeIf([&](const TimelineKeyRef& k) { return k.lane == id && !k.field.isEmpty(); });
    layoutRows();
    updateScrollRange();
    updateGeometry();
    update();
}

QRect Timeline::disclosureRect(int lane) const
{
    if (lane < 0 || lane >= m_lanes.size() || m_lanes[lane].fields.isEmpty())
        return {};
    return {2, laneTop(lane) + (kLaneHeight - 10) / 2, 10, 10};
}

int Timeline::fieldRowTop(int lane, int field) const
{
    if (lane < 0 || lane >= m_fieldRow.size() || field < 0 || field >= m_fieldRow[lane].size())
        return -1;
    return rowTop(m_fieldRow[lane][field]);
}

void Timeline::updateScrollRange()
{
    const int content = contentRows() * kLaneHeight;
    const int room = std::max(0, height() - kRulerHeight);
    const int extent = style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, m_vScroll);
    m_vScroll->setGeometry(width() - extent, kRulerHeight, extent, room);
    m_vScroll->setRange(0, std::max(0, content - room));
    m_vScroll->setPageStep(std::max(1, room));
    m_vScroll->setSingleStep(kLaneHeight);
    m_vScroll->setVisible(content > room);
}

void Timeline::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    updateScrollRange();
}

int Timeline::rowTop(int row) const
{
    return kRulerHeight + row * kLaneHeight - m_vScroll->value();
}

int Timeline::laneTop(int lane) const
{
    if (lane >= 0 && lane < m_laneRow.size())
        return rowTop(m_laneRow[lane]);
    return rowTop(contentRows());
}

void Timeline::setPlayRange(int in, int out)
{
    if (in >= 0 && out >= 0 && in > out)
        std::swap(in, out);
    if (in == m_in && out == m_out)
        return;
    m_in = in;
    m_out = out;
    update();
    emit playRangeChanged(m_in, m_out);
}

void Timeline::setInAtCurrent()
{
    setPlayRange(m_current, m_out >= 0 && m_out >= m_current ? m_out : m_frameCount - 1);
    emit playRangeEdited(m_in, m_out);
}

void Timeline::setOutAtCurrent()
{
    setPlayRange(m_in >= 0 && m_in <= m_current ? m_in : 0, m_current);
    emit playRangeEdited(m_in, m_out);
}

void Timeline::clearPlayRange()
{
    setPlayRange(-1, -1);
    emit playRangeEdited(m_in, m_out);
}

QVector<int> Timeline::keyFrames() const
{
    QVector<int> frames;
    for (const TimelineLane& l : m_lanes) {
        if (l.kind != TimelineLane::Kind::Keyframe)
            continue;
        frames << l.activation << l.arrival;
        if (l.hold > 0)
            frames << l.holdEnd();
    }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    return frames;
}

void Timeline::goToNextKey()
{
    const QVector<int> keys = keyFrames();
    const auto it = std::upper_bound(keys.begin(), keys.end(), m_current);
    if (it != keys.end())
        setCurrentFrame(*it);
}

void Timeline::goToPreviousKey()
{
    const QVector<int> keys = keyFrames();
    const auto it = std::lower_bound(keys.begin(), keys.end(), m_current);
    if (it != keys.begin())
        setCurrentFrame(*(it - 1));
}

QSize Timeline::sizeHint() const
{
    return {800, kRulerHeight + kLaneHeight * std::max(3, contentRows()) + 4};
}

void Timeline::setFps(int fps)
{
    m_fps = std::max(1, fps);
    update();
}

void Timeline::setFrameCount(int frames)
{
    m_frameCount = std::max(1, frames);
    {
        const QSignalBlocker block(m_frameBox); // not the user typing
        m_frameBox->setRange(0, m_frameCount - 1);
    }
    if (m_current >= m_frameCount)
        setCurrentFrame(m_frameCount - 1);
    if (m_out >= m_frameCount)
        setPlayRange(std::min(m_in, m_frameCount - 1), m_frameCount - 1);
    update();
}

void Timeline::setLanes(const QVector<TimelineLane>& lanes)
{
    // A drag in progress keeps going: the lanes usually changed because of it (the document
    // applied the live edit). If the dragged lane is gone, the gesture ends.
    if (m_drag != DragPart::None && m_drag != DragPart::Scrub &&
        (m_dragLane >= lanes.size() || lanes[m_dragLane].id != m_dragOrigin.id))
        m_drag = DragPart::None;
    m_lanes = lanes;
    // Selected keys that are gone (removed, or moved by the document) leave the selection.
    m_selectedKeys.removeIf([&](const TimelineKeyRef& k) {
        return std::none_of(m_lanes.begin(), m_lanes.end(), [&](const TimelineLane& l) {
            if (l.id != k.lane)
                return false;
            if (k.field.isEmpty())
                return l.animationKeys.contains(k.frame);
            return isLaneExpanded(l.id) &&
                   std::any_of(l.fields.begin(), l.fields.end(), [&](const TimelineFieldRow& r) {
                       return r.field == k.field && r.keys.contains(k.frame);
                   });
        });
    });
    layoutRows();
    updateScrollRange();
    updateGeometry();
    update();
}

void Timeline::setWaveform(TimelineWaveform* waveform)
{
    if (m_waveform)
        disconnect(m_waveform, nullptr, this, nullptr);
    m_waveform = waveform;
    if (waveform)
        connect(waveform, &TimelineWaveform::changed, this, qOverload<>(&QWidget::update));
    update();
}

void Timeline::setCachedFrames(const QVector<int>& frames)
{
    m_cached = frames;
    update();
}

void Timeline::setSelectedLane(std::optional<std::uint32_t> id)
{
    if (id != m_selected)
        m_selectedField.clear();
    m_selected = id;
    // A lane selected elsewhere (a new keyframe, the canvas) is scrolled into view.
    for (int i = 0; i < m_lanes.size(); ++i) {
        if (m_lanes[i].id != id)
            continue;
        const int top = m_laneRow[i] * kLaneHeight;
        const int room = std::max(kLaneHeight, height() - kRulerHeight);
        const bool firstOfGroup = i == 0 || !sameGroup(m_lanes[i - 1], m_lanes[i]);
        if (top < m_vScroll->value())
            m_vScroll->setValue(firstOfGroup ? top - kLaneHeight : top); // with its group's header
        else if (top + kLaneHeight > m_vScroll->value() + room)
            m_vScroll->setValue(top + kLaneHeight - room);
    }
    update();
}

void Timeline::setPixelsPerFrame(double ppf)
{
    if (!std::isfinite(ppf))
        return;
    m_pixelsPerFrame = std::clamp(ppf, kMinPixelsPerFrame, kMaxPixelsPerFrame);
    update();
}

double Timeline::frameToX(double frame) const
{
    return kHeaderWidth + (frame - m_firstFrame + 0.5) * m_pixelsPerFrame;
}

int Timeline::xToFrame(double x) const
{
    const double frame = (x - kHeaderWidth) / m_pixelsPerFrame + m_firstFrame - 0.5;
    return std::clamp(static_cast<int>(std::lround(frame)), 0, m_frameCount - 1);
}

void Timeline::setCurrentFrame(int frame)
{
    frame = std::clamp(frame, 0, m_frameCount - 1);
    if (frame == m_current)
        return;
    m_current = frame;
    if (!m_frameBoxTyped) {
        const QSignalBlocker block(m_frameBox);
        m_frameBox->setValue(frame);
    }
    ensureVisible(frame);
    update();
    emit currentFrameChanged(frame);
}

void Timeline::ensureVisible(int frame)
{
    const double visible = (width() - kHeaderWidth) / m_pixelsPerFrame;
    if (visible <= 1.0)
        return;
    if (frame < m_firstFrame)
        m_firstFrame = frame;
    else if (frame > m_firstFrame + visible - 1.0)
        m_firstFrame = frame - visible + 1.0;
}

int Timeline::laneAt(double y, int* field) const
{
    if (field)
        *field = -1;
    if (y < kRulerHeight)
        return -1;
    const int row = static_cast<int>(std::floor((y - kRulerHeight + m_vScroll->value()) / kLaneHeight));
    for (int i = 0; i < m_laneRow.size(); ++i) {
        if (m_laneRow[i] == row)
            return i;
        if (const qsizetype f = m_fieldRow[i].indexOf(row); f >= 0) {
            if (field)
                *field = static_cast<int>(f);
            return i;
        }
    }
    return -1;
}

QPointF Timeline::animationKeyPoint(int lane, int key, int field) const
{
    // The lane's own diamonds sit along its bottom edge (a look or camera lane, without a span: in
    // its middle); a field row's in its middle.
    if (field >= 0)
        return {frameToX(m_lanes[lane].fields[field].keys[key]),
                fieldRowTop(lane, field) + kLaneHeight / 2.0};
    const TimelineLane& l = m_lanes[lane];
    return {frameToX(l.animationKeys[key]), laneTop(lane) + (l.isScene() ? kLaneHeight / 2.0 : kLaneHeight - 6.0)};
}

void Timeline::setSelectedAnimationKeys(const QVector<TimelineKeyRef>& keys)
{
    m_selectedKeys = keys;
    update();
}

bool Timeline::isSelected(const TimelineKeyRef& key) const
{
    return m_selectedKeys.contains(key);
}

QVector<TimelineKeyRef> Timeline::keysInBox() const
{
    const QRectF box = QRectF(m_boxFrom, m_boxTo).normalized().adjusted(-4.5, -4.5, 4.5, 4.5);
    QVector<TimelineKeyRef> keys;
    for (int i = 0; i < m_lanes.size(); ++i) {
        for (int k = 0; k < m_lanes[i].animationKeys.size(); ++k)
            if (box.contains(animationKeyPoint(i, k)))
                keys.push_back({m_lanes[i].id, m_lanes[i].animationKeys[k]});
        for (int f = 0; f < m_fieldRow[i].size(); ++f) {
            const TimelineFieldRow& row = m_lanes[i].fields[f];
            for (int k = 0; k < row.keys.size(); ++k)
                if (box.contains(animationKeyPoint(i, k, f)))
                    keys.push_back({m_lanes[i].id, row.keys[k], row.field});
        }
    }
    return keys;
}

Timeline::Hit Timeline::hitTest(QPointF pos) const
{
    if (pos.y() < kRulerHeight)
        return {-1, DragPart::Scrub};
    int field = -1;
    const int lane = laneAt(pos.y(), &field);
    if (lane < 0 || pos.x() < kHeaderWidth)
        return {lane, DragPart::None, -1, field};
    const TimelineLane& l = m_lanes[lane];
    if (field >= 0) {
        // A field row holds only that field's keys, along its middle.
        const QVector<int>& keys = l.fields[field].keys;
        int best = -1;
        double bestDistance = 5.0;
        for (int i = 0; i < keys.size(); ++i) {
            const double d = std::abs(pos.x() - frameToX(keys[i]));
            if (d <= bestDistance) {
                best = i;
                bestDistance = d;
            }
        }
        return {lane, best >= 0 ? DragPart::AnimationKey : DragPart::None, best, field};
    }
    // Animation keys sit along the lane's bottom edge, over the segments' edges there; a look or
    // camera lane has nothing else: its keys are taken at any height of the row.
    if (!l.animationKeys.isEmpty() && (l.isScene() || pos.y() >= laneTop(lane) + kLaneHeight * 0.55)) {
        const double reach = l.isScene() ? kEdgeGrab + 2.0 : 5.0;
        int best = -1;
        double bestDistance = reach;
        for (int i = 0; i < l.animationKeys.size(); ++i) {
            const double d = std::abs(pos.x() - frameToX(l.animationKeys[i]));
            if (d <= bestDistance) {
                best = i;
                bestDistance = d;
            }
        }
        if (best >= 0)
            return {lane, DragPart::AnimationKey, best};
    }
    if (l.isScene())
        return {lane, DragPart::None};
    const auto near = [&](int frame) { return std::abs(pos.x() - frameToX(frame - 0.5)) <= kEdgeGrab; };
    // Later edges first: when segments are short, the user most often wants to extend the end.
    if (l.release > 0 && near(l.releaseEnd()))
        return {lane, DragPart::ReleaseEnd};
    if (l.hold > 0 && near(l.holdEnd()))
        return {lane, DragPart::HoldEnd};
    if (l.endEdge && near(l.arrival))
        return {lane, DragPart::Arrival};
    if (l.startEdge && near(l.activation))
        return {lane, DragPart::Activation};
    // An edge that does not retime is part of the body (a one-frame emission is all edges).
    const double left = frameToX(l.activation - 0.5) - (l.startEdge ? 0.0 : kEdgeGrab);
    const double right = frameToX(std::max(l.releaseEnd(), l.arrival) - 0.5) + (l.endEdge ? 0.0 : kEdgeGrab);
    if (pos.x() > left && pos.x() < right)
        return {lane, DragPart::Body};
    return {lane, DragPart::None};
}

void Timeline::applyDrag(int delta)
{
    TimelineLane l = m_dragOrigin;
    const int last = m_frameCount - 1;
    const bool growing = l.kind == TimelineLane::Kind::Keyframe;
    // An edge (or the body's ends, or a key) that comes near a marker lands on it.
    switch (m_drag) {
    case DragPart::Body: delta = snapToMarkers(delta, {l.activation, l.arrival}); break;
    case DragPart::Activation: delta = snapToMarkers(delta, {l.activation}); break;
    case DragPart::Arrival: delta = snapToMarkers(delta, {l.arrival}); break;
    case DragPart::HoldEnd: delta = snapToMarkers(delta, {l.holdEnd()}); break;
    case DragPart::ReleaseEnd: delta = snapToMarkers(delta, {l.releaseEnd()}); break;
    case DragPart::AnimationKey: {
        const QVector<int>& keys = m_dragField >= 0 ? l.fields[m_dragField].keys : l.animationKeys;
        delta = snapToMarkers(delta, {keys[static_cast<qsizetype>(m_dragKey)]});
        break;
    }
    default: break;
    }
    switch (m_drag) {
    case DragPart::Body: {
        // Clamp the shift so the whole lane stays inside the timeline.
        const int lo = -l.activation;
        const int hi = last - std::max(l.releaseEnd(), l.arrival);
        delta = std::clamp(delta, std::min(lo, 0), std::max(hi, 0));
        l.activation += delta;
        l.arrival += delta;
        break;
    }
    case DragPart::Activation:
        l.activation = std::clamp(l.activation + delta, 0, l.arrival - 1);
        break;
    case DragPart::Arrival:
        // Moving arrival keeps hold and release durations: the tail follows. A keyframe may end
        // past the last frame: the document extends the scene then (doc::SetField), as typing does.
        l.arrival = std::clamp(l.arrival + delta, l.activation + 1, growing ? kFarthestFrame : last);
        break;
    case DragPart::HoldEnd:
        l.hold = std::clamp(l.hold + delta, 0, (growing ? kFarthestFrame : last) - l.arrival);
        break;
    case DragPart::ReleaseEnd:
        l.release = std::clamp(l.release + delta, 0, last - l.holdEnd());
        break;
    case DragPart::AnimationKey: {
        // Shown moving; the document moves the keys on release (animationKeyMoved). A key stays
        // between its neighbours: keys keep their order and never share a frame.
        QVector<int>& keys = m_dragField >= 0 ? l.fields[m_dragField].keys : l.animationKeys;
        const auto i = static_cast<qsizetype>(m_dragKey);
        const int lo = i > 0 ? keys[i - 1] + 1 : 0;
        const int hi = i + 1 < keys.size() ? keys[i + 1] - 1 : last;
        keys[i] = std::clamp(keys[i] + delta, lo, std::max(lo, hi));
        if (!(l == m_lanes[m_dragLane])) {
            m_lanes[m_dragLane] = l;
            update();
        }
        return;
    }
    default:
        return;
    }
    if (l == m_lanes[m_dragLane])
        return;
    m_lanes[m_dragLane] = l;
    update();
    emit laneEdited(l, false);
}

void Timeline::mousePressEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton) {
        QWidget::mousePressEvent(event);
        return;
    }
    if (const int marker = markerAtPoint(event->position()); marker >= 0) {
        m_selectedMarker = m_markers[marker].frame;
        m_drag = DragPart::Marker;
        m_dragMarkerFrom = m_dragMarkerNow = m_markers[marker].frame;
        m_dragStartFrame = static_cast<int>(
            std::lround((event->position().x() - kHeaderWidth) / m_pixelsPerFrame + m_firstFrame));
        update();
        return;
    }
    m_selectedMarker.reset();
    const Hit hit = hitTest(event->position());
    if (hit.field < 0 && disclosureRect(hit.lane).contains(event->position().toPoint())) {
        setLaneExpanded(m_lanes[hit.lane].id, !isLaneExpanded(m_lanes[hit.lane].id));
        return;
    }
    const bool inLanes = event->position().y() >= kRulerHeight && event->position().x() >= kHeaderWidth;
    // Animation keys (issue 25): Shift+drag off a key boxes keys in; a click on a key selects it
    // (Shift / Ctrl+click adds or removes it); a click elsewhere clears the selection.
    if (inLanes && (event->modifiers() & Qt::ShiftModifier) && hit.part != DragPart::AnimationKey) {
        m_drag = DragPart::KeyBox;
        m_boxFrom = m_boxTo = event->position();
        update();
        return;
    }
    if (hit.part == DragPart::AnimationKey) {
        const TimelineLane& l = m_lanes[hit.lane];
        const TimelineKeyRef key = hit.field >= 0 ? TimelineKeyRef{l.id, l.fields[hit.field].keys[hit.key],
                                                                   l.fields[hit.field].field}
                                                  : TimelineKeyRef{l.id, l.animationKeys[hit.key]};
        if (event->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier)) {
            if (!m_selectedKeys.removeOne(key))
                m_selectedKeys.push_back(key);
            update();
            return;
        }
        if (!isSelected(key))
            m_selectedKeys = {key};
        update();
    } else if (!m_selectedKeys.isEmpty()) {
        m_selectedKeys.clear();
        update();
    }
    if (hit.part == DragPart::Scrub) {
        m_drag = DragPart::Scrub;
        setCurrentFrame(xToFrame(event->position().x()));
        return;
    }
    if (hit.lane >= 0) {
        // The lane is selected (an item's in the other views too), then the row clicked: the graph
        // editor shows its curves, a field row's only that field's.
        const TimelineLane lane = m_lanes[hit.lane];
        const QString field = hit.field >= 0 ? lane.fields[hit.field].field : QString();
        m_selected = lane.id;
        if (!lane.isScene())
            emit laneSelected(lane);
        emit rowSelected(lane, field);
        m_selected = lane.id;
        m_selectedField = field;
        update();
    }
    // (the views told of the selection may have given the timeline new lanes meanwhile)
    if (hit.lane >= 0 && hit.lane < m_lanes.size() && hit.part != DragPart::None) {
        m_drag = hit.part;
        m_dragLane = hit.lane;
        m_dragKey = hit.key;
        m_dragField = hit.field;
        m_dragOrigin = m_lanes[hit.lane];
        m_dragStartFrame = static_cast<int>(
            std::lround((event->position().x() - kHeaderWidth) / m_pixelsPerFrame + m_firstFrame));
    } else if (event->position().x() >= kHeaderWidth) {
        // Clicking empty lane space also scrubs: the ruler is a thin target.
        m_drag = DragPart::Scrub;
        setCurrentFrame(xToFrame(event->position().x()));
    }
}

void Timeline::mouseMoveEvent(QMouseEvent* event)
{
    if (m_drag == DragPart::Marker) {
        // A marker moves by whole frames, inside the shot, never onto another marker.
        const int frameNow = static_cast<int>(
            std::lround((event->position().x() - kHeaderWidth) / m_pixelsPerFrame + m_firstFrame));
        const int to = std::clamp(m_dragMarkerFrom + frameNow - m_dragStartFrame, 0, m_frameCount - 1);
        const bool taken = std::any_of(m_markers.begin(), m_markers.end(), [&](const TimelineMarker& m) {
            return m.frame == to && m.frame != m_dragMarkerNow;
        });
        if (!taken && to != m_dragMarkerNow) {
            for (TimelineMarker& m : m_markers)
                if (m.frame == m_dragMarkerNow)
                    m.frame = to;
            std::sort(m_markers.begin(), m_markers.end(),
                      [](const TimelineMarker& a, const TimelineMarker& b) { return a.frame < b.frame; });
            m_dragMarkerNow = to;
            m_selectedMarker = to;
            update();
        }
        return;
    }
    if (m_drag == DragPart::None) {
        if (markerAtPoint(event->position()) >= 0) {
            setCursor(Qt::SizeHorCursor);
            return;
        }
        const DragPart part = hitTest(event->position()).part;
        const bool edge = part == DragPart::Activation || part == DragPart::Arrival || part == DragPart::HoldEnd ||
                          part == DragPart::ReleaseEnd || part == DragPart::AnimationKey;
        setCursor(edge ? Qt::SizeHorCursor : part == DragPart::Body ? Qt::OpenHandCursor : Qt::ArrowCursor);
        return;
    }
    if (m_drag == DragPart::Scrub) {
        setCurrentFrame(xToFrame(event->position().x()));
        return;
    }
    if (m_drag == DragPart::KeyBox) {
        m_boxTo = event->position();
        update();
        return;
    }
    const int frameNow = static_cast<int>(
        std::lround((event->position().x() - kHeaderWidth) / m_pixelsPerFrame + m_firstFrame));
    applyDrag(frameNow - m_dragStartFrame);
}

void Timeline::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton)
        return;
    const DragPart was = m_drag;
    m_drag = DragPart::None;
    if (was == DragPart::Marker) {
        if (m_dragMarkerNow != m_dragMarkerFrom)
            emit markerMoved(m_dragMarkerFrom, m_dragMarkerNow);
        return;
    }
    if (was == DragPart::KeyBox) {
        m_boxTo = event->position();
        m_selectedKeys = keysInBox();
        update();
        return;
    }
    if (was == DragPart::AnimationKey) {
        const int lane = std::exchange(m_dragLane, -1);
        if (lane >= 0 && lane < m_lanes.size() && !(m_lanes[lane] == m_dragOrigin)) {
            const auto i = static_cast<qsizetype>(m_dragKey);
            const int f = m_dragField;
            const QString field = f >= 0 ? m_dragOrigin.fields[f].field : QString();
            const int from = f >= 0 ? m_dragOrigin.fields[f].keys[i] : m_dragOrigin.animationKeys[i];
            const int to = f >= 0 ? m_lanes[lane].fields[f].keys[i] : m_lanes[lane].animationKeys[i];
            // The moved key stays selected at its new frame.
            for (TimelineKeyRef& k : m_selectedKeys)
                if (k.lane == m_dragOrigin.id && k.frame == from && k.field == field)
                    k.frame = to;
            emit animationKeyMoved(m_dragOrigin, field, from, to);
        }
        return;
    }
    if (was != DragPart::None && was != DragPart::Scrub && m_dragLane >= 0 && m_dragLane < m_lanes.size() &&
        !(m_lanes[m_dragLane] == m_dragOrigin))
        emit laneEdited(m_lanes[m_dragLane], true);
    m_dragLane = -1;
}

void Timeline::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (const int marker = markerAtPoint(event->position()); marker >= 0) {
        startRenamingMarker(m_markers[marker].frame);
        return;
    }
    if (event->position().y() >= kRulerHeight && event->position().x() >= kHeaderWidth &&
        hitTest(event->position()).part == DragPart::None)
        emit addKeyframeRequested(xToFrame(event->position().x()));
}

void Timeline::wheelEvent(QWheelEvent* event)
{
    // Shift turns a vertical wheel into a horizontal one on some platforms.
    const QPoint delta = event->angleDelta();
    const double notches = (delta.y() != 0 ? delta.y() : delta.x()) / 120.0;
    if (event->modifiers() & Qt::ControlModifier) {
        const double anchorFrame = (event->position().x() - kHeaderWidth) / m_pixelsPerFrame + m_firstFrame;
        setPixelsPerFrame(m_pixelsPerFrame * std::pow(1.2, notches));
        m_firstFrame = std::max(0.0, anchorFrame - (event->position().x() - kHeaderWidth) / m_pixelsPerFrame);
    } else if (!(event->modifiers() & Qt::ShiftModifier) && m_vScroll->isVisible() &&
               event->position().y() >= kRulerHeight) {
        // Lanes that do not fit: the wheel scrolls them; Shift+wheel still pans time.
        m_vScroll->setValue(m_vScroll->value() - static_cast<int>(std::lround(notches * 3 * kLaneHeight)));
    } else {
        const double step = 40.0 / m_pixelsPerFrame;
        m_firstFrame = std::clamp(m_firstFrame - notches * step, 0.0, std::max(0.0, m_frameCount - 1.0));
    }
    update();
    event->accept();
}

bool Timeline::event(QEvent* event)
{
    // With a marker selected, Delete and F2 are the marker's, not Edit > Delete's (the item's).
    if (event->type() == QEvent::ShortcutOverride && m_selectedMarker) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        if (key == Qt::Key_Delete || key == Qt::Key_Backspace || key == Qt::Key_F2) {
            event->accept();
            return true;
        }
    }
    // With animation keys selected, Delete and Copy are the keys'; Paste is theirs once keys are
    // copied (else Edit's, for items).
    if (event->type() == QEvent::ShortcutOverride && !m_selectedMarker) {
        const auto* key = static_cast<QKeyEvent*>(event);
        const bool keys = !m_selectedKeys.isEmpty();
        if ((keys && (key->key() == Qt::Key_Delete || key->key() == Qt::Key_Backspace || key->matches(QKeySequence::Copy)))
            || (m_keysCopied && key->matches(QKeySequence::Paste))) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void Timeline::keyPressEvent(QKeyEvent* event)
{
    if (event->matches(QKeySequence::Copy) && !m_selectedKeys.isEmpty()) {
        emit animationKeysCopyRequested(m_selectedKeys);
        event->accept();
        return;
    }
    if (event->matches(QKeySequence::Paste) && m_keysCopied) {
        emit animationKeysPasteRequested(m_current);
        event->accept();
        return;
    }
    switch (event->key()) {
    case Qt::Key_Space:
        emit playPauseRequested();
        break;
    case Qt::Key_Left:
        setCurrentFrame(m_current - 1);
        break;
    case Qt::Key_Right:
        setCurrentFrame(m_current + 1);
        break;
    case Qt::Key_Home:
        setCurrentFrame(0);
        break;
    case Qt::Key_End:
        setCurrentFrame(m_frameCount - 1);
        break;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        if (!m_selectedMarker && !m_selectedKeys.isEmpty()) {
            emit animationKeysDeleteRequested(std::exchange(m_selectedKeys, {}));
            update();
            break;
        }
        if (!m_selectedMarker) {
            QWidget::keyPressEvent(event);
            return;
        }
        emit markerDeleteRequested(*m_selectedMarker);
        break;
    case Qt::Key_F2:
        if (m_selectedMarker)
            startRenamingMarker(*m_selectedMarker);
        break;
    case Qt::Key_U:
        // After Effects' U: the selected lane's animated fields shown, or hidden again.
        if (m_selected)
            setLaneExpanded(*m_selected, !isLaneExpanded(*m_selected));
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

void Timeline::contextMenuEvent(QContextMenuEvent* event)
{
    const int frame = xToFrame(event->pos().x());
    const int lane = laneAt(event->pos().y());
    QMenu menu(this);
    if (const int marker = markerAtPoint(event->pos()); marker >= 0) {
        const TimelineMarker m = m_markers[marker];
        menu.addAction(tr("Rename Marker “%1”…").arg(m.name), this, [this, m] { startRenamingMarker(m.frame); });
        menu.addAction(tr("Delete Marker “%1”").arg(m.name), this, [this, m] { emit markerDeleteRequested(m.frame); });
        menu.addAction(tr("Move Playhead to Marker"), this, [this, m] { setCurrentFrame(m.frame); });
        menu.exec(event->globalPos());
        return;
    }
    menu.addAction(tr("Add Marker at Frame %1").arg(frame), this, [this, frame] { emit addMarkerRequested(frame); });
    menu.addAction(tr("Add Keyframe at Frame %1").arg(frame), this,
                   [this, frame] { emit addKeyframeRequested(frame); });
    menu.addAction(tr("Move Playhead Here"), this, [this, frame] { setCurrentFrame(frame); });
    menu.addAction(tr("Play From Here (In)"), this, [this, frame] {
        setCurrentFrame(frame);
        setInAtCurrent();
    });
    menu.addAction(tr("Play Up To Here (Out)"), this, [this, frame] {
        setCurrentFrame(frame);
        setOutAtCurrent();
    });
    if (m_in >= 0)
        menu.addAction(tr("Clear Play Range"), this, &Timeline::clearPlayRange);
    if (lane >= 0) {
        const TimelineLane l = m_lanes[lane];
        menu.addSeparator();
        if (!l.isScene()) { // the look and camera lanes have no span, and are not deleted
            menu.addAction(tr("Go to Activation (%1)").arg(l.activation), this,
                           [this, l] { setCurrentFrame(l.activation); });
            menu.addAction(tr("Go to Arrival (%1)").arg(l.arrival), this,
                           [this, l] { setCurrentFrame(l.arrival); });
            menu.addAction(tr("Delete \"%1\"").arg(l.label), this, [this, l] { emit deleteLaneRequested(l); });
        }
        if (!l.fields.isEmpty()) {
            const bool expanded = isLaneExpanded(l.id);
            menu.addAction(expanded ? tr("Hide Animated Fields") : tr("Show Animated Fields"), this,
                           [this, l, expanded] { setLaneExpanded(l.id, !expanded); });
        }
    }
    menu.exec(event->globalPos());
}

void Timeline::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    paintLanes(p);
    paintRuler(p);
    paintMarkers(p);
    if (m_in >= 0 && m_out >= 0) {
        // Outside the play range: shaded, with a bracket at each end on the ruler.
        const QColor shade =
            palette().base().color().lightness() < 128 ? QColor(0, 0, 0, 110) : QColor(0, 0, 0, 45);
        const double inX = std::max<double>(kHeaderWidth, frameToX(m_in - 0.5));
        const double outX = std::max<double>(kHeaderWidth, frameToX(m_out + 0.5));
        p.fillRect(QRectF(kHeaderWidth, 0, inX - kHeaderWidth, height()), shade);
        p.fillRect(QRectF(outX, 0, std::max(0.0, width() - outX), height()), shade);
        const QColor bracket = segmentColor(2, palette());
        p.setPen(QPen(bracket, 2.0));
        for (const double x : {inX, outX})
            if (x > kHeaderWidth)
                p.drawLine(QPointF(x, 0), QPointF(x, kScaleHeight));
    }
    // Playhead over everything.
    const double x = frameToX(m_current);
    if (x >= kHeaderWidth) {
        p.setPen(QPen(QColor(230, 60, 60), 1.5));
        p.drawLine(QPointF(x, 0), QPointF(x, height()));
        QPolygonF head;
        head << QPointF(x - 5, 0) << QPointF(x + 5, 0) << QPointF(x, 7);
        p.setBrush(QColor(230, 60, 60));
        p.drawPolygon(head);
    }
}

void Timeline::paintRuler(QPainter& p)
{
    const QPalette& pal = palette();
    p.fillRect(QRect(0, 0, width(), kRulerHeight), pal.button());
    p.setPen(pal.buttonText().color());
    // The frame box sits at the left of the corner; the time of the playhead beside it.
    const int textLeft = m_frameBox->geometry().right() + 4;
    p.drawText(QRect(textLeft, 0, kHeaderWidth - textLeft - 2, kScaleHeight),
               Qt::AlignVCenter | Qt::AlignLeft, formatSeconds(m_current, m_fps));
    p.save();
    p.setClipRect(QRect(kHeaderWidth, 0, width() - kHeaderWidth, kRulerHeight));
    if (m_waveform)
        m_waveform->paint(p, *this, QRect(kHeaderWidth, 0, width() - kHeaderWidth, kScaleHeight));
    const int step = labelStep(m_pixelsPerFrame, 48.0);
    const int minor = std::max(1, step / 5);
    const int first = std::max(0, static_cast<int>(m_firstFrame) - 1);
    const int last = std::min(m_frameCount - 1, xToFrame(width()) + 1);
    QFont small = p.font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
    p.setFont(small);
    for (int f = first - first % minor; f <= last; f += minor) {
        const double x = frameToX(f);
        const bool major = f % step == 0;
        p.drawLine(QPointF(x, kScaleHeight - (major ? 10 : 4)), QPointF(x, kScaleHeight));
        if (major) {
            p.drawText(QPointF(x + 2, 11), formatFrames(f));
            p.drawText(QPointF(x + 2, 22), formatSeconds(f, m_fps));
        }
    }
    // Cached checkpoints: scrubbing near them is instant.
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(60, 170, 110));
    for (int f : m_cached) {
        const double x = frameToX(f);
        p.drawRect(QRectF(x - 1, kScaleHeight - 3, 3, 3));
    }
    p.restore();
    p.setPen(pal.mid().color());
    p.drawLine(0, kRulerHeight - 1, width(), kRulerHeight - 1);
}

void Timeline::paintMarkers(QPainter& p)
{
    const QPalette& pal = palette();
    p.save();
    p.setPen(pal.mid().color());
    p.drawText(QRect(6, kScaleHeight, kHeaderWidth - 8, kMarkerStripHeight), Qt::AlignVCenter | Qt::AlignLeft,
               tr("Markers"));
    p.setClipRect(QRect(kHeaderWidth, 0, width() - kHeaderWidth, height()));
    QFont small = p.font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.85));
    p.setFont(small);
    const QColor flagColour(235, 190, 40);
    for (int i = 0; i < m_markers.size(); ++i) {
        const double x = frameToX(m_markers[i].frame);
        const bool selected = m_selectedMarker == m_markers[i].frame;
        // A faint line down the lanes, so edges can be lined up with it by eye too.
        QPen line(flagColour.darker(selected ? 100 : 130), 1.0, Qt::DashLine);
        p.setPen(line);
        p.drawLine(QPointF(x, kRulerHeight), QPointF(x, height()));
        const QRectF flag = markerFlag(i);
        p.setPen(QPen(flagColour.darker(160), selected ? 2.0 : 1.0));
        p.setBrush(selected ? flagColour.lighter(120) : flagColour);
        p.drawRect(flag);
        p.setPen(QColor(20, 20, 20));
        p.drawText(flag.adjusted(4, 0, -2, 0), Qt::AlignVCenter | Qt::AlignLeft,
                   QFontMetrics(small).elidedText(m_markers[i].name, Qt::ElideRight, int(flag.width()) - 6));
    }
    p.restore();
    p.setPen(pal.mid().color());
    p.drawLine(0, kRulerHeight - 1, width(), kRulerHeight - 1);
}

void Timeline::paintKeyDiamond(QPainter& p, QPointF c, bool selected) const
{
    const QPalette& pal = palette();
    QPolygonF d;
    d << c + QPointF(0, -4.5) << c + QPointF(4.5, 0) << c + QPointF(0, 4.5) << c + QPointF(-4.5, 0);
    // Selected keys: the palette's highlight with a bright outline.
    p.setPen(selected ? QPen(pal.highlightedText().color(), 1.5) : QPen(QColor(120, 80, 0), 1.0));
    p.setBrush(selected ? pal.highlight().color() : QColor(245, 185, 40));
    p.drawPolygon(d);
}

void Timeline::paintFieldRows(QPainter& p, int lane)
{
    // An expanded lane's fields: a row each, indented under the lane's label, with its keys only.
    const QPalette& pal = palette();
    const TimelineLane& l = m_lanes[lane];
    for (int f = 0; f < m_fieldRow[lane].size(); ++f) {
        const QRect row(0, fieldRowTop(lane, f), width(), kLaneHeight);
        // The field row clicked last (its curves alone in the graph editor) has its header lit.
        const bool selected = m_selected == l.id && m_selectedField == l.fields[f].field;
        p.fillRect(row, pal.window());
        if (selected)
            p.fillRect(QRect(0, row.top(), kHeaderWidth, kLaneHeight), pal.highlight());
        p.setPen(pal.mid().color());
        p.drawLine(kHeaderWidth, row.center().y(), width(), row.center().y());
        p.setPen(selected ? pal.highlightedText().color() : pal.text().color());
        p.drawText(QRect(26, row.top(), kHeaderWidth - 30, kLaneHeight), Qt::AlignVCenter | Qt::AlignLeft,
                   p.fontMetrics().elidedText(l.fields[f].label, Qt::ElideRight, kHeaderWidth - 30));
        p.save();
        p.setClipRect(QRect(kHeaderWidth, row.top(), width() - kHeaderWidth, kLaneHeight));
        for (int k = 0; k < l.fields[f].keys.size(); ++k)
            paintKeyDiamond(p, animationKeyPoint(lane, k, f),
                            isSelected({l.id, l.fields[f].keys[k], l.fields[f].field}));
        p.restore();
    }
}

void Timeline::paintLanes(QPainter& p)
{
    const QPalette& pal = palette();
    for (const auto& [row, kind] : m_headers) {
        const QRect r(0, rowTop(row), width(), kLaneHeight);
        p.fillRect(r, pal.button());
        p.setPen(pal.buttonText().color());
        QFont bold = p.font();
        bold.setBold(true);
        p.save();
        p.setFont(bold);
        const int n = static_cast<int>(std::count_if(
            m_lanes.begin(), m_lanes.end(), [kind = kind](const TimelineLane& l) { return l.kind == kind; }));
        // (the scene's group takes its title from its first lane's kind, look or camera)
        QString title;
        switch (kind) {
        case TimelineLane::Kind::Keyframe: title = tr("Keyframes (%1)").arg(n); break;
        case TimelineLane::Kind::Force: title = tr("Forces (%1)").arg(n); break;
        case TimelineLane::Kind::Source: title = tr("Sources (%1)").arg(n); break;
        case TimelineLane::Kind::Look:
        case TimelineLane::Kind::Camera: title = tr("Scene"); break;
        }
        p.drawText(r.adjusted(6, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, title);
        p.restore();
    }
    for (int i = 0; i < m_lanes.size(); ++i) {
        const TimelineLane& l = m_lanes[i];
        const QRect row(0, laneTop(i), width(), kLaneHeight);
        const bool selected = l.id == m_selected;
        p.fillRect(row, selected ? pal.highlight().color().lighter(i % 2 ? 150 : 160)
                                 : (i % 2 ? pal.alternateBase() : pal.base()));
        // Its header is lit when its own row is the one selected (a field row selected lights that
        // row's header instead: the graph editor shows that field alone).
        const bool ownRow = selected && m_selectedField.isEmpty();
        p.setPen(ownRow ? pal.highlightedText().color() : pal.text().color());
        if (ownRow)
            p.fillRect(QRect(0, row.top(), kHeaderWidth, kLaneHeight), pal.highlight());
        p.drawText(QRect(14, row.top(), kHeaderWidth - 18, kLaneHeight), Qt::AlignVCenter | Qt::AlignLeft,
                   p.fontMetrics().elidedText(l.label, Qt::ElideRight, kHeaderWidth - 18));
        p.save();
        p.setClipRect(QRect(kHeaderWidth, row.top(), width() - kHeaderWidth, kLaneHeight));
        const auto segment = [&](int from, int to, int which, bool hatched) {
            if (to <= from)
                return;
            const QRectF r(frameToX(from - 0.5), row.top() + 4, (to - from) * m_pixelsPerFrame,
                           kLaneHeight - 8);
            const QColor c = segmentColor(which, pal);
            p.setPen(c.darker(140));
            p.setBrush(hatched ? QBrush(c, Qt::BDiagPattern) : QBrush(c));
            p.drawRoundedRect(r, 3, 3);
        };
        const auto diamond = [&](double x, const QColor& fill) {
            const double cy = row.center().y();
            QPolygonF d;
            d << QPointF(x, cy - 6) << QPointF(x + 6, cy) << QPointF(x, cy + 6) << QPointF(x - 6, cy);
            p.setPen(pal.text().color());
            p.setBrush(fill);
            p.drawPolygon(d);
        };
        if (l.isScene()) {
            // The look or camera changes between its first and last key: a line, the keys on it.
            if (l.animationKeys.size() > 1) {
                p.setPen(QPen(segmentColor(0, pal), 2.0));
                p.drawLine(QPointF(frameToX(l.animationKeys.front()), row.center().y()),
                           QPointF(frameToX(l.animationKeys.back()), row.center().y()));
            }
        }
        const int spanColour = l.kind == TimelineLane::Kind::Source ? 3 : 0;
        if (!l.isScene()) {
            segment(l.activation, l.arrival, spanColour, l.kind == TimelineLane::Kind::Force);
            segment(l.arrival, l.holdEnd(), 1, false);
            segment(l.holdEnd(), l.releaseEnd(), 2, false);
        }
        if (l.kind == TimelineLane::Kind::Keyframe && l.releases && l.release == 0) {
            // The engine's release is an instant (the kick is applied in one step at the end of
            // the hold): a bar and a flag at that frame, not a span.
            const double x = frameToX(l.holdEnd() - 0.5);
            const QColor c = segmentColor(2, pal);
            p.setPen(QPen(c, 2.0));
            p.drawLine(QPointF(x, row.top() + 2), QPointF(x, row.bottom() - 1));
            QPolygonF flag;
            flag << QPointF(x, row.top() + 3) << QPointF(x + 8, row.top() + 7) << QPointF(x, row.top() + 11);
            p.setPen(Qt::NoPen);
            p.setBrush(c);
            p.drawPolygon(flag);
        }
        if (l.kind == TimelineLane::Kind::Keyframe)
            diamond(frameToX(l.arrival - 0.5), pal.base().color()); // the moment the shape is formed
        // The item's animation keys: small gold diamonds along the bottom edge.
        for (int k = 0; k < l.animationKeys.size(); ++k)
            paintKeyDiamond(p, animationKeyPoint(i, k), isSelected({l.id, l.animationKeys[k]}));
        p.restore();
        if (const QRect r = disclosureRect(i); !r.isEmpty()) {
            // The disclosure triangle: pointing right when collapsed, down when expanded.
            QPolygonF t;
            if (isLaneExpanded(l.id))
                t << QPointF(r.left(), r.top() + 2) << QPointF(r.right(), r.top() + 2)
                  << QPointF(r.center().x(), r.bottom() - 1);
            else
                t << QPointF(r.left() + 2, r.top()) << QPointF(r.right() - 1, r.center().y())
                  << QPointF(r.left() + 2, r.bottom());
            p.setPen(Qt::NoPen);
            p.setBrush(ownRow ? pal.highlightedText() : pal.text());
            p.drawPolygon(t);
        }
        paintFieldRows(p, i);
    }
    if (m_drag == DragPart::KeyBox) {
        QColor fill = pal.highlight().color();
        fill.setAlpha(50);
        p.setPen(QPen(pal.highlight().color(), 1.0, Qt::DashLine));
        p.setBrush(fill);
        p.drawRect(QRectF(m_boxFrom, m_boxTo).normalized());
    }
    p.setPen(pal.mid().color());
    p.drawLine(kHeaderWidth - 1, kRulerHeight, kHeaderWidth - 1, height());
}

} // namespace ks::ui
