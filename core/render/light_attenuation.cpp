#include "render/light_attenuation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

namespace ks::render {

namespace {

template <typename Job>
void runSlices(int threads, const Job& job)
{
    if (threads <= 1) {
        job(0);
        return;
    }
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t)
        workers.emplace_back([&job, t] { job(t); });
    job(0);
    for (std::thread& w : workers)
        w.join();
}

bool usable(const ParticleView& p, std::size_t i)
{
    const float z = p.z ? p.z[i] : 0.0f;
    return std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(z) && std::isfinite(p.size[i]) &&
           std::isfinite(p.a[i]) && p.a[i] > 0.0f;
}

Eigen::Vector3d positionOf(const ParticleView& p, std::size_t i)
{
    return {p.x[i], p.y[i], p.z ? p.z[i] : 0.0f};
}

float opacityOf(const ParticleView& p, std::size_t i)
{
    return std::min(p.a[i], 1.0f);
}

/// Optical depth in the map at (u, v), bilinear between texel centres; 0 outside.
float sample(const float* face, int n, float u, float v)
{
    const float x = u - 0.5f;
    const float y = v - 0.5f;
    const float fx0 = std::floor(x);
    const float fy0 = std::floor(y);
    const int x0 = static_cast<int>(fx0);
    const int y0 = static_cast<int>(fy0);
    const float tx = x - fx0;
    const float ty = y - fy0;
    auto at = [face, n](int cx, int cy) {
        return cx >= 0 && cy >= 0 && cx < n && cy < n ? face[static_cast<std::size_t>(cy) * n + cx] : 0.0f;
    };
    const float top = at(x0, y0) * (1.0f - tx) + at(x0 + 1, y0) * tx;
    const float bottom = at(x0, y0 + 1) * (1.0f - tx) + at(x0 + 1, y0 + 1) * tx;
    return top * (1.0f - ty) + bottom * ty;
}

/// Tent weights of the texels within `radius` of c along one axis; returns the first texel.
int tent(float c, float radius, float* w, int& count, float& sum)
{
    const int first = static_cast<int>(std::ceil(c - radius - 0.5f));
    const int last = static_cast<int>(std::floor(c + radius - 0.5f));
    count = 0;
    sum = 0.0f;
    const float inv = 1.0f / radius;
    for (int j = first; j <= last; ++j) {
        const float d = std::fabs((static_cast<float>(j) + 0.5f) - c);
        const float weight = std::max(0.0f, 1.0f - d * inv);
        w[count++] = weight;
        sum += weight;
    }
    return first;
}

void deposit(float* face, int n, float u, float v, float radius, float tau)
{
    constexpr int kMax = 2 * static_cast<int>(LightAttenuation::kMaxFootprintTexels) + 2;
    float wu[kMax], wv[kMax];
    int cu = 0, cv = 0;
    float su = 0.0f, sv = 0.0f;
    const int iu = tent(u, radius, wu, cu, su);
    const int iv = tent(v, radius, wv, cv, sv);
    if (!(su > 0.0f) || !(sv > 0.0f))
        return;
    const float scale = tau / (su * sv);
    for (int b = 0; b < cv; ++b) {
        const int y = iv + b;
        if (y < 0 || y >= n)
            continue;
        float* row = face + static_cast<std::size_t>(y) * n;
        const float rowScale = scale * wv[b];
        for (int a = 0; a < cu; ++a) {
            const int x = iu + a;
            if (x >= 0 && x < n)
                row[x] += rowScale * wu[a];
        }
    }
}

} // namespace

