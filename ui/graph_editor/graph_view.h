#pragma once

#include "sim/animation.h"

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QVector>
#include <QWidget>

#include <optional>
#include <vector>

namespace ks::ui {

/// One animated field shown in the graph editor: its animation in frames and document units, one
/// curve per component (x, y, z or r, g, b, a).
struct GraphChannel
{
    QString label;                 ///< "Strength", "Velocity"
    sim::Animation animation;
    QStringList componentNames;    ///< one empty name for a number; x y z; r g b a
    double lo = -1e300, hi = 1e300; ///< the field's range: dragged values stay inside it
};

/// A key of one component's curve.
struct GraphKeyRef
{
    int channel = -1;
    int component = 0;
    int key = -1;
    friend bool operator==(const GraphKeyRef&, const GraphKeyRef&) = default;
};

/// The graph editor's curve view: frames to the right, values up. Click a key to select it
/// (Shift: add to the selection), drag keys to move them in time (whole frames; markers snap) and
/// value, drag a selected key's Bézier handles, drag on empty space to box-select, F frames all,
/// the wheel zooms about the pointer (Ctrl: time only, Shift: value only), middle-drag or
/// Alt+drag pans. The widget owns no document data: it shows channels it is given and reports
/// edits (`channelEdited` while dragging, `gestureFinished` on release: one undo step).
class GraphView : public QWidget
{
    Q_OBJECT
public:
    explicit GraphView(QWidget* parent = nullptr);

    /// The channels to show. The selection is kept while the channels keep their keys (a drag's
    /// live edit comes back through here), else cleared.
    void setChannels(const QVector<GraphChannel>& channels);
    const QVector<GraphChannel>& channels() const { return m_channels; }
    void setMarkers(const QVector<int>& frames);
    void setCurrentFrame(int frame);

    const QVector<GraphKeyRef>& selection() const { return m_selection; }
    void setSelection(const QVector<GraphKeyRef>& keys);
    /// The selected keys of `channel` (indices, ascending, each once).
    std::vector<int> selectedKeys(int channel) const;

    /// Widget position of (frame, value) and back.
    QPointF toWidget(double frame, double value) const;
    QPointF toGraph(QPointF widget) const;
    /// Widget positions of a key and of its handles (on component `component`).
    QPointF keyPoint(const GraphKeyRef& key) const;
    QPointF inHandlePoint(const GraphKeyRef& key) const;
    QPointF outHandlePoint(const GraphKeyRef& key) const;
    /// Whether the key's in / out handle is drawn (and can be dragged): the segment it shapes is Bézier.
    bool showsInHandle(const GraphKeyRef& key) const;
    bool showsOutHandle(const GraphKeyRef& key) const;
    /// The visible graph area (frames, values).
    QRectF visibleRange() const { return m_view; }
    void setVisibleRange(const QRectF& range);
    /// Fits every key and handle into the view (F).
    void frameAll();

    QSize sizeHint() const override { return {640, 320}; }

signals:
    /// The animation of `channel` changed during a drag (live); the gesture ends with gestureFinished.
    void channelEdited(int channel, const ks::sim::Animation& animation);
    void gestureFinished();
    void selectionChanged();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    bool event(QEvent* event) override;

private:
    enum class Drag { None, Keys, InHandle, OutHandle, Box, Pan };
    struct Hit
    {
        Drag part = Drag::None;
        GraphKeyRef key;
    };
    Hit hitTest(QPointF pos) const;
    void dragKeys(QPointF pos);
    void dragHandle(QPointF pos);
    static QColor componentColor(int channel, int component, int components);
    double value(const GraphKeyRef& key) const;

    QVector<GraphChannel> m_channels;
    QVector<GraphKeyRef> m_selection;
    QVector<int> m_markers;
    int m_current = 0;
    QRectF m_view{-5.0, -0.5, 130.0, 4.0}; ///< x: frames, y: values (bottom = y, height up)

    Drag m_drag = Drag::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    GraphKeyRef m_dragKey;
    QVector<GraphChannel> m_dragOrigin; ///< the channels at the press
    QRectF m_panOrigin;
    bool m_moved = false;
};

} // namespace ks::ui
