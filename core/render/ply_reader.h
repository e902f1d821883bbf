#pragma once

#include "render/particle_view.h"

#include <QByteArray>
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

namespace ks::render {

/// One frame's particles read back from a PLY cache; owns the arrays its view() points into.
struct CachedParticles
{
    std::vector<float> x, y, z, r, g, b, a, size, vx, vy, vz;
    std::vector<std::uint32_t> id;

    std::size_t count() const { return x.size(); }
    /// A view of every particle; valid while this object lives and is not modified.
    ParticleView view() const;
};

/// Reads the particle caches PlyWriter writes, for `keyswarm render --from-cache`. Only that exact
/// layout is accepted (same header line for line), so a frame drawn from the cache gets the very
/// floats the renderer got when the cache was written.
class PlyReader
{
public:
    /// Largest vertex count accepted: twice what a document may hold (doc::kMaxParticles).
    static constexpr std::uint64_t kMaxVertices = 20'000'000;

    /// Parses a whole file's bytes; nothing, with a message (no file name), when they are not a
    /// complete Keyswarm cache.
    static std::optional<CachedParticles> decode(const QByteArray& bytes, QString* error = nullptr);
    /// Reads and parses `path`; the message names the file.
    static std::optional<CachedParticles> read(const QString& path, QString* error = nullptr);
};

} // namespace ks::render
