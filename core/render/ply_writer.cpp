#include "render/ply_writer.h"

#include "render/atomic_file.h"
#include "render/srgb.h"

#include <bit>
#include <cstring>

namespace ks::render {

namespace {

// PLY binary_little_endian: byte-swap on a big-endian host so the file is the same everywhere.
template <typename T> char* putLittle(char* out, T value)
{
    static_assert(sizeof(T) == 4);
    std::uint32_t bits;
    std::memcpy(&bits, &value, 4);
    if constexpr (std::endian::native == std::endian::big)
        bits = (bits >> 24) | ((bits >> 8) & 0xff00u) | ((bits << 8) & 0xff0000u) | (bits << 24);
    std::memcpy(out, &bits, 4);
    return out + 4;
}

} // namespace

QByteArray PlyWriter::header(std::size_t count)
{
    QByteArray text;
    text += "ply\n";
    text += "format binary_little_endian 1.0\n";
    text += "comment Keyswarm particle cache; colour sRGB, alpha linear; size, opacity, linear_* exact\n";
    text += "element vertex " + QByteArray::number(static_cast<qulonglong>(count)) + "\n";
    for (const char* name : {"x", "y", "z"})
        text += QByteArray("property float ") + name + "\n";
    text += "property int id\n";
    for (const char* name : {"red", "green", "blue", "alpha"})
        text += QByteArray("property uchar ") + name + "\n";
    for (const char* name :
         {"vx", "vy", "vz", "size", "opacity", "linear_red", "linear_green", "linear_blue"})
        text += QByteArray("property float ") + name + "\n";
    text += "end_header\n";
    return text;
}

QByteArray PlyWriter::encode(const ParticleView& p)
{
    const std::size_t n = p.complete() ? p.count : 0;
    QByteArray bytes = header(n);
    const qsizetype headerSize = bytes.size();
    bytes.resize(headerSize + static_cast<qsizetype>(n) * kVertexBytes);
    char* out = bytes.data() + headerSize;
    for (std::size_t i = 0; i < n; ++i) {
        out = putLittle(out, p.x[i]);
        out = putLittle(out, p.y[i]);
        out = putLittle(out, p.z ? p.z[i] : 0.0f);
        out = putLittle(out, static_cast<std::int32_t>(p.idAt(i)));
        *out++ = static_cast<char>(linearToSrgb8(p.r[i]));
        *out++ = static_cast<char>(linearToSrgb8(p.g[i]));
        *out++ = static_cast<char>(linearToSrgb8(p.b[i]));
        *out++ = static_cast<char>(unitToByte(p.a[i]));
        out = putLittle(out, p.vx ? p.vx[i] : 0.0f);
        out = putLittle(out, p.vy ? p.vy[i] : 0.0f);
        out = putLittle(out, p.vz ? p.vz[i] : 0.0f);
        out = putLittle(out, p.size[i]);
        out = putLittle(out, p.a[i]);
        out = putLittle(out, p.r[i]);
        out = putLittle(out, p.g[i]);
        out = putLittle(out, p.b[i]);
    }
    return bytes;
}

bool PlyWriter::write(const ParticleView& particles, const QString& path, QString* error)
{
    if (!particles.complete()) {
        if (error)
            *error = QStringLiteral("cannot write '%1': particle arrays are incomplete").arg(path);
        return false;
    }
    return writeFileAtomically(path, encode(particles), error);
}

} // namespace ks::render
