#include "key_button.h"

#include <QPainter>

namespace ks::ui {

KeyButton::KeyButton(QWidget* parent) : QToolButton(parent)
{
    setAutoRaise(true);
    setFocusPolicy(Qt::TabFocus);
    setState(KeyState::Plain);
}

void KeyButton::setState(KeyState state)
{
    m_state = state;
    switch (state) {
    case KeyState::Plain:
        setToolTip(tr("Key this value at the current frame: the field becomes animated. Right-click: Drive with Sound…"));
        break;
    case KeyState::Animated:
        setToolTip(tr("Animated: no key at the current frame. Click to add one; editing the value adds one too"));
        break;
    case KeyState::OnKey: setToolTip(tr("A key at the current frame: editing the value changes it; click to remove it")); break;
    case KeyState::Driven: setToolTip(tr("Driven by the sound: click to edit, bake or remove the driver")); break;
    }
    update();
}

void KeyButton::paintEvent(QPaintEvent* event)
{
    QToolButton::paintEvent(event);
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPointF c = QRectF(rect()).center();
    const double r = std::min(width(), height()) * 0.3;
    QPolygonF d;
    d << c + QPointF(0, -r) << c + QPointF(r, 0) << c + QPointF(0, r) << c + QPointF(-r, 0);
    const QColor key(235, 170, 40);
    switch (m_state) {
    case KeyState::Plain:
        p.setPen(QPen(palette().mid().color(), 1.2));
        p.setBrush(Qt::NoBrush);
        break;
    case KeyState::Animated:
        p.setPen(QPen(key, 1.8));
        p.setBrush(Qt::NoBrush);
        break;
    case KeyState::OnKey:
        p.setPen(QPen(key.darker(140), 1.2));
        p.setBrush(key);
        break;
    case KeyState::Driven: {
        // A sound wave instead of a diamond: three bars of a level meter, in the waveform's blue.
        p.setPen(QPen(QColor(70, 140, 220), 2.0, Qt::SolidLine, Qt::RoundCap));
        const double heights[] = {0.5, 1.0, 0.7};
        for (int i = 0; i < 3; ++i) {
            const double x = c.x() + (i - 1) * r * 0.8;
            p.drawLine(QPointF(x, c.y() + r * heights[i]), QPointF(x, c.y() - r * heights[i]));
        }
        return;
    }
    }
    p.drawPolygon(d);
}

} // namespace ks::ui
