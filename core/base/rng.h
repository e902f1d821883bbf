#pragma once

#include <cstdint>

namespace ks::sim {

/// What a random number is for. Each purpose is an independent stream, so adding a draw for one
/// feature never shifts the numbers another feature sees.
enum class RandomPurpose : std::uint32_t {
    SourcePosition = 1,
    SourceVelocity,
    SourceAttribute,
    Emission,
    Selection,
    KeyframeScale, // the paper's r_i
    Assignment,
    HoldJitter,
    ReleaseKick,
    Plausibility,
    ShapeSampling,
    ImageSampling,
    Turbulence,   // mode directions and phases of a turbulence force
    DensitySplit, // which target area a particle of a density keyframe goes to
    MeshSampling, // candidate points on or inside a mesh
};

/// SplitMix64 finaliser: a bijective 64-bit mix with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// Counter-based random bits: a pure function of (seed, id, purpose, counter). Nothing is shared
/// between particles or threads, which is what makes results identical for any thread count and
/// for re-simulation from a checkpoint (DESIGN §3).
constexpr std::uint64_t randomBits(std::uint64_t seed, std::uint64_t id, RandomPurpose purpose,
                                   std::uint64_t counter)
{
    std::uint64_t h = mix64(seed ^ 0x4b657973776172ULL);
    h = mix64(h ^ id);
    h = mix64(h ^ (static_cast<std::uint64_t>(purpose) << 32));
    return mix64(h ^ counter);
}

/// The part of randomBits that does not depend on the counter: randomAt(randomStream(s, i, p), c)
/// == randomBits(s, i, p, c), for loops that draw many counters of one stream.
constexpr std::uint64_t randomStream(std::uint64_t seed, std::uint64_t id, RandomPurpose purpose)
{
    std::uint64_t h = mix64(seed ^ 0x4b657973776172ULL);
    h = mix64(h ^ id);
    return mix64(h ^ (static_cast<std::uint64_t>(purpose) << 32));
}

/// Counter `counter` of a stream from randomStream.
constexpr std::uint64_t randomAt(std::uint64_t stream, std::uint64_t counter)
{
    return mix64(stream ^ counter);
}

static_assert(randomAt(randomStream(7, 11, RandomPurpose::Plausibility), 5)
              == randomBits(7, 11, RandomPurpose::Plausibility, 5));

/// Uniform float in [0, 1) with 24 random bits.
constexpr float uniformFloat(std::uint64_t bits)
{
    return static_cast<float>(bits >> 40) * 0x1.0p-24f;
}

/// Uniform double in [0, 1) with 53 random bits.
constexpr double uniformDouble(std::uint64_t bits)
{
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// Convenience: uniform float in [0, 1) for (seed, id, purpose, counter).
constexpr float uniform(std::uint64_t seed, std::uint64_t id, RandomPurpose purpose, std::uint64_t counter)
{
    return uniformFloat(randomBits(seed, id, purpose, counter));
}

} // namespace ks::sim
