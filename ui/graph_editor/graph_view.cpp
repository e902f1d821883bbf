#include "graph_editor/graph_view.h"

#include "number_format.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <set>

namespace ks::ui {

namespace {

constexpr int kLeft = 52;   // value labels
constexpr int kBottom = 18; // frame labels
constexpr double kGrab = 6.0;
constexpr double kSnapPixels = 8.0;

/// A "nice" step (1, 2, 5 x 10^n) at least `minimum`.
double niceStep(double minimum)
{
    if (!(minimum > 0.0) || !std::isfinite(minimum))
        return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(minimum)));
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= minimum)
            return m * p;
    return 10.0 * p;
}

QRectF plotRect(const QWidget* w)
{
    return QRectF(w->rect()).adjusted(kLeft, 4, -4, -kBottom);
}

} // namespace

GraphView::GraphView(QWidget* parent) : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(240, 140);
    setObjectName(QStringLiteral("graphView"));
}

QColor GraphView::componentColor(int channel, int component, int components)
{
    if (components > 1) {
        static const QColor kAxes[] = {QColor(225, 80, 80), QColor(90, 190, 90), QColor(80, 130, 230),
                                       QColor(170, 170, 170)};
        return kAxes[std::clamp(component, 0, 3)];
    }
    return QColor::fromHsv((channel * 67 + 30) % 360, 170, 230);
}

void GraphView::setChannels(const QVector<GraphChannel>& channels)
{
    const auto shape = [](const QVector<GraphChannel>& c) {
        std::vector<std::size_t> sizes;
        for (const GraphChannel& ch : c)
            sizes.push_back(ch.animation.keys.size() * 8 + static_cast<std::size_t>(ch.animation.components));
        return sizes;
    };
    const bool same = shape(channels) == shape(m_channels);
    m_channels = channels;
    if (!same) {
        if (!m_selection.isEmpty()) {
            m_selection.clear();
            emit selectionChanged();
        }
        if (m_drag == Drag::Keys || m_drag == Drag::InHandle || m_drag == Drag::OutHandle)
            m_drag = Drag::None;
    }
    update();
}

void GraphView::setMarkers(const QVector<int>& frames)
{
    m_markers = frames;
    update();
}

void GraphView::setCurrentFrame(int frame)
{
    m_current = frame;
    update();
}

void GraphView::setSelection(const QVector<GraphKeyRef>& keys)
{
    m_selection = keys;
    update();
    emit selectionChanged();
}

std::vector<int> GraphView::selectedKeys(int channel) const
{
    std::set<int> keys;
    for (const GraphKeyRef& k : m_selection)
        if (k.channel == channel)
            keys.insert(k.key);
    return {keys.begin(), keys.end()};
}

void GraphView::setVisibleRange(const QRectF& range)
{
    if (!(range.width() > 1e-9) || !(range.height() > 1e-12) || !std::isfinite(range.width()) ||
        !std::isfinite(range.height()))
        return;
    m_view = range;
    update();
}

QPointF GraphView::toWidget(double frame, double v) const
{
    const QRectF plot = plotRect(this);
    return {plot.left() + (frame - m_view.left()) / m_view.width() * plot.width(),
            plot.bottom() - (v - m_view.top()) / m_view.height() * plot.height()};
}

QPointF GraphView::toGraph(QPointF w) const
{
    const QRectF plot = plotRect(this);
    return {m_view.left() + (w.x() - plot.left()) / plot.width() * m_view.width(),
            m_view.top() + (plot.bottom() - w.y()) / plot.height() * m_view.height()};
}

double GraphView::value(const GraphKeyRef& key) const
{
    return m_channels[key.channel].animation.keys[static_cast<std::size_t>(key.key)].value[static_cast<std::size_t>(key.component)];
}

QPointF GraphView::keyPoint(const GraphKeyRef& key) const
{
    const sim::AnimationKey& k = m_channels[key.channel].animation.keys[static_cast<std::size_t>(key.key)];
    return toWidget(k.time, k.value[static_cast<std::size_t>(key.component)]);
}

QPointF GraphView::inHandlePoint(const GraphKeyRef& key) const
{
    const sim::AnimationKey& k = m_channels[key.channel].animation.keys[static_cast<std::size_t>(key.key)];
    const auto c = static_cast<std::size_t>(key.component);
    return toWidget(k.time + k.in.time, k.value[c] + k.in.value[c]);
}

