#pragma once

#include "sim/page_aligned_allocator.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ks::sim {

/// Every particle of a world as structure-of-arrays, one std::vector per attribute, all of length
/// size(). Index i is the same particle in every array; particles are only ever appended, so an
/// index stays valid for the life of the world and id[i] is its stable identity.
///
/// Layout: the integrator streams only the hot arrays (position, velocity) every step; colour,
/// size, age, id and group are cold (read by the renderer and exporters, touched by attribute
/// keyframes). Splitting them keeps the step loop's memory traffic to the bytes it needs
/// (the same idea as Box2D's body/body-sim/body-state split).
class ParticleBuffer
{
public:
    // Hot: integrated every step. The float arrays are page aligned (page_aligned_allocator.h).
    StreamVector<float> x, y, z;
    StreamVector<float> vx, vy, vz;

    // Cold. `sizes` is the particle's size (the word `size` is taken by the count).
    StreamVector<float> r, g, b, a;
    StreamVector<float> sizes;
    StreamVector<float> age; ///< seconds since emission
    std::vector<std::uint32_t> id;    ///< stable particle id, unique in the world
    std::vector<std::uint32_t> group; ///< id of the source that emitted the particle

    /// Number of particles.
    std::size_t size() const { return x.size(); }
    bool empty() const { return x.empty(); }

    /// Grows or shrinks every array to n (new entries are zero).
    void resize(std::size_t n);
    /// Reserves capacity for n particles in every array.
    void reserve(std::size_t n);
    /// Removes every particle.
    void clear();

    /// Bytes of state per particle (all arrays).
    static constexpr std::size_t kBytesPerParticle = 12 * sizeof(float) + 2 * sizeof(std::uint32_t);

    bool operator==(const ParticleBuffer&) const = default;
};

} // namespace ks::sim
