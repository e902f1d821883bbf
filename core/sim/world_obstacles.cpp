#include "sim/world_impl.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ks::sim {

namespace {

// How far outside the boundary a pushed-out particle is put (scene units).
constexpr double kObstacleGap = 1e-4;

// Inside test in the xy plane: a disk (open), or the even-odd rule over every ring of the polygon
// (parts are disjoint and holes lie inside their part, so crossings of all edges count correctly).
bool insidePrism(const ObstacleGeom& o, double x, double y)
{
    if (o.circle) {
        const double dx = x - o.cx, dy = y - o.cy;
        return dx * dx + dy * dy < o.radius * o.radius;
    }
    bool in = false;
    for (std::size_t e = 0; e < o.ax.size(); ++e) {
        const double ay = o.ay[e], by = o.by[e];
        if ((ay > y) != (by > y)) {
            const double xi = o.ax[e] + (y - ay) * (o.bx[e] - o.ax[e]) / (by - ay);
            if (x < xi)
                in = !in;
        }
    }
    return in;
}

// Inside test in 3D: the bounds first, then the prism's plane test or the volume's own.
bool insideObstacle(const ObstacleGeom& o, double x, double y, double z)
{
    if (x < o.minX || x > o.maxX || y < o.minY || y > o.maxY || z < o.minZ || z > o.maxZ)
        return false;
    return o.volume ? o.volume->contains(geometry::Point3(x, y, z)) : insidePrism(o, x, y);
}

// Splits v = v_n n + v_t at the unit outward normal n:
//   v' = -restitution v_n n + (1 - friction) v_t   when moving inward (v_n < 0),
//   v' =              v_n n + (1 - friction) v_t   otherwise (already leaving).
void respond(const ObstacleGeom& o, const geometry::Point3& n, float& vx, float& vy, float& vz)
{
    const geometry::Point3 v(vx, vy, vz);
    const double vn = v.dot(n);
    const geometry::Point3 vt = v - vn * n;
    const double vn2 = vn < 0.0 ? -o.restitution * vn : vn;
    const geometry::Point3 out = (1.0 - o.friction) * vt + vn2 * n;
    vx = static_cast<float>(out.x());
    vy = static_cast<float>(out.y());
    vz = static_cast<float>(out.z());
}

// A free particle that ended a step inside a sphere, box or mesh: put it kObstacleGap outside the
// nearest surface point along the outward normal there, and respond along that normal.
void pushOutOfVolume(const ObstacleGeom& o, float& x, float& y, float& z, float& vx, float& vy, float& vz)
{
    const geometry::SurfacePoint s = o.volume->nearest(geometry::Point3(x, y, z));
    const geometry::Point3 q = s.point + kObstacleGap * s.normal;
    x = static_cast<float>(q.x());
    y = static_cast<float>(q.y());
    z = static_cast<float>(q.z());
    respond(o, s.normal, vx, vy, vz);
}

// A free particle that ended a step inside obstacle o: put it kObstacleGap outside the nearest
// boundary point q with outward normal n, and split its velocity v = v_n n + v_t:
//   v' = -restitution v_n n + (1 - friction) v_t   when moving inward (v_n < 0),
//   v' =              v_n n + (1 - friction) v_t   otherwise (already leaving).
// The prism is extruded along z, so v_z is tangential.
void pushOut(const ObstacleGeom& o, float& x, float& y, float& vx, float& vy, float& vz)
{
    const double px = x, py = y;
    double qx = px, qy = py, nx = 1.0, ny = 0.0;
    if (o.circle) {
        double dx = px - o.cx, dy = py - o.cy;
        const double len = std::sqrt(dx * dx + dy * dy);
        if (len > 1e-12) {
            nx = dx / len;
            ny = dy / len;
        }
        qx = o.cx + o.radius * nx;
        qy = o.cy + o.radius * ny;
    } else {
        double best = std::numeric_limits<double>::infinity();
        std::size_t edge = 0;
        for (std::size_t e = 0; e < o.ax.size(); ++e) {
            const double ex = o.bx[e] - o.ax[e], ey = o.by[e] - o.ay[e];
            const double len2 = ex * ex + ey * ey;
            const double t = len2 > 0.0 ? std::clamp(((px - o.ax[e]) * ex + (py - o.ay[e]) * ey) / len2, 0.0, 1.0) : 0.0;
            const double cx = o.ax[e] + t * ex, cy = o.ay[e] + t * ey;
            const double d2 = (px - cx) * (px - cx) + (py - cy) * (py - cy);
            if (d2 < best) {
                best = d2;
                edge = e;
                qx = cx;
                qy = cy;
            }
        }
        const double ex = o.bx[edge] - o.ax[edge], ey = o.by[edge] - o.ay[edge];
        const double len = std::max(std::sqrt(ex * ex + ey * ey), 1e-300);
        nx = ey / len;
        ny = -ex / len;
        // The edge's perpendicular points out on one side only; which one depends on the ring's
        // orientation (outer or hole), so ask the inside test.
        if (insidePrism(o, qx + kObstacleGap * nx, qy + kObstacleGap * ny)) {
            nx = -nx;
            ny = -ny;
        }
    }
    x = static_cast<float>(qx + kObstacleGap * nx);
    y = static_cast<float>(qy + kObstacleGap * ny);
    const double vn = vx * nx + vy * ny;
    const double tx = vx - vn * nx, ty = vy - vn * ny;
    const double keep = 1.0 - o.friction;
    const double vn2 = vn < 0.0 ? -o.restitution * vn : vn;
    vx = static_cast<float>(keep * tx + vn2 * nx);
    vy = static_cast<float>(keep * ty + vn2 * ny);
    vz = static_cast<float>(keep * vz);
}

} // namespace

