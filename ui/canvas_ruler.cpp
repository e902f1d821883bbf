#include "canvas_ruler.h"

#include "canvas.h"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>

#include <cmath>

namespace ks::ui {

CanvasRuler::CanvasRuler(Canvas* canvas, Qt::Orientation orientation)
    : QWidget(canvas), m_canvas(canvas), m_orientation(orientation)
{
    setObjectName(orientation == Qt::Horizontal ? QStringLiteral("canvasRulerTop") : QStringLiteral("canvasRulerLeft"));
    setCursor(orientation == Qt::Horizontal ? Qt::SplitVCursor : Qt::SplitHCursor);
    setToolTip(orientation == Qt::Horizontal ? tr("Drag down onto the canvas for a horizontal guide; right-click "
                                                  "clears them")
                                             : tr("Drag right onto the canvas for a vertical guide; right-click "
                                                  "clears them"));
    // Follow the canvas: its size places the ruler, each repaint of its viewport redraws the ticks.
    canvas->installEventFilter(this);
    canvas->viewport()->installEventFilter(this);
    place();
}

double CanvasRuler::tickStep(double unitsPerPixel)
{
    const double want = unitsPerPixel * kMinTickPx;
    if (!(want > 0.0) || !std::isfinite(want))
        return 1.0;
    const double decade = std::pow(10.0, std::floor(std::log10(want)));
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= want)
            return m * decade;
    return 10.0 * decade;
}

void CanvasRuler::place()
{
    if (!m_canvas)
        return;
    const QRect vp = m_canvas->viewport()->geometry();
    if (m_orientation == Qt::Horizontal)
        setGeometry(vp.left(), vp.top() - kThickness, vp.width(), kThickness);
    else
        setGeometry(vp.left() - kThickness, vp.top(), kThickness, vp.height());
}

bool CanvasRuler::eventFilter(QObject* watched, QEvent* event)
{
    if (m_canvas && watched == m_canvas && (event->type() == QEvent::Resize || event->type() == QEvent::Show))
        place();
    else if (m_canvas && watched == m_canvas->viewport() && event->type() == QEvent::Paint)
        update();
    else if (m_canvas && watched == m_canvas->viewport())
        return moveGuide(event);
    return QWidget::eventFilter(watched, event);
}

void CanvasRuler::paintEvent(QPaintEvent*)
{
    if (!m_canvas)
        return;
    QPainter p(this);
    const QPalette pal = palette();
    p.fillRect(rect(), pal.window());
    p.setPen(pal.color(QPalette::Mid));
    const bool horizontal = m_orientation == Qt::Horizontal;
    if (horizontal)
        p.drawLine(0, height() - 1, width(), height() - 1);
    else
        p.drawLine(width() - 1, 0, width() - 1, height());
    // Ruler pixels are viewport pixels along the ruler.
    const QPointF a = m_canvas->toScene(QPoint(0, 0)), b = m_canvas->toScene(QPoint(100, 100));
    const double upp = std::abs(horizontal ? b.x() - a.x() : b.y() - a.y()) / 100.0;
    if (!(upp > 0.0))
        return;
    const double step = tickStep(upp);
    const int length = horizontal ? width() : height();
    const QPointF from = m_canvas->toScene(QPoint(0, 0)), to = m_canvas->toScene(QPoint(length, length));
    const double lo = std::min(horizontal ? from.x() : from.y(), horizontal ? to.x() : to.y());
    const double hi = std::max(horizontal ? from.x() : from.y(), horizontal ? to.x() : to.y());
    QFont f = font();
    f.setPixelSize(9);
    p.setFont(f);
    p.setPen(pal.color(QPalette::WindowText));
    const double minor = step / 5.0;
    for (double v = std::floor(lo / minor) * minor; v <= hi; v += minor) {
        const bool major = std::abs(std::remainder(v, step)) < minor * 0.5;
        const QPoint w = m_canvas->toWidget(horizontal ? QPointF(v, 0.0) : QPointF(0.0, v));
        const int at = horizontal ? w.x() : w.y();
        const int tick = major ? kThickness / 2 : kThickness / 4;
        if (horizontal)
            p.drawLine(at, kThickness - tick, at, kThickness);
        else
            p.drawLine(kThickness - tick, at, kThickness, at);
        if (major) {
            const QString label = QString::number(std::abs(v) < minor * 1e-6 ? 0.0 : v, 'g', 4);
            if (horizontal) {
                p.drawText(at + 2, 9, label);
            } else {
                p.save();
                p.translate(9, at - 2);
                p.rotate(-90);
                p.drawText(0, 0, label);
                p.restore();
            }
        }
    }
}

bool CanvasRuler::moveGuide(QEvent* event)
{
    const auto type = event->type();
    if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove && type != QEvent::MouseButtonRelease)
        return false;
    auto* mouse = static_cast<QMouseEvent*>(event);
    if (type == QEvent::MouseButtonPress) {
        if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier ||
            m_canvas->tool() != Canvas::Tool::Select)
            return false;
        const auto& guides = m_canvas->snapper().guides();
        for (std::size_t i = 0; i < guides.size(); ++i) {
            if (guides[i].orientation != m_orientation)
                continue;
            const QPoint w = m_canvas->toWidget(m_orientation == Qt::Horizontal ? QPointF(0.0, guides[i].position)
                                                                               : QPointF(guides[i].position, 0.0));
            const double off = m_orientation == Qt::Horizontal ? mouse->position().y() - w.y()
                                                               : mouse->position().x() - w.x();
            if (std::abs(off) <= kGrabPx) {
                m_canvas->removeGuide(i); // it follows the pointer as the preview until the release
                m_dragging = true;
                mouseMoveEvent(mouse);
                return true;
            }
        }
        return false;
    }
    if (!m_dragging)
        return false;
    if (type == QEvent::MouseMove)
        mouseMoveEvent(mouse);
    else
        mouseReleaseEvent(mouse);
    return true;
}

std::optional<double> CanvasRuler::guideAt(QPointF globalPos) const
{
    if (!m_canvas)
        return std::nullopt;
    const QPoint inViewport = m_canvas->viewport()->mapFromGlobal(globalPos.toPoint());
    if (!m_canvas->viewport()->rect().contains(inViewport))
        return std::nullopt;
    const QPointF scene = m_canvas->toScene(inViewport);
    return m_orientation == Qt::Horizontal ? scene.y() : scene.x();
}

void CanvasRuler::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::RightButton && m_canvas) {
        m_canvas->clearGuides(m_orientation);
        return;
    }
    if (event->button() == Qt::LeftButton)
        m_dragging = true;
}

void CanvasRuler::mouseMoveEvent(QMouseEvent* event)
{
    if (!m_dragging || !m_canvas)
        return;
    const auto at = guideAt(event->globalPosition());
    m_canvas->setGuidePreview(at ? std::optional(Guide{m_orientation, *at}) : std::nullopt);
}

void CanvasRuler::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() != Qt::LeftButton || !m_dragging || !m_canvas)
        return;
    m_dragging = false;
    m_canvas->setGuidePreview(std::nullopt);
    if (const auto at = guideAt(event->globalPosition()))
        m_canvas->addGuide(Guide{m_orientation, *at});
}

} // namespace ks::ui
