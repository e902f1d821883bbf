#include "curve_editor.h"

#include <QHBoxLayout>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ks::ui {

CurvePlot::CurvePlot(double lo, double hi, QWidget* parent) : QWidget(parent), m_lo(lo), m_hi(hi)
{
    setObjectName(QStringLiteral("curvePlot"));
    setMouseTracking(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setFixedHeight(96);
}

void CurvePlot::setSamples(const std::vector<double>& samples)
{
    if (m_dragged >= 0)
        return; // the drag shows its own until release
    m_samples = samples;
    update();
}

QRectF CurvePlot::plot() const
{
    return QRectF(rect()).adjusted(8, 8, -8, -8);
}

QPointF CurvePlot::pointOf(int i) const
{
    const QRectF r = plot();
    const double n = std::max<double>(1.0, static_cast<double>(m_samples.size()) - 1.0);
    const double v = (m_samples[static_cast<std::size_t>(i)] - m_lo) / std::max(1e-12, m_hi - m_lo);
    return {r.left() + r.width() * i / n, r.bottom() - r.height() * v};
}

void CurvePlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette& pal = palette();
    p.fillRect(rect(), pal.base());
    const QRectF r = plot();
    p.setPen(QPen(pal.mid().color(), 0.5));
    for (int i = 0; i <= 4; ++i) {
        const double y = r.top() + r.height() * i / 4;
        p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
    }
    p.drawRect(r);
    if (m_samples.empty())
        return;
    QPainterPath path;
    for (int i = 0; i < static_cast<int>(m_samples.size()); ++i)
        i == 0 ? path.moveTo(pointOf(i)) : path.lineTo(pointOf(i));
    const QColor line(70, 130, 220);
    p.setPen(QPen(line, 1.8));
    p.drawPath(path);
    for (int i = 0; i < static_cast<int>(m_samples.size()); ++i) {
        p.setPen(QPen(pal.text().color(), 1.0));
        p.setBrush(i == m_dragged ? QColor(255, 200, 40) : line);
        p.drawEllipse(pointOf(i), 4.0, 4.0);
    }
}

void CurvePlot::mousePressEvent(QMouseEvent* event)
{
    m_dragged = -1;
    double best = 8.0;
    for (int i = 0; i < static_cast<int>(m_samples.size()); ++i) {
        const QPointF d = pointOf(i) - event->position();
        if (std::hypot(d.x(), d.y()) <= best) {
            best = std::hypot(d.x(), d.y());
            m_dragged = i;
        }
    }
    m_changed = false;
    update();
}

void CurvePlot::mouseMoveEvent(QMouseEvent* event)
{
    if (m_dragged < 0)
        return;
    const QRectF r = plot();
    const double v = m_lo + (r.bottom() - event->position().y()) / r.height() * (m_hi - m_lo);
    // Values land on hundredths: 0.25 reads better than 0.2517.
    const double rounded = std::clamp(std::round(v * 100.0) / 100.0, m_lo, m_hi);
    double& sample = m_samples[static_cast<std::size_t>(m_dragged)];
    if (rounded != sample) {
        sample = rounded;
        m_changed = true;
        update();
    }
}

void CurvePlot::mouseReleaseEvent(QMouseEvent*)
{
    const bool changed = std::exchange(m_changed, false);
    m_dragged = -1;
    update();
    if (changed)
        emit edited(m_samples);
}

CurveEditor::CurveEditor(const doc::FieldInfo& f, QWidget* parent)
    : FieldEditor(f, parent), m_plot(new CurvePlot(f.lo, f.hi, this)), m_line(new QLineEdit(this)),
      m_more(new QToolButton(this)), m_fewer(new QToolButton(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(m_plot);
    auto* row = new QHBoxLayout;
    row->addWidget(m_line, 1);
    m_fewer->setText(QStringLiteral("−"));
    m_fewer->setObjectName(QStringLiteral("curveFewer"));
    m_fewer->setToolTip(tr("One point fewer (the curve keeps its shape)"));
    m_more->setText(QStringLiteral("+"));
    m_more->setObjectName(QStringLiteral("curveMore"));
    m_more->setToolTip(tr("One point more (the curve keeps its shape)"));
    row->addWidget(m_fewer);
    row->addWidget(m_more);
    layout->addLayout(row);
    setFocusProxy(m_line);
    m_line->setPlaceholderText(tr("samples from start to arrival, e.g. 1, 0.5, 0"));
    m_line->setToolTip(tr("Drag the points above, or type the samples"));
    connect(m_plot, &CurvePlot::edited, this, [this](const std::vector<double>& s) { emit edited(s); });
    connect(m_more, &QToolButton::clicked, this, [this] { emit edited(resampled(static_cast<int>(m_plot->samples().size()) + 1)); });
    connect(m_fewer, &QToolButton::clicked, this, [this] {
        if (m_plot->samples().size() > 2)
            emit edited(resampled(static_cast<int>(m_plot->samples().size()) - 1));
    });
    connect(m_line, &QLineEdit::editingFinished, this, [this] {
        if (!m_line->isModified())
            return;
        m_line->setModified(false);
        std::vector<double> samples;
        for (const QString& part : m_line->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            bool ok = false;
            const double v = locale().toDouble(part.trimmed(), &ok);
            samples.push_back(ok ? v : std::numeric_limits<double>::quiet_NaN());
        }
        emit edited(samples);
    });
}

std::vector<double> CurveEditor::resampled(int count) const
{
    const std::vector<double>& s = m_plot->samples();
    std::vector<double> out;
    if (s.size() < 2 || count < 2)
        return s;
    for (int i = 0; i < count; ++i) {
        const double f = static_cast<double>(i) / (count - 1) * static_cast<double>(s.size() - 1);
        const auto j = std::min(static_cast<std::size_t>(f), s.size() - 2);
        const double t = f - static_cast<double>(j);
        out.push_back(std::round((s[j] + (s[j + 1] - s[j]) * t) * 1000.0) / 1000.0);
    }
    return out;
}

void CurveEditor::show(const doc::FieldValue& v)
{
    const auto* samples = std::get_if<std::vector<double>>(&v);
    if (!samples)
        return;
    m_plot->setSamples(*samples);
    QStringList parts;
    for (const double x : *samples)
        parts << locale().toString(x, 'g', 6);
    m_line->setText(parts.join(QStringLiteral(", ")));
    m_line->setModified(false);
    m_fewer->setEnabled(samples->size() > 2);
}

} // namespace ks::ui
