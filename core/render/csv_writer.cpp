#include "render/csv_writer.h"

#include "render/atomic_file.h"

#include <charconv>

namespace ks::render {

namespace {

char* putFloat(char* out, char* end, float value)
{
    return std::to_chars(out, end, value).ptr;
}

} // namespace

QByteArray CsvWriter::headerRow()
{
    return QByteArrayLiteral("id,x,y,z,vx,vy,vz,r,g,b,a,size\n");
}

QByteArray CsvWriter::encode(const ParticleView& p)
{
    QByteArray bytes = headerRow();
    if (!p.complete())
        return bytes;
    // A float needs at most 15 characters ("-1.1754944e-38"); 12 fields per line.
    constexpr int kLineMax = 12 * 16 + 2;
    char line[kLineMax];
    bytes.reserve(bytes.size() + static_cast<qsizetype>(p.count) * 96);
    for (std::size_t i = 0; i < p.count; ++i) {
        char* out = line;
        char* const end = line + kLineMax;
        out = std::to_chars(out, end, p.idAt(i)).ptr;
        const float fields[] = {p.x[i],
                                p.y[i],
                                p.z ? p.z[i] : 0.0f,
                                p.vx ? p.vx[i] : 0.0f,
                                p.vy ? p.vy[i] : 0.0f,
                                p.vz ? p.vz[i] : 0.0f,
                                p.r[i],
                                p.g[i],
                                p.b[i],
                                p.a[i],
                                p.size[i]};
        for (float v : fields) {
            *out++ = ',';
            out = putFloat(out, end, v);
        }
        *out++ = '\n';
        bytes.append(line, out - line);
    }
    return bytes;
}

bool CsvWriter::write(const ParticleView& particles, const QString& path, QString* error)
{
    if (!particles.complete()) {
        if (error)
            *error = QStringLiteral("cannot write '%1': particle arrays are incomplete").arg(path);
        return false;
    }
    return writeFileAtomically(path, encode(particles), error);
}

} // namespace ks::render
