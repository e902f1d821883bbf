#pragma once

// Owning particle arrays for tests and keyswarm_bench that hand the renderer and exporters a
// render::ParticleView (one place instead of a copy per test file).

#include "render/particle_view.h"

#include <cstdint>
#include <vector>

namespace ks::testing {

/// Structure-of-arrays particles. The required arrays (x, y, r, g, b, a, size) hold one entry per
/// particle; an optional one (z, id, vx, vy, vz) left empty is handed out as null.
struct ParticleArrays
{
    std::vector<float> x, y, z, r, g, b, a, size, vx, vy, vz;
    std::vector<std::uint32_t> id;

    std::size_t count() const { return x.size(); }

    /// Appends one particle at (px, py, pz); `pid` 0 numbers it by its index.
    void add(float px, float py, float radius, float red, float green, float blue, float alpha,
             float pz = 0.0f, std::uint32_t pid = 0)
    {
        x.push_back(px);
        y.push_back(py);
        z.push_back(pz);
        r.push_back(red);
        g.push_back(green);
        b.push_back(blue);
        a.push_back(alpha);
        size.push_back(radius);
        id.push_back(pid ? pid : static_cast<std::uint32_t>(id.size()));
    }

    /// Sizes every required array (and z) to n, zero-filled.
    void resize(std::size_t n)
    {
        for (std::vector<float>* v : {&x, &y, &z, &r, &g, &b, &a, &size})
            v->resize(n);
    }

    /// A view of the arrays; valid while they are not resized.
    render::ParticleView view() const
    {
        auto optional = [this](const std::vector<float>& v) {
            return v.size() == count() ? v.data() : nullptr;
        };
        render::ParticleView v;
        v.x = x.data();
        v.y = y.data();
        v.z = optional(z);
        v.r = r.data();
        v.g = g.data();
        v.b = b.data();
        v.a = a.data();
        v.size = size.data();
        v.id = id.size() == count() ? id.data() : nullptr;
        v.vx = optional(vx);
        v.vy = optional(vy);
        v.vz = optional(vz);
        v.count = count();
        return v;
    }
};

} // namespace ks::testing
