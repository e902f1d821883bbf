#include "mesh_ghost.h"

#include <QPainter>
#include <algorithm>
#include <utility>

namespace ks::ui {

void MeshGhost::set(const geometry::Mesh* mesh)
{
    m_edges.clear();
    if (!mesh)
        return;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    edges.reserve(3 * mesh->triangles.size());
    for (const auto& t : mesh->triangles)
        for (int i = 0; i < 3; ++i)
            edges.emplace_back(std::minmax(t[i], t[(i + 1) % 3]));
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const std::size_t stride = edges.size() / kMaxEdges + 1;
    for (std::size_t i = 0; i < edges.size(); i += stride)
        m_edges.push_back({mesh->vertices[edges[i].first], mesh->vertices[edges[i].second]});
}

void MeshGhost::draw(QPainter& painter, const ViewCamera& camera, QSize size) const
{
    QPen pen(QColor(120, 200, 255, 70), 1.0);
    pen.setCosmetic(true);
    painter.setPen(pen);
    std::vector<QLineF> lines;
    lines.reserve(m_edges.size());
    for (const auto& [a, b] : m_edges) {
        QPointF pa, pb;
        if (camera.project(a, size, &pa) && camera.project(b, size, &pb))
            lines.emplace_back(pa, pb);
    }
    painter.drawLines(lines.data(), static_cast<int>(lines.size()));
}

} // namespace ks::ui
