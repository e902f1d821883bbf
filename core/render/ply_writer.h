#pragma once

#include "render/particle_view.h"

#include <QByteArray>
#include <QString>

namespace ks::render {

/// PLY particle caches that Blender, Houdini and MeshLab read: binary_little_endian 1.0, one
/// `vertex` element per particle with x y z (float), id (int), red green blue alpha (uchar; colour
/// sRGB-encoded, alpha linear), vx vy vz (float), then the exact render inputs as floats: size
/// (radius, scene units), opacity (linear alpha) and linear_red linear_green linear_blue. The
/// extra properties are plain PLY (importers skip properties they do not know) and make the cache
/// lossless, so `keyswarm render --from-cache` draws the very same frames; 52 bytes per vertex.
class PlyWriter
{
public:
    /// Bytes per vertex record.
    static constexpr int kVertexBytes = 52;

    /// The exact header text for `count` vertices, ending with "end_header\n".
    static QByteArray header(std::size_t count);
    /// Header plus binary body. Missing optional arrays (z, id, velocity) are written as 0 / index.
    static QByteArray encode(const ParticleView& particles);
    /// Writes atomically; false with a message naming the file on failure.
    static bool write(const ParticleView& particles, const QString& path, QString* error = nullptr);
};

} // namespace ks::render
