#pragma once

#include "sim/component_block.h"
#include "sim/page_aligned_allocator.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ks::sim {

/// Every particle of a world as structure-of-arrays, one array per attribute component, all of
/// length size(). Index i is the same particle in every array; particles are only ever appended, so
/// an index stays valid for the life of the world and id[i] is its stable identity.
///
/// Layout: the integrator streams only the hot arrays (position, velocity) every step; colour,
/// size, age, id and group are cold (read by the renderer and exporters, touched by attribute
/// keyframes). Splitting them keeps the step loop's memory traffic to the bytes it needs
/// (the same idea as Box2D's body/body-sim/body-state split). The components of a vector attribute
/// share one allocation at a fixed distance (component_block.h), so each attribute is also one
/// N x 3 (N x 4) strided array that NumPy views without a copy.
class ParticleBuffer
{
public:
    // Hot: integrated every step. The blocks are page aligned once large (page_aligned_allocator.h).
    ComponentBlock<3> position; ///< x, y, z
    ComponentBlock<3> velocity; ///< vx, vy, vz

    // Cold. `sizes` is the particle's size (the word `size` is taken by the count).
    ComponentBlock<4> colour; ///< r, g, b, a
    StreamVector<float> sizes;
    StreamVector<float> age; ///< seconds since emission
    std::vector<std::uint32_t> id;    ///< stable particle id, unique in the world
    std::vector<std::uint32_t> group; ///< id of the source that emitted the particle

    std::span<float> x() { return position[0]; }
    std::span<float> y() { return position[1]; }
    std::span<float> z() { return position[2]; }
    std::span<const float> x() const { return position[0]; }
    std::span<const float> y() const { return position[1]; }
    std::span<const float> z() const { return position[2]; }
    std::span<float> vx() { return velocity[0]; }
    std::span<float> vy() { return velocity[1]; }
    std::span<float> vz() { return velocity[2]; }
    std::span<const float> vx() const { return velocity[0]; }
    std::span<const float> vy() const { return velocity[1]; }
    std::span<const float> vz() const { return velocity[2]; }
    std::span<float> r() { return colour[0]; }
    std::span<float> g() { return colour[1]; }
    std::span<float> b() { return colour[2]; }
    std::span<float> a() { return colour[3]; }
    std::span<const float> r() const { return colour[0]; }
    std::span<const float> g() const { return colour[1]; }
    std::span<const float> b() const { return colour[2]; }
    std::span<const float> a() const { return colour[3]; }

    /// Number of particles.
    std::size_t size() const { return position.size(); }
    bool empty() const { return position.empty(); }

    /// Grows or shrinks every array to n (new entries are zero).
    void resize(std::size_t n);
    /// Reserves capacity for n particles in every array.
    void reserve(std::size_t n);
    /// Removes every particle.
    void clear();
    /// Whether every array has size() entries (a restored state's check).
    bool consistent() const;

    /// Bytes of state per particle (all arrays).
    static constexpr std::size_t kBytesPerParticle = 12 * sizeof(float) + 2 * sizeof(std::uint32_t);

    bool operator==(const ParticleBuffer&) const = default;
};

} // namespace ks::sim
