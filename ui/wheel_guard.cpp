#include "wheel_guard.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QScrollBar>
#include <QWheelEvent>

namespace ks::ui {

namespace {

/// The value widget `object` is, or belongs to (a spin box's line edit): null for anything else.
QWidget* guardedWidget(QObject* object)
{
    auto* w = qobject_cast<QWidget*>(object);
    for (int depth = 0; w && depth < 2; ++depth, w = w->parentWidget()) {
        if (qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w))
            return w;
        // Scroll bars are what the wheel is for; other sliders hold values.
        if (qobject_cast<QAbstractSlider*>(w) && !qobject_cast<QScrollBar*>(w))
            return w;
    }
    return nullptr;
}

} // namespace

void WheelGuard::install()
{
    if (isInstalled())
        return;
    auto* guard = new WheelGuard(qApp);
    guard->setObjectName(QStringLiteral("keyswarmWheelGuard"));
    qApp->installEventFilter(guard);
}

bool WheelGuard::isInstalled()
{
    return qApp &&
           qApp->findChild<WheelGuard*>(QStringLiteral("keyswarmWheelGuard"), Qt::FindDirectChildrenOnly);
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Polish) {
        QWidget* w = guardedWidget(watched);
        if (w && w == watched && w->focusPolicy() == Qt::WheelFocus)
            w->setFocusPolicy(Qt::StrongFocus);
        return false;
    }
    if (event->type() != QEvent::Wheel)
        return false;
    QWidget* w = guardedWidget(watched);
    const QWidget* focus = QApplication::focusWidget();
    if (!w || (focus && (focus == w || w->isAncestorOf(focus))))
        return false;
    // Ignored and filtered: QApplication hands the wheel on to the parent (the scroll area).
    event->ignore();
    return true;
}

} // namespace ks::ui
