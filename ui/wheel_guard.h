#pragma once

#include <QObject>

namespace ks::ui {

/// Application-wide event filter: spin boxes, combo boxes and sliders take the mouse wheel only
/// while they have keyboard focus. Without focus the wheel goes on to the parent, so scrolling a
/// panel of fields scrolls the panel instead of silently changing the value under the pointer.
/// It watches every widget, including ones created after it was installed (it gives them
/// Qt::StrongFocus when they are polished: the default WheelFocus would take focus on the wheel
/// and defeat the check).
class WheelGuard : public QObject
{
    Q_OBJECT
public:
    /// Installs one guard on the application (idempotent).
    static void install();
    static bool isInstalled();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    using QObject::QObject;
};

} // namespace ks::ui
