#include "canvas_tools/shape_alignment.h"

#include <algorithm>

namespace ks::ui {

std::vector<std::pair<std::uint32_t, QPointF>> alignmentMoves(const std::vector<std::pair<std::uint32_t, QRectF>>& boxes,
                                                              Alignment how)
{
    std::vector<std::pair<std::uint32_t, QPointF>> moves;
    if (boxes.size() < 2)
        return moves;
    QRectF all;
    for (const auto& [id, box] : boxes)
        all = all.united(box);
    const auto add = [&](std::uint32_t id, QPointF d) {
        if (d.x() != 0.0 || d.y() != 0.0)
            moves.emplace_back(id, d);
    };
    if (how == Alignment::DistributeHorizontally || how == Alignment::DistributeVertically) {
        if (boxes.size() < 3)
            return moves;
        const bool horizontal = how == Alignment::DistributeHorizontally;
        const auto centre = [horizontal](const QRectF& r) { return horizontal ? r.center().x() : r.center().y(); };
        std::vector<std::pair<std::uint32_t, QRectF>> sorted = boxes;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [&](const auto& a, const auto& b) { return centre(a.second) < centre(b.second); });
        const double first = centre(sorted.front().second);
        const double step = (centre(sorted.back().second) - first) / static_cast<double>(sorted.size() - 1);
        for (std::size_t i = 1; i + 1 < sorted.size(); ++i) {
            const double d = first + step * static_cast<double>(i) - centre(sorted[i].second);
            add(sorted[i].first, horizontal ? QPointF(d, 0.0) : QPointF(0.0, d));
        }
        return moves;
    }
    for (const auto& [id, box] : boxes) {
        switch (how) {
        case Alignment::Left:
            add(id, {all.left() - box.left(), 0.0});
            break;
        case Alignment::Centre:
            add(id, {all.center().x() - box.center().x(), 0.0});
            break;
        case Alignment::Right:
            add(id, {all.right() - box.right(), 0.0});
            break;
        case Alignment::Top:
            add(id, {0.0, all.bottom() - box.bottom()});
            break;
        case Alignment::Middle:
            add(id, {0.0, all.center().y() - box.center().y()});
            break;
        case Alignment::Bottom:
            add(id, {0.0, all.top() - box.top()});
            break;
        default:
            break;
        }
    }
    return moves;
}

} // namespace ks::ui