QPointF GraphView::outHandlePoint(const GraphKeyRef& key) const
{
    const sim::AnimationKey& k = m_channels[key.channel].animation.keys[static_cast<std::size_t>(key.key)];
    const auto c = static_cast<std::size_t>(key.component);
    return toWidget(k.time + k.out.time, k.value[c] + k.out.value[c]);
}

bool GraphView::showsInHandle(const GraphKeyRef& key) const
{
    const auto& keys = m_channels[key.channel].animation.keys;
    return key.key > 0 && keys[static_cast<std::size_t>(key.key) - 1].interpolation == sim::Interpolation::Bezier;
}

bool GraphView::showsOutHandle(const GraphKeyRef& key) const
{
    const auto& keys = m_channels[key.channel].animation.keys;
    return key.key + 1 < static_cast<int>(keys.size()) &&
           keys[static_cast<std::size_t>(key.key)].interpolation == sim::Interpolation::Bezier;
}

void GraphView::frameAll()
{
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const GraphChannel& ch : m_channels)
        for (const sim::AnimationKey& k : ch.animation.keys)
            for (int c = 0; c < ch.animation.components; ++c) {
                const auto ci = static_cast<std::size_t>(c);
                x0 = std::min(x0, k.time);
                x1 = std::max(x1, k.time);
                for (const double v : {k.value[ci], k.value[ci] + k.in.value[ci], k.value[ci] + k.out.value[ci]}) {
                    y0 = std::min(y0, v);
                    y1 = std::max(y1, v);
                }
            }
    if (x0 > x1)
        return;
    if (x1 - x0 < 10.0) {
        x0 -= 5.0;
        x1 += 5.0;
    }
    if (y1 - y0 < 1e-6) {
        y0 -= 1.0;
        y1 += 1.0;
    }
    const double mx = (x1 - x0) * 0.08, my = (y1 - y0) * 0.12;
    setVisibleRange(QRectF(x0 - mx, y0 - my, x1 - x0 + 2 * mx, y1 - y0 + 2 * my));
}

GraphView::Hit GraphView::hitTest(QPointF pos) const
{
    const auto near = [&](QPointF p) { return std::hypot(p.x() - pos.x(), p.y() - pos.y()) <= kGrab; };
    // The selected keys' handles first: they sit over other things the user is not after.
    for (const GraphKeyRef& k : m_selection) {
        if (showsOutHandle(k) && near(outHandlePoint(k)))
            return {Drag::OutHandle, k};
        if (showsInHandle(k) && near(inHandlePoint(k)))
            return {Drag::InHandle, k};
    }
    for (int ch = static_cast<int>(m_channels.size()) - 1; ch >= 0; --ch)
        for (int c = m_channels[ch].animation.components - 1; c >= 0; --c)
            for (int i = 0; i < static_cast<int>(m_channels[ch].animation.keys.size()); ++i) {
                const GraphKeyRef k{ch, c, i};
                if (near(keyPoint(k)))
                    return {Drag::Keys, k};
            }
    return {};
}