ObstacleGeom prepareObstacle(const ObstacleDef& d)
{
    ObstacleGeom o;
    o.restitution = d.restitution;
    o.friction = d.friction;
    o.minZ = -std::numeric_limits<double>::infinity();
    o.maxZ = std::numeric_limits<double>::infinity();
    if (d.kind == ObstacleKind::Sphere || d.kind == ObstacleKind::Box || d.kind == ObstacleKind::Mesh) {
        geometry::VolumeDef v;
        v.kind = d.kind == ObstacleKind::Sphere ? geometry::VolumeKind::Sphere
            : d.kind == ObstacleKind::Box       ? geometry::VolumeKind::Box
                                                : geometry::VolumeKind::Mesh;
        v.center = d.center;
        v.radius = d.radius;
        v.halfExtents = d.halfExtents;
        v.mesh = d.mesh;
        o.circle = false;
        o.volume = std::make_shared<const geometry::Volume>(v);
        const auto [lo, hi] = o.volume->bounds();
        o.minX = lo.x();
        o.minY = lo.y();
        o.minZ = lo.z();
        o.maxX = hi.x();
        o.maxY = hi.y();
        o.maxZ = hi.z();
        return o;
    }
    if (d.kind == ObstacleKind::Circle) {
        o.circle = true;
        o.cx = d.center.x();
        o.cy = d.center.y();
        o.radius = d.radius;
        o.minX = o.cx - o.radius;
        o.maxX = o.cx + o.radius;
        o.minY = o.cy - o.radius;
        o.maxY = o.cy + o.radius;
        return o;
    }
    o.circle = false;
    o.minX = o.minY = std::numeric_limits<double>::infinity();
    o.maxX = o.maxY = -o.minX;
    auto ring = [&](const geometry::Ring& r) {
        const std::size_t m = r.points.size();
        for (std::size_t i = 0; i < m; ++i) {
            const geometry::Point& a = r.points[i];
            const geometry::Point& b = r.points[(i + 1) % m];
            o.ax.push_back(a.x());
            o.ay.push_back(a.y());
            o.bx.push_back(b.x());
            o.by.push_back(b.y());
            o.minX = std::min(o.minX, a.x());
            o.maxX = std::max(o.maxX, a.x());
            o.minY = std::min(o.minY, a.y());
            o.maxY = std::max(o.maxY, a.y());
        }
    };
    for (const auto& part : d.shape.parts) {
        ring(part.outer);
        for (const auto& hole : part.holes)
            ring(hole);
    }
    return o;
}

// ---------------------------------------------------------------------------------------------
// Obstacles (issue 6): collision of free particles, the hc test of plausibility

bool World::Impl::insideAnyObstacle(double x, double y, double z) const
{
    if (x < obMinX || x > obMaxX || y < obMinY || y > obMaxY || z < obMinZ || z > obMaxZ)
        return false;
    for (const ObstacleGeom& o : obstacles)
        if (insideObstacle(o, x, y, z))
            return true;
    return false;
}

void World::Impl::collide(std::size_t b, std::size_t e)
{
    // Per particle, no shared state: identical for any partition. Keyframed particles in Travel
    // are left alone (pushing them would break the exact arrival); plausibility steers them.
    for (std::size_t i = b; i < e; ++i) {
        if (slots[drive[i]].mode == SlotMode::Travel)
            continue;
        const double x = p.x()[i], y = p.y()[i], z = p.z()[i];
        if (x < obMinX || x > obMaxX || y < obMinY || y > obMaxY || z < obMinZ || z > obMaxZ)
            continue;
        for (const ObstacleGeom& o : obstacles) {
            if (!insideObstacle(o, p.x()[i], p.y()[i], p.z()[i]))
                continue;
            if (o.volume)
                pushOutOfVolume(o, p.x()[i], p.y()[i], p.z()[i], p.vx()[i], p.vy()[i], p.vz()[i]);
            else
                pushOut(o, p.x()[i], p.y()[i], p.vx()[i], p.vy()[i], p.vz()[i]);
        }
    }
}

} // namespace ks::sim
