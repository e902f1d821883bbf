#include "mesh_outline.h"

namespace ks::ui {

QPainterPath projectedMeshPath(const geometry::Mesh& mesh)
{
    QPainterPath path;
    path.setFillRule(Qt::WindingFill);
    if (mesh.triangles.size() > kMaxOutlinedTriangles)
        return path;
    for (const auto& t : mesh.triangles) {
        QPointF a(mesh.vertices[t[0]].x(), mesh.vertices[t[0]].y());
        const QPointF b(mesh.vertices[t[1]].x(), mesh.vertices[t[1]].y());
        QPointF c(mesh.vertices[t[2]].x(), mesh.vertices[t[2]].y());
        const double twiceArea = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        if (twiceArea == 0.0)
            continue;
        if (twiceArea < 0.0)
            std::swap(a, c);
        path.moveTo(a);
        path.lineTo(b);
        path.lineTo(c);
        path.closeSubpath();
    }
    return path;
}

} // namespace ks::ui