void GraphView::mousePressEvent(QMouseEvent* event)
{
    m_pressPos = m_lastPos = event->position();
    m_moved = false;
    m_dragOrigin = m_channels;
    if (event->button() == Qt::MiddleButton ||
        (event->button() == Qt::LeftButton && (event->modifiers() & Qt::AltModifier))) {
        m_drag = Drag::Pan;
        m_panOrigin = m_view;
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    const Hit hit = hitTest(event->position());
    const bool add = event->modifiers() & Qt::ShiftModifier;
    if (hit.part == Drag::Keys) {
        if (!m_selection.contains(hit.key)) {
            if (!add)
                m_selection.clear();
            m_selection.push_back(hit.key);
            emit selectionChanged();
        } else if (add) {
            m_selection.removeAll(hit.key);
            emit selectionChanged();
            m_drag = Drag::None;
            update();
            return;
        }
        m_drag = Drag::Keys;
        m_dragKey = hit.key;
    } else if (hit.part == Drag::InHandle || hit.part == Drag::OutHandle) {
        m_drag = hit.part;
        m_dragKey = hit.key;
    } else {
        m_drag = Drag::Box;
        if (!add && !m_selection.isEmpty()) {
            m_selection.clear();
            emit selectionChanged();
        }
    }
    update();
}

void GraphView::dragKeys(QPointF pos)
{
    const QPointF from = toGraph(m_pressPos), to = toGraph(pos);
    const sim::AnimationKey& grabbed =
        m_dragOrigin[m_dragKey.channel].animation.keys[static_cast<std::size_t>(m_dragKey.key)];
    // Time moves by whole frames, and lands on a marker within reach; value moves freely.
    double dt = std::round(grabbed.time + (to.x() - from.x())) - grabbed.time;
    const double pixelsPerFrame = plotRect(this).width() / m_view.width();
    for (const int marker : m_markers)
        if (std::abs(marker - (grabbed.time + dt)) * pixelsPerFrame <= kSnapPixels) {
            dt = marker - grabbed.time;
            break;
        }
    const double dv = to.y() - from.y();
    for (int ch = 0; ch < m_channels.size(); ++ch) {
        const std::vector<int> moving = selectedKeys(ch);
        if (moving.empty())
            continue;
        const auto& origin = m_dragOrigin[ch].animation.keys;
        // Keys keep their order: the moving ones stop a frame short of a still neighbour.
        double lo = -1e300, hi = 1e300;
        const std::set<int> set(moving.begin(), moving.end());
        for (const int i : moving) {
            const auto ui = static_cast<std::size_t>(i);
            lo = std::max(lo, -origin[ui].time);
            if (i > 0 && !set.count(i - 1))
                lo = std::max(lo, origin[ui - 1].time + 1.0 - origin[ui].time);
            if (i + 1 < static_cast<int>(origin.size()) && !set.count(i + 1))
                hi = std::min(hi, origin[ui + 1].time - 1.0 - origin[ui].time);
        }
        const double channelDt = lo > hi ? 0.0 : std::clamp(dt, lo, hi);
        sim::Animation a = m_dragOrigin[ch].animation;
        for (const int i : moving)
            a.keys[static_cast<std::size_t>(i)].time += channelDt;
        for (const GraphKeyRef& k : m_selection) {
            if (k.channel != ch)
                continue;
            double& v = a.keys[static_cast<std::size_t>(k.key)].value[static_cast<std::size_t>(k.component)];
            v = std::clamp(origin[static_cast<std::size_t>(k.key)].value[static_cast<std::size_t>(k.component)] + dv,
                           m_channels[ch].lo, m_channels[ch].hi);
        }
        if (!(a == m_channels[ch].animation)) {
            m_channels[ch].animation = a;
            emit channelEdited(ch, a);
        }
    }
}

void GraphView::dragHandle(QPointF pos)
{
    const QPointF g = toGraph(pos);
    sim::Animation a = m_dragOrigin[m_dragKey.channel].animation;
    sim::AnimationKey& k = a.keys[static_cast<std::size_t>(m_dragKey.key)];
    const auto c = static_cast<std::size_t>(m_dragKey.component);
    const double dt = g.x() - k.time, dv = g.y() - k.value[c];
    // A handle never points back in time past its key (the curve stays a function of time).
    if (m_drag == Drag::OutHandle)
        k.out = {std::max(0.0, dt), [&] { auto v = k.out.value; v[c] = dv; return v; }()};
    else
        k.in = {std::min(0.0, dt), [&] { auto v = k.in.value; v[c] = dv; return v; }()};
    if (!(a == m_channels[m_dragKey.channel].animation)) {
        m_channels[m_dragKey.channel].animation = a;
        emit channelEdited(m_dragKey.channel, a);
    }
}

void GraphView::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    if (m_drag == Drag::None) {
        const Hit hit = hitTest(pos);
        setCursor(hit.part == Drag::None ? Qt::ArrowCursor : Qt::SizeAllCursor);
        return;
    }
    if ((pos - m_pressPos).manhattanLength() >= 3)
        m_moved = true;
    switch (m_drag) {
    case Drag::Pan: {
        const QRectF plot = plotRect(this);
        const double dx = (pos.x() - m_pressPos.x()) / plot.width() * m_panOrigin.width();
        const double dy = (pos.y() - m_pressPos.y()) / plot.height() * m_panOrigin.height();
        setVisibleRange(m_panOrigin.translated(-dx, dy));
        break;
    }
    case Drag::Keys:
        if (m_moved)
            dragKeys(pos);
        break;
    case Drag::InHandle:
    case Drag::OutHandle: dragHandle(pos); break;
    default: break;
    }
    m_lastPos = pos;
    update();
}

