#pragma once

#include "geometry/mesh.h"

#include <QPainterPath>
#include <cstddef>

namespace ks::ui {

/// Meshes with more triangles than this show their bounds rectangle on the canvas instead.
inline constexpr std::size_t kMaxOutlinedTriangles = 50000;

/// A placed mesh seen on the canvas, the 2D drawing plane looking down -z: its triangles projected
/// onto the xy plane, each turned counter-clockwise so that with the winding fill rule they add up
/// to the mesh's silhouette (front and back faces would otherwise cancel) while their edges draw
/// its wireframe. Triangles seen edge-on are left out. Empty for more than kMaxOutlinedTriangles.
QPainterPath projectedMeshPath(const geometry::Mesh& mesh);

} // namespace ks::ui
