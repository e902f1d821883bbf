#include "status_bar.h"

#include <QApplication>
#include <QPaintEvent>
#include <QPainter>
#include <QSizeGrip>
#include <QStyleOption>

namespace ks::ui {

namespace {

constexpr int kLeftMargin = 6;
constexpr int kGap = 12; // between the message's last letter and the first widget

/// The widgets the bar lays out and shows (its size grip aside).
QList<QWidget*> shownWidgets(const QStatusBar* bar)
{
    QList<QWidget*> out;
    for (QWidget* w : bar->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
        if (w->isVisible() && !w->isWindow() && !qobject_cast<QSizeGrip*>(w))
            out << w;
    return out;
}

} // namespace

StatusBar::StatusBar(QWidget* parent) : QStatusBar(parent)
{
    setObjectName(QStringLiteral("statusBar"));
    connect(this, &QStatusBar::messageChanged, this, [this] {
        fold();
        updateTip();
        update();
    });
}

void StatusBar::setFoldOrder(const QList<QWidget*>& widgets)
{
    m_foldOrder = widgets;
    fold();
}

QSize StatusBar::minimumSizeHint() const
{
    return QSize(kLeftMargin + kGap, QStatusBar::minimumSizeHint().height());
}

QList<QWidget*> StatusBar::folded() const
{
    return m_folded;
}

void StatusBar::fold()
{
    if (m_folding)
        return;
    m_folding = true;
    const QString message = currentMessage();
    // From scratch each time, by size hints (not by the geometry the last fold left).
    const int spacing = 6 + 4; // the layout's spacing and the item frame
    int used = kLeftMargin + kGap + 12;
    QList<QWidget*> laidOut = shownWidgets(this);
    for (QWidget* w : std::as_const(m_folded))
        if (w && !laidOut.contains(w))
            laidOut << w;
    for (QWidget* w : std::as_const(laidOut))
        used += w->sizeHint().width() + spacing;
    QList<QWidget*> fold;
    {
        // Without a message the widgets must still fit side by side (a long "thinned" cache text).
        const int need = message.isEmpty() ? 0 : std::min(fontMetrics().horizontalAdvance(message), width() * 45 / 100);
        int room = width() - used;
        for (QWidget* w : m_foldOrder) {
            if (room >= need)
                break;
            if (!w || !laidOut.contains(w) || w->hasFocus() || w->isAncestorOf(QApplication::focusWidget()))
                continue;
            fold << w;
            room += w->sizeHint().width() + spacing;
        }
    }
    for (QWidget* w : std::as_const(m_folded))
        if (w && !fold.contains(w))
            w->show();
    for (QWidget* w : std::as_const(fold))
        w->hide();
    m_folded = fold;
    m_folding = false;
}

QRect StatusBar::messageRect() const
{
    int right = width() - kGap;
    // While a message shows, QStatusBar hides the normal widgets: what is left is permanent.
    for (const QWidget* w : shownWidgets(this))
        right = std::min(right, w->x() - kGap);
    return QRect(kLeftMargin, 0, std::max(0, right - kLeftMargin), height());
}

QString StatusBar::shownMessage() const
{
    const QString message = currentMessage();
    if (message.isEmpty())
        return {};
    return fontMetrics().elidedText(message, Qt::ElideRight, messageRect().width());
}

void StatusBar::updateTip()
{
    const QString message = currentMessage();
    const QString tip = !message.isEmpty() && shownMessage() != message ? message : QString();
    if (toolTip() != tip)
        setToolTip(tip);
}

bool StatusBar::event(QEvent* event)
{
    const bool done = QStatusBar::event(event);
    // A widget's text changed its size hint, or one was shown or hidden: fold again. From scratch,
    // so the hiding and showing this does leads to the same answer and stops.
    if (event->type() == QEvent::LayoutRequest)
        fold();
    return done;
}

void StatusBar::resizeEvent(QResizeEvent* event)
{
    QStatusBar::resizeEvent(event);
    fold();
    updateTip();
}

void StatusBar::paintEvent(QPaintEvent* event)
{
    // As QStatusBar paints: the panel and a frame round each shown widget; then the message,
    // elided into messageRect() instead of cut at the first widget.
    QPainter p(this);
    QStyleOption panel;
    panel.initFrom(this);
    style()->drawPrimitive(QStyle::PE_PanelStatusBar, &panel, &p, this);
    for (QWidget* w : shownWidgets(this)) {
        const QRect frame = w->geometry().adjusted(-2, -1, 2, 1);
        if (!event->rect().intersects(frame))
            continue;
        QStyleOption opt(0);
        opt.rect = frame;
        opt.palette = palette();
        opt.state = QStyle::State_None;
        style()->drawPrimitive(QStyle::PE_FrameStatusBarItem, &opt, &p, w);
    }
    const QString shown = shownMessage();
    if (!shown.isEmpty()) {
        p.setPen(palette().windowText().color());
        p.drawText(messageRect(), Qt::AlignLeading | Qt::AlignVCenter | Qt::TextSingleLine, shown);
    }
    updateTip(); // the widgets may have moved since the message came (one shown, one hidden)
}

} // namespace ks::ui
