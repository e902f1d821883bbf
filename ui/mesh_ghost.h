#pragma once

#include "geometry/mesh.h"
#include "view_camera.h"

#include <Eigen/Core>
#include <QSize>
#include <array>
#include <vector>

class QPainter;

namespace ks::ui {

/// The wireframe of the selected mesh shape, drawn faintly over the viewport's particles so the
/// artist sees the target the particles will form while orbiting around it. Each edge once; a
/// mesh of more than kMaxEdges edges shows every n-th edge (enough to read the form).
class MeshGhost
{
public:
    static constexpr std::size_t kMaxEdges = 60000;

    /// The mesh to show (placed, scene units); nullptr: none.
    void set(const geometry::Mesh* mesh);
    bool empty() const { return m_edges.empty(); }
    std::size_t edgeCount() const { return m_edges.size(); }
    /// Draws the edges in front of a perspective eye, projected by `camera` onto a widget of `size`.
    void draw(QPainter& painter, const ViewCamera& camera, QSize size) const;

private:
    std::vector<std::array<Eigen::Vector3d, 2>> m_edges;
};

} // namespace ks::ui