bool LightAttenuation::compute(const ParticleView& p, const Light& light, float sizeMultiplier, float absorption,
                               int mapSize, int threads, std::vector<float>& transmittance,
                               const RenderStop& stop)
{
    const std::size_t n = p.count;
    transmittance.assign(n, 1.0f);
    m_points.resize(n);
    m_keys.resize(n);
    if (n == 0)
        return true;
    threads = std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(n / 4096, 1))));
    const double pi = std::numbers::pi;
    const bool directional = light.kind == LightKind::Directional;
    int faceSize = mapSize;
    int faces = 1;

    Eigen::Vector3d d = light.direction.normalized();
    Eigen::Vector3d e1, e2;
    double originU = 0.0, originV = 0.0, texel = 1.0;
    if (directional) {
        // A basis of the plane square to the light; the axis least along d seeds it.
        Eigen::Index axis = 0;
        d.cwiseAbs().minCoeff(&axis);
        e1 = d.cross(Eigen::Vector3d::Unit(axis)).normalized();
        e2 = d.cross(e1);
        // The map covers the particles' extent in that plane (min and max are exact, whatever the
        // slicing), padded by the largest radius.
        double lo1 = std::numeric_limits<double>::infinity(), hi1 = -lo1, lo2 = lo1, hi2 = -lo1;
        double radiusSum = 0.0, radiusMax = 0.0;
        std::size_t counted = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!usable(p, i))
                continue;
            const Eigen::Vector3d x = positionOf(p, i);
            const double s1 = x.dot(e1), s2 = x.dot(e2);
            lo1 = std::min(lo1, s1);
            hi1 = std::max(hi1, s1);
            lo2 = std::min(lo2, s2);
            hi2 = std::max(hi2, s2);
            const double r = std::fabs(static_cast<double>(p.size[i]) * sizeMultiplier);
            radiusSum += r;
            radiusMax = std::max(radiusMax, r);
            ++counted;
        }
        if (counted == 0)
            return true;
        const double pad = radiusMax * 1.01 + 1e-9;
        const double extent = std::max({hi1 - lo1, hi2 - lo2, 1e-9}) + 2.0 * pad;
        // Texels no finer than about a particle radius: finer maps would leave light leaking
        // between the deposits of a cloud of big particles.
        const double meanRadius = radiusSum / static_cast<double>(counted);
        texel = std::max(extent / mapSize, meanRadius / 1.5);
        faceSize = std::clamp(static_cast<int>(std::ceil(extent / texel)), 1, mapSize);
        originU = 0.5 * (lo1 + hi1) - 0.5 * faceSize * texel;
        originV = 0.5 * (lo2 + hi2) - 0.5 * faceSize * texel;
    } else {
        faces = 6;
        faceSize = std::max(8, mapSize / 2);
    }

    const float kAbsorb = static_cast<float>(absorption * pi);
    runSlices(threads, [&](int t) {
        for (std::size_t i = n * t / threads, end = n * (t + 1) / threads; i < end; ++i) {
            MapPoint& m = m_points[i];
            m.face = -1;
            float key = 0.0f;
            if (usable(p, i)) {
                const Eigen::Vector3d x = positionOf(p, i);
                const double r = std::fabs(static_cast<double>(p.size[i]) * sizeMultiplier);
                const float a = opacityOf(p, i);
                if (directional) {
                    m.u = static_cast<float>((x.dot(e1) - originU) / texel);
                    m.v = static_cast<float>((x.dot(e2) - originV) / texel);
                    const float rt = static_cast<float>(r / texel);
                    m.radius = std::clamp(rt, 1.0f, kMaxFootprintTexels);
                    m.tau = kAbsorb * a * rt * rt;
                    m.face = 0;
                    key = static_cast<float>(x.dot(d));
                } else {
                    const Eigen::Vector3d rel = x - light.position;
                    const double dist = rel.norm();
                    if (dist > 1e-9) {
                        Eigen::Index k = 0;
                        rel.cwiseAbs().maxCoeff(&k);
                        const double major = std::fabs(rel[k]);
                        const int ua = static_cast<int>((k + 1) % 3), va = static_cast<int>((k + 2) % 3);
                        m.u = static_cast<float>((rel[ua] / major + 1.0) * 0.5 * faceSize);
                        m.v = static_cast<float>((rel[va] / major + 1.0) * 0.5 * faceSize);
                        const double rt = r * faceSize / (2.0 * major);
                        m.radius = std::clamp(static_cast<float>(rt), 1.0f, kMaxFootprintTexels);
                        m.tau = kAbsorb * a * static_cast<float>(rt * rt * (dist / major));
                        m.face = static_cast<std::int32_t>(2 * k + (rel[k] < 0.0 ? 1 : 0));
                        key = static_cast<float>(dist);
                    }
                }
                if (!std::isfinite(m.u) || !std::isfinite(m.v) || !std::isfinite(m.tau) || !std::isfinite(key))
                    m.face = -1;
            }
            m_keys[i] = {m.face < 0 ? 0.0f : key, p.idAt(i), static_cast<std::uint32_t>(i)};
        }
    });
    if (stop.requested())
        return false;
    sortDepthKeys(m_keys, threads);
    if (stop.requested())
        return false;

    // The points in light order first (independent reads the CPU overlaps), then the visit
    // streams through them; the transmittances go back to their particles afterwards.
    m_sorted.resize(n);
    m_sortedTransmittance.resize(n);
    runSlices(threads, [&](int t) {
        for (std::size_t k = n * t / threads, end = n * (t + 1) / threads; k < end; ++k)
            m_sorted[k] = m_points[m_keys[k].index];
    });
    const std::size_t faceTexels = static_cast<std::size_t>(faceSize) * faceSize;
    m_map.assign(faceTexels * faces, 0.0f);
    // The visit, in chunks with a stop point between them (the inner loop is the one it was).
    for (std::size_t chunk = 0; chunk < n; chunk += RenderStop::kParticlesPerPoint) {
        if (stop.requested())
            return false;
        for (std::size_t k = chunk, end = std::min(n, chunk + RenderStop::kParticlesPerPoint); k < end; ++k) {
            const MapPoint& m = m_sorted[k];
            if (m.face < 0) {
                m_sortedTransmittance[k] = 1.0f;
                continue;
            }
            float* face = m_map.data() + faceTexels * static_cast<std::size_t>(m.face);
            m_sortedTransmittance[k] = std::exp(-sample(face, faceSize, m.u, m.v));
            deposit(face, faceSize, m.u, m.v, m.radius, m.tau);
        }
    }
    runSlices(threads, [&](int t) {
        for (std::size_t k = n * t / threads, end = n * (t + 1) / threads; k < end; ++k)
            transmittance[m_keys[k].index] = m_sortedTransmittance[k];
    });
    return true;
}

} // namespace ks::render
