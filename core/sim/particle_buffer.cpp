#include "sim/particle_buffer.h"

namespace ks::sim {

void ParticleBuffer::resize(std::size_t n)
{
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &r, &g, &b, &a, &sizes, &age})
        v->resize(n, 0.0f);
    id.resize(n, 0);
    group.resize(n, 0);
}

void ParticleBuffer::reserve(std::size_t n)
{
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &r, &g, &b, &a, &sizes, &age})
        v->reserve(n);
    id.reserve(n);
    group.reserve(n);
}

void ParticleBuffer::clear()
{
    resize(0);
}

} // namespace ks::sim
