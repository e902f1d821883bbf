#pragma once

#include "field_editor.h"

#include <vector>

class QLineEdit;
class QToolButton;

namespace ks::ui {

/// The plot of a Curve field's samples (a keyframe's force weight, the paper's r_i schedule from
/// activation to arrival): the samples evenly spaced left to right, values [lo, hi] bottom to top,
/// joined by lines. Drag a point up or down to change it (one edit on release).
class CurvePlot : public QWidget
{
    Q_OBJECT
public:
    CurvePlot(double lo, double hi, QWidget* parent = nullptr);
    void setSamples(const std::vector<double>& samples);
    const std::vector<double>& samples() const { return m_samples; }
    /// Widget position of sample `i`.
    QPointF pointOf(int i) const;
    QSize sizeHint() const override { return {220, 96}; }
    QSize minimumSizeHint() const override { return {120, 72}; }

signals:
    /// The artist dragged a sample (on release).
    void edited(const std::vector<double>& samples);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    QRectF plot() const;
    double m_lo, m_hi;
    std::vector<double> m_samples;
    int m_dragged = -1;
    bool m_changed = false;
};

/// The inspector's editor of a Curve field: the plot to shape it with the mouse, buttons that add
/// or remove a point (the curve resampled, its shape kept), and the samples as text below for exact
/// numbers ("1, 0.5, 0").
class CurveEditor : public FieldEditor
{
    Q_OBJECT
public:
    CurveEditor(const doc::FieldInfo& field, QWidget* parent);
    CurvePlot* plot() const { return m_plot; }

protected:
    void show(const doc::FieldValue& value) override;

private:
    /// The curve with `count` samples, linearly interpolated from the current ones.
    std::vector<double> resampled(int count) const;

    CurvePlot* m_plot;
    QLineEdit* m_line;
    QToolButton* m_more;
    QToolButton* m_fewer;
};

} // namespace ks::ui
