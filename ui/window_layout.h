#pragma once

#include <QByteArray>
#include <QRect>
#include <QString>

class QMainWindow;
class QSettings;

namespace ks::ui {

/// The main window's saved layout (QSettings group "window"): its normal geometry, whether it was
/// maximized, and the docks' state, stamped with the dock layout's version. A saved layout is a
/// convenience, so it is restored defensively and never stops a start:
/// * the geometry is applied by hand (QWidget::setGeometry, moved onto a screen when it is off all
///   of them), never through QWidget::restoreGeometry of a maximized window;
/// * the dock state is applied only once the window is shown, through
///   QMainWindow::restoreState(state, kVersion), which refuses a state of another dock layout;
/// * a marker is written before the dock state is applied and cleared once the window has laid it
///   out: a start that finds the marker knows the last one died restoring and drops the layout.
/// A layout of another version (an older build's `geometry`/`state` keys), a damaged one or one
/// that failed is removed, and `note()` says so in words for the status bar.
class WindowLayout
{
public:
    /// Bumped whenever the docks change (their names, kinds or nesting): older states are dropped.
    static constexpr int kVersion = 2;
    /// The size of a first start (no layout saved).
    static constexpr QSize kDefaultSize{1400, 900};

    /// Reads the saved layout (nothing is applied yet) and drops it when it cannot be trusted.
    explicit WindowLayout(QSettings& settings);

    /// Before the first show: the saved normal geometry (or the default size).
    void applyGeometry(QMainWindow* window) const;
    /// Whether the window was maximized when the layout was saved.
    bool maximized() const { return m_maximized; }
    /// After the window is shown: restores the docks' state under the crash marker. False (and the
    /// layout dropped, note() saying why) when Qt refuses the state.
    bool applyState(QMainWindow* window, QSettings& settings);
    /// The window has laid the restored state out: the marker goes.
    static void confirm(QSettings& settings);

    /// Writes `window`'s layout.
    static void save(const QMainWindow* window, QSettings& settings);

    /// What happened to the saved layout, in words ("" when it was restored or there was none).
    QString note() const { return m_note; }

private:
    void drop(QSettings& settings, const QString& why);

    QRect m_geometry;
    bool m_maximized = false;
    QByteArray m_state;
    QString m_note;
};

} // namespace ks::ui