void GraphView::mouseReleaseEvent(QMouseEvent* event)
{
    const Drag was = std::exchange(m_drag, Drag::None);
    unsetCursor();
    if (was == Drag::Box) {
        const QRectF box = QRectF(m_pressPos, event->position()).normalized();
        if (box.width() > 2 || box.height() > 2) {
            for (int ch = 0; ch < m_channels.size(); ++ch)
                for (int c = 0; c < m_channels[ch].animation.components; ++c)
                    for (int i = 0; i < static_cast<int>(m_channels[ch].animation.keys.size()); ++i) {
                        const GraphKeyRef k{ch, c, i};
                        if (box.contains(keyPoint(k)) && !m_selection.contains(k))
                            m_selection.push_back(k);
                    }
            emit selectionChanged();
        }
    } else if (was == Drag::Keys && !m_moved && !(event->modifiers() & Qt::ShiftModifier)) {
        // A click (no drag) on a key of a larger selection selects that key alone.
        if (m_selection.size() > 1 || !m_selection.contains(m_dragKey)) {
            m_selection = {m_dragKey};
            emit selectionChanged();
        }
    } else if (was == Drag::Keys || was == Drag::InHandle || was == Drag::OutHandle) {
        emit gestureFinished();
    }
    update();
}

void GraphView::wheelEvent(QWheelEvent* event)
{
    const double notches = event->angleDelta().y() / 120.0;
    const double factor = std::pow(1.0 / 1.2, notches);
    const QPointF anchor = toGraph(event->position());
    const bool timeOnly = event->modifiers() & Qt::ControlModifier;
    const bool valueOnly = event->modifiers() & Qt::ShiftModifier;
    const double sx = valueOnly ? 1.0 : factor, sy = timeOnly ? 1.0 : factor;
    setVisibleRange(QRectF(anchor.x() - (anchor.x() - m_view.left()) * sx, anchor.y() - (anchor.y() - m_view.top()) * sy,
                           m_view.width() * sx, m_view.height() * sy));
    event->accept();
}

bool GraphView::event(QEvent* event)
{
    // F (frame all) and Delete (the selected keys) are the graph's while it has focus, not the
    // window's Frame Selected and Edit > Delete.
    if (event->type() == QEvent::ShortcutOverride) {
        const auto* key = static_cast<QKeyEvent*>(event);
        if ((key->key() == Qt::Key_F || key->key() == Qt::Key_Delete || key->key() == Qt::Key_Backspace) &&
            key->modifiers() == Qt::NoModifier) {
            event->accept();
            return true;
        }
    }
    return QWidget::event(event);
}

void GraphView::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_F) {
        frameAll();
        return;
    }
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        // Removes the selected keys; an animation keeps at least one.
        bool changed = false;
        for (int ch = 0; ch < m_channels.size(); ++ch) {
            std::vector<int> keys = selectedKeys(ch);
            sim::Animation a = m_channels[ch].animation;
            if (keys.empty() || keys.size() >= a.keys.size())
                continue;
            for (auto it = keys.rbegin(); it != keys.rend(); ++it)
                a.keys.erase(a.keys.begin() + *it);
            m_channels[ch].animation = a;
            emit channelEdited(ch, a);
            changed = true;
        }
        if (changed) {
            m_selection.clear();
            emit selectionChanged();
            emit gestureFinished();
        }
        return;
    }
    QWidget::keyPressEvent(event);
}

