#include "sim/particle_buffer.h"

namespace ks::sim {

void ParticleBuffer::resize(std::size_t n)
{
    position.resize(n);
    velocity.resize(n);
    colour.resize(n);
    sizes.resize(n, 0.0f);
    age.resize(n, 0.0f);
    id.resize(n, 0);
    group.resize(n, 0);
}

void ParticleBuffer::reserve(std::size_t n)
{
    position.reserve(n);
    velocity.reserve(n);
    colour.reserve(n);
    sizes.reserve(n);
    age.reserve(n);
    id.reserve(n);
    group.reserve(n);
}

void ParticleBuffer::clear()
{
    resize(0);
}

bool ParticleBuffer::consistent() const
{
    const std::size_t n = size();
    return velocity.size() == n && colour.size() == n && sizes.size() == n && age.size() == n && id.size() == n
        && group.size() == n;
}

} // namespace ks::sim
