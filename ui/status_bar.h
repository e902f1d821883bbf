#pragma once

#include <QList>
#include <QPointer>
#include <QStatusBar>

namespace ks::ui {

/// The main window's status bar. QStatusBar draws a temporary message up to its first permanent
/// widget and cuts it there mid-letter, flush against the widget, so a long hint reads as if it ran
/// under the frame and fps labels. This one draws the message elided ("…") with a gap before the
/// widgets and puts the whole of it in the bar's tooltip. A message has priority over the widgets
/// named in setFoldOrder(): while one shows that does not fit, they are hidden in that order until
/// it fits or has 45% of the bar, and come back when it clears (one with focus is never hidden);
/// without a message they give way only when they do not fit side by side.
class StatusBar : public QStatusBar
{
    Q_OBJECT

public:
    explicit StatusBar(QWidget* parent = nullptr);

    /// Where the temporary message is drawn: from the left edge to a gap before the leftmost
    /// visible widget.
    QRect messageRect() const;
    /// The message as drawn: whole when it fits, else elided at the right with "…".
    QString shownMessage() const;
    /// The permanent widgets that give way to a long message, the first first. Nothing else may
    /// show or hide them (the bar restores what it hid).
    void setFoldOrder(const QList<QWidget*>& widgets);
    /// The widgets hidden for the current message.
    QList<QWidget*> folded() const;
    /// QStatusBar's height, but no width of its own: the widgets' widths never make the window
    /// wider than the artist made it (they fold instead).
    QSize minimumSizeHint() const override;

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void updateTip();
    void fold();

    QList<QWidget*> m_foldOrder;
    QList<QWidget*> m_folded;
    bool m_folding = false;
};

} // namespace ks::ui