void GraphView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette& pal = palette();
    p.fillRect(rect(), pal.base());
    const QRectF plot = plotRect(this);

    // Grid with labels: frames below, values left.
    QFont small = p.font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.85));
    p.setFont(small);
    const double frameStep = niceStep(m_view.width() / std::max(1.0, plot.width() / 60.0));
    const double valueStep = niceStep(m_view.height() / std::max(1.0, plot.height() / 30.0));
    const QColor grid = pal.mid().color();
    for (double f = std::ceil(m_view.left() / frameStep) * frameStep; f <= m_view.right(); f += frameStep) {
        const double x = toWidget(f, 0).x();
        p.setPen(QPen(grid, 0.5));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        p.setPen(pal.text().color());
        p.drawText(QPointF(x + 2, height() - 4), formatNumber(f, 0));
    }
    for (double v = std::ceil(m_view.top() / valueStep) * valueStep; v <= m_view.bottom(); v += valueStep) {
        const double y = toWidget(0, v).y();
        p.setPen(QPen(grid, std::abs(v) < valueStep * 1e-6 ? 1.2 : 0.5));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(pal.text().color());
        const int decimals = valueStep >= 1.0 ? 0 : std::min(6, int(std::ceil(-std::log10(valueStep))));
        p.drawText(QRectF(0, y - 8, kLeft - 4, 16), Qt::AlignRight | Qt::AlignVCenter,
                   formatNumber(std::abs(v) < valueStep * 1e-6 ? 0.0 : v, decimals));
    }
    p.save();
    p.setClipRect(plot);
    // Markers and the playhead.
    for (const int m : m_markers) {
        const double x = toWidget(m, 0).x();
        p.setPen(QPen(QColor(235, 190, 40), 1.0, Qt::DashLine));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    }
    {
        const double x = toWidget(m_current, 0).x();
        p.setPen(QPen(QColor(230, 60, 60), 1.5));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    }
    // Curves, sampled every 2 pixels across the view.
    for (int ch = 0; ch < m_channels.size(); ++ch) {
        const sim::Animation& a = m_channels[ch].animation;
        if (a.keys.empty())
            continue;
        for (int c = 0; c < a.components; ++c) {
            QPainterPath path;
            const int samples = std::max(2, int(plot.width() / 2));
            for (int s = 0; s <= samples; ++s) {
                const double f = m_view.left() + m_view.width() * s / samples;
                const QPointF pt = toWidget(f, a.evaluate(f)[static_cast<std::size_t>(c)]);
                if (s == 0)
                    path.moveTo(pt);
                else
                    path.lineTo(pt);
            }
            p.setPen(QPen(componentColor(ch, c, a.components), 1.6));
            p.setBrush(Qt::NoBrush);
            p.drawPath(path);
            for (int i = 0; i < static_cast<int>(a.keys.size()); ++i) {
                const GraphKeyRef k{ch, c, i};
                const bool selected = m_selection.contains(k);
                const QPointF kp = keyPoint(k);
                if (selected) {
                    p.setPen(QPen(pal.text().color(), 1.0));
                    for (const bool out : {false, true}) {
                        if (out ? !showsOutHandle(k) : !showsInHandle(k))
                            continue;
                        const QPointF hp = out ? outHandlePoint(k) : inHandlePoint(k);
                        p.drawLine(kp, hp);
                        p.setBrush(pal.base());
                        p.drawEllipse(hp, 3.5, 3.5);
                    }
                }
                QPolygonF d;
                d << kp + QPointF(0, -5) << kp + QPointF(5, 0) << kp + QPointF(0, 5) << kp + QPointF(-5, 0);
                p.setPen(QPen(selected ? QColor(255, 200, 40) : pal.text().color(), selected ? 2.0 : 1.0));
                p.setBrush(selected ? QColor(255, 200, 40) : componentColor(ch, c, a.components));
                p.drawPolygon(d);
            }
        }
    }
    if (m_drag == Drag::Box) {
        p.setPen(QPen(pal.highlight().color(), 1.0, Qt::DashLine));
        p.setBrush(QColor(pal.highlight().color().red(), pal.highlight().color().green(),
                          pal.highlight().color().blue(), 40));
        p.drawRect(QRectF(m_pressPos, m_lastPos).normalized());
    }
    p.restore();
    // Legend: each channel's name in its colour.
    double lx = plot.left() + 6;
    for (int ch = 0; ch < m_channels.size(); ++ch) {
        const GraphChannel& g = m_channels[ch];
        for (int c = 0; c < g.animation.components; ++c) {
            const QString name = g.componentNames.value(c).isEmpty() ? g.label
                                                                     : g.label + QLatin1Char(' ') + g.componentNames.value(c);
            p.setPen(componentColor(ch, c, g.animation.components));
            p.drawText(QPointF(lx, plot.top() + 12), name);
            lx += p.fontMetrics().horizontalAdvance(name) + 12;
        }
    }
    if (m_channels.isEmpty()) {
        p.setPen(pal.placeholderText().color());
        p.drawText(plot, Qt::AlignCenter | Qt::TextWordWrap,
                   tr("No animated field: key a field of the selected item with its key button in the inspector."));
    }
    p.setPen(pal.mid().color());
    p.drawRect(plot);
}

} // namespace ks::ui
