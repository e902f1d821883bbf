#include "light_gizmos.h"

#include "document/commands/light_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"

#include <QLineF>
#include <QPainter>
#include <QPainterPath>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks::ui {

namespace {

/// A direction's part in the canvas plane, of unit length; empty when it points along z.
std::optional<QPointF> planeDirection(const Eigen::Vector3d& d)
{
    const double len = std::hypot(d.x(), d.y());
    if (!(len > 1e-9))
        return std::nullopt;
    return QPointF(d.x() / len, d.y() / len);
}

QColor lightColor(const render::Light& light)
{
    const double m = std::max({light.color.x(), light.color.y(), light.color.z(), 1e-9});
    const auto c = [m](double v) {
        return static_cast<int>(std::lround(std::clamp(v / m, 0.0, 1.0) * 255.0));
    };
    return QColor(c(light.color.x()), c(light.color.y()), c(light.color.z()));
}

} // namespace

render::Light LightGizmos::shown(std::size_t index) const
{
    if (m_drag && m_drag->index == index)
        return m_drag->now;
    return m_document->scene().settings.lights[index];
}

std::optional<QPointF> LightGizmos::tailOf(const render::Light& light) const
{
    const auto dir = planeDirection(light.direction);
    if (!dir)
        return std::nullopt;
    // Upstream of the view's centre, so the arrow comes in from where the light does.
    const doc::Settings& s = m_document->scene().settings;
    const double reach = 0.45 * s.viewHeight;
    return QPointF(s.viewCenterX, s.viewCenterY) - *dir * reach;
}

std::optional<QPointF> LightGizmos::handleOf(const render::Light& light,
                                             std::optional<QPointF> fixedTail) const
{
    if (light.kind == render::LightKind::Point)
        return QPointF(light.position.x(), light.position.y());
    const auto dir = planeDirection(light.direction);
    const auto tail = fixedTail ? fixedTail : tailOf(light);
    if (!dir || !tail)
        return std::nullopt;
    return *tail + *dir * (kArrowLength * m_document->scene().settings.viewHeight);
}

std::optional<QPointF> LightGizmos::handle(std::size_t index) const
{
    if (!m_visible || index >= m_document->scene().settings.lights.size())
        return std::nullopt;
    const bool mine = m_drag && m_drag->index == index;
    return handleOf(shown(index), mine ? std::optional(m_drag->tail) : std::nullopt);
}

std::optional<QPointF> LightGizmos::arrowTail(std::size_t index) const
{
    if (!m_visible || index >= m_document->scene().settings.lights.size())
        return std::nullopt;
    if (m_drag && m_drag->index == index)
        return m_drag->tail;
    const render::Light& light = m_document->scene().settings.lights[index];
    return light.kind == render::LightKind::Directional ? tailOf(light) : std::nullopt;
}

void LightGizmos::draw(QPainter& painter, double unitsPerPixel) const
{
    if (!m_visible)
        return;
    const std::size_t n = m_document->scene().settings.lights.size();
    painter.save();
    for (std::size_t i = 0; i < n; ++i) {
        const render::Light light = shown(i);
        const auto head = handle(i);
        if (!head)
            continue;
        const QColor fill = lightColor(light);
        // The light's colour over a dark halo, so a white light reads on a white canvas.
        QPen halo(QColor(20, 20, 20, 200), 5.0 * unitsPerPixel);
        halo.setCapStyle(Qt::RoundCap);
        QPen stroke(fill, 2.5 * unitsPerPixel);
        stroke.setCapStyle(Qt::RoundCap);
        const QPen outline(QColor(20, 20, 20, 230), 1.5 * unitsPerPixel);
        if (light.kind == render::LightKind::Point) {
            // A bulb: a filled disc with short rays.
            const double r = 7.0 * unitsPerPixel;
            for (const QPen& pen : {halo, stroke}) {
                painter.setPen(pen);
                for (int k = 0; k < 8; ++k) {
                    const double a = k * std::numbers::pi / 4.0;
                    const QPointF u(std::cos(a), std::sin(a));
                    painter.drawLine(*head + u * (r * 1.5), *head + u * (r * 2.1));
                }
            }
            painter.setPen(outline);
            painter.setBrush(fill);
            painter.drawEllipse(*head, r, r);
        } else {
            const QPointF tail = *arrowTail(i);
            const QLineF shaft(tail, *head);
            const QPointF u = (*head - tail) / std::max(shaft.length(), 1e-12);
            const QPointF side(-u.y(), u.x());
            const double h = 16.0 * unitsPerPixel;
            QPainterPath tip;
            tip.moveTo(*head + u * (h * 0.3));
            tip.lineTo(*head - u * h + side * (h * 0.55));
            tip.lineTo(*head - u * h - side * (h * 0.55));
            tip.closeSubpath();
            for (const QPen& pen : {halo, stroke}) {
                painter.setPen(pen);
                painter.drawLine(tail, *head - u * h);
            }
            painter.setPen(outline);
            painter.setBrush(fill);
            painter.drawPath(tip);
            painter.drawEllipse(tail, 3.5 * unitsPerPixel, 3.5 * unitsPerPixel);
        }
    }
    painter.restore();
}

bool LightGizmos::press(QPointF scene, double unitsPerPixel)
{
    m_drag.reset();
    if (!m_visible)
        return false;
    const std::vector<render::Light>& lights = m_document->scene().settings.lights;
    // The topmost (last drawn) gizmo under the pointer wins.
    for (std::size_t i = lights.size(); i-- > 0;) {
        const auto head = handle(i);
        if (!head || QLineF(scene, *head).length() > kGrabPx * unitsPerPixel)
            continue;
        Drag drag;
        drag.index = i;
        drag.before = lights[i];
        drag.now = lights[i];
        drag.pressed = scene;
        drag.tail = tailOf(lights[i]).value_or(QPointF());
        m_drag = drag;
        return true;
    }
    return false;
}

render::Light LightGizmos::dragged(QPointF scene) const
{
    render::Light light = m_drag->before;
    if (light.kind == render::LightKind::Point) {
        const QPointF moved = scene - m_drag->pressed;
        light.position.x() += moved.x();
        light.position.y() += moved.y();
        return light;
    }
    const QPointF toward = scene - m_drag->tail;
    const double len = std::hypot(toward.x(), toward.y());
    if (!(len > 1e-12))
        return light;
    // Turned in the canvas plane: the unit direction keeps its z, the rest lies along the pointer.
    const Eigen::Vector3d unit = light.direction.normalized();
    const double inPlane = std::sqrt(std::max(0.0, 1.0 - unit.z() * unit.z()));
    light.direction = Eigen::Vector3d(toward.x() / len * inPlane, toward.y() / len * inPlane, unit.z());
    return light;
}

void LightGizmos::move(QPointF scene)
{
    if (m_drag)
        m_drag->now = dragged(scene);
}

QString LightGizmos::release(QPointF scene)
{
    if (!m_drag)
        return {};
    const render::Light light = dragged(scene);
    const std::size_t index = m_drag->index;
    m_drag.reset();
    try {
        if (QUndoCommand* command = doc::ChangeLights::editLight(m_document, index, light))
            m_document->undoStack()->push(command);
    } catch (const doc::DocumentError& e) {
        return doc::describeError(m_document->scene(), e);
    }
    return {};
}

} // namespace ks::ui
