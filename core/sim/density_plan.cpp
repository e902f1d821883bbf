// Density keyframes (paper §4, DESIGN §3.2): centre-of-mass planning with lockstep kd refinement.

#include "sim/world_impl.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

namespace ks::sim {

void World::Impl::planDensity(std::size_t index, std::int64_t k)
{
    const KeyframeDef& d = def.keyframes[index];
    KeyframeTargets& t = kf[index];
    const auto slot = static_cast<std::uint16_t>(index + 1);
    // On the last step the lockstep split pairs each particle with one point; record that pairing
    // as the particle's destination (the hold keeps it there, the editor shows it).
    std::vector<std::pair<std::uint32_t, Eigen::Vector3d>> final;
    const std::int64_t steps = d.arrival - d.activation;
    const std::int64_t N = d.arrival - k;
    const double u = static_cast<double>(k + 1 - d.activation) / static_cast<double>(steps);
    const double nh = static_cast<double>(N) * h;

    // Work lists per area: (particle, target point) pairs that are still driven by this keyframe.
    for (std::size_t a = 0; a < d.density.areas.size(); ++a) {
        std::vector<std::uint32_t> parts;
        std::vector<Eigen::Vector3d> pts;
        for (std::size_t c = 0; c < t.particles.size(); ++c) {
            if (t.area[c] != a || drive[t.particles[c]] != slot)
                continue;
            parts.push_back(t.particles[c]);
            pts.emplace_back(t.tx[c], t.ty[c], t.tz[c]);
        }
        if (parts.empty())
            continue;
        int full = 0;
        while ((std::size_t(1) << full) < parts.size())
            ++full;
        // Divisions increase as t -> tn; on the last step every division is a single particle
        // with a single point, which is what makes the final density exact.
        const int depth = N == 1 ? full
                                 : std::min({full, d.density.maxDepth, static_cast<int>(std::floor(u * full))});

        struct Range { std::size_t b, e; int depth; };
        std::vector<Range> todo{{0, parts.size(), depth}};
        while (!todo.empty()) {
            const Range r = todo.back();
            todo.pop_back();
            const std::size_t m = r.e - r.b;
            if (r.depth > 0 && m > 1) {
                Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
                for (std::size_t c = r.b; c < r.e; ++c) {
                    const Eigen::Vector3d q(p.x()[parts[c]], p.y()[parts[c]], p.z()[parts[c]]);
                    lo = lo.cwiseMin(q);
                    hi = hi.cwiseMax(q);
                }
                int axis = 0;
                (hi - lo).maxCoeff(&axis);
                const float* coord = axis == 0 ? p.x().data() : axis == 1 ? p.y().data() : p.z().data();
                const std::size_t mid = r.b + m / 2;
                // The same axis and the same counts for particles and points: lockstep split.
                std::nth_element(parts.begin() + std::ptrdiff_t(r.b), parts.begin() + std::ptrdiff_t(mid),
                                 parts.begin() + std::ptrdiff_t(r.e), [&](std::uint32_t i, std::uint32_t j) {
                                     return coord[i] < coord[j] || (coord[i] == coord[j] && i < j);
                                 });
                std::nth_element(pts.begin() + std::ptrdiff_t(r.b), pts.begin() + std::ptrdiff_t(mid),
                                 pts.begin() + std::ptrdiff_t(r.e), [&](const Eigen::Vector3d& q, const Eigen::Vector3d& w) {
                                     return q[axis] < w[axis]
                                         || (q[axis] == w[axis] && std::tie(q[0], q[1], q[2]) < std::tie(w[0], w[1], w[2]));
                                 });
                todo.push_back({mid, r.e, r.depth - 1});
                todo.push_back({r.b, mid, r.depth - 1});
                continue;
            }
            if (m == 1) {
                const std::uint32_t i = parts[r.b];
                tx[i] = static_cast<float>(pts[r.b].x());
                ty[i] = static_cast<float>(pts[r.b].y());
                tz[i] = static_cast<float>(pts[r.b].z());
                if (N == 1)
                    final.push_back({i, pts[r.b]});
                continue;
            }
            // One division: the same a_key for all of it, planned by its centre of mass X, V toward
            // the centroid P of its points. The kernel computes a_key from (t - x - N h v), so
            // t_i = (P - X - N h V) + x_i + N h v_i gives every member exactly the division's a_key.
            Eigen::Vector3d X = Eigen::Vector3d::Zero(), V = X, P = X;
            for (std::size_t c = r.b; c < r.e; ++c) {
                const std::uint32_t i = parts[c];
                X += Eigen::Vector3d(p.x()[i], p.y()[i], p.z()[i]);
                V += Eigen::Vector3d(p.vx()[i], p.vy()[i], p.vz()[i]);
                P += pts[c];
            }
            X /= double(m);
            V /= double(m);
            P /= double(m);
            const Eigen::Vector3d D = P - X - nh * V;
            for (std::size_t c = r.b; c < r.e; ++c) {
                const std::uint32_t i = parts[c];
                tx[i] = static_cast<float>(D.x() + p.x()[i] + nh * p.vx()[i]);
                ty[i] = static_cast<float>(D.y() + p.y()[i] + nh * p.vy()[i]);
                tz[i] = static_cast<float>(D.z() + p.z()[i] + nh * p.vz()[i]);
            }
        }
    }
    if (!final.empty()) {
        std::sort(final.begin(), final.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (std::size_t c = 0; c < t.particles.size(); ++c) {
            const auto it = std::lower_bound(final.begin(), final.end(), t.particles[c],
                                             [](const auto& a, std::uint32_t i) { return a.first < i; });
            if (it == final.end() || it->first != t.particles[c])
                continue;
            t.tx[c] = static_cast<float>(it->second.x());
            t.ty[c] = static_cast<float>(it->second.y());
            t.tz[c] = static_cast<float>(it->second.z());
        }
    }
}

} // namespace ks::sim
