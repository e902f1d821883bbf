#include "render/ply_reader.h"

#include "render/ply_writer.h"

#include <QFile>
#include <bit>
#include <cstring>

namespace ks::render {

namespace {

template <typename T> T getLittle(const char*& in)
{
    static_assert(sizeof(T) == 4);
    std::uint32_t bits;
    std::memcpy(&bits, in, 4);
    if constexpr (std::endian::native == std::endian::big)
        bits = (bits >> 24) | ((bits >> 8) & 0xff00u) | ((bits << 8) & 0xff0000u) | (bits << 24);
    in += 4;
    T value;
    std::memcpy(&value, &bits, 4);
    return value;
}

} // namespace

ParticleView CachedParticles::view() const
{
    ParticleView v;
    v.count = count();
    if (v.count == 0)
        return v;
    v.x = x.data();
    v.y = y.data();
    v.z = z.data();
    v.r = r.data();
    v.g = g.data();
    v.b = b.data();
    v.a = a.data();
    v.size = size.data();
    v.id = id.data();
    v.vx = vx.data();
    v.vy = vy.data();
    v.vz = vz.data();
    return v;
}

std::optional<CachedParticles> PlyReader::decode(const QByteArray& bytes, QString* error)
{
    auto fail = [error](const QString& message) -> std::optional<CachedParticles> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    const QByteArray endHeader("end_header\n");
    const qsizetype headerEnd = bytes.indexOf(endHeader);
    if (!bytes.startsWith("ply\n") || headerEnd < 0)
        return fail(QStringLiteral("not a PLY file (no 'ply' ... 'end_header' header)"));
    const QByteArray header = bytes.left(headerEnd + endHeader.size());
    const QByteArray elementKey("\nelement vertex ");
    const qsizetype element = header.indexOf(elementKey);
    if (element < 0)
        return fail(QStringLiteral("PLY header has no 'element vertex' line"));
    const qsizetype countStart = element + elementKey.size();
    const QByteArray countText = header.mid(countStart, header.indexOf('\n', countStart) - countStart);
    bool ok = false;
    const qulonglong count = countText.toULongLong(&ok);
    if (!ok || count > kMaxVertices)
        return fail(QStringLiteral("PLY 'element vertex %1': not a vertex count up to %2")
                        .arg(QString::fromLatin1(countText))
                        .arg(kMaxVertices));
    if (header != PlyWriter::header(count))
        return fail(QStringLiteral("not a Keyswarm particle cache (the PLY properties differ from what "
                                   "'keyswarm render --ply' writes)"));
    const qsizetype expected = static_cast<qsizetype>(count) * PlyWriter::kVertexBytes;
    const qsizetype body = bytes.size() - header.size();
    if (body != expected)
        return fail(QStringLiteral("%1: %2 bytes of vertex data for %3 particles (expected %4)")
                        .arg(body < expected ? QStringLiteral("truncated") : QStringLiteral("trailing bytes"))
                        .arg(body)
                        .arg(count)
                        .arg(expected));

    CachedParticles p;
    for (std::vector<float>* column :
         {&p.x, &p.y, &p.z, &p.r, &p.g, &p.b, &p.a, &p.size, &p.vx, &p.vy, &p.vz})
        column->resize(count);
    p.id.resize(count);
    const char* in = bytes.constData() + header.size();
    for (std::size_t i = 0; i < count; ++i) {
        p.x[i] = getLittle<float>(in);
        p.y[i] = getLittle<float>(in);
        p.z[i] = getLittle<float>(in);
        p.id[i] = static_cast<std::uint32_t>(getLittle<std::int32_t>(in));
        in += 4; // the sRGB bytes: the linear floats below are exact
        p.vx[i] = getLittle<float>(in);
        p.vy[i] = getLittle<float>(in);
        p.vz[i] = getLittle<float>(in);
        p.size[i] = getLittle<float>(in);
        p.a[i] = getLittle<float>(in);
        p.r[i] = getLittle<float>(in);
        p.g[i] = getLittle<float>(in);
        p.b[i] = getLittle<float>(in);
    }
    return p;
}

std::optional<CachedParticles> PlyReader::read(const QString& path, QString* error)
{
    QFile file(path);
    if (!file.exists()) {
        if (error)
            *error = QStringLiteral("%1: no such file").arg(path);
        return std::nullopt;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QStringLiteral("%1: cannot read: %2").arg(path, file.errorString());
        return std::nullopt;
    }
    QString problem;
    std::optional<CachedParticles> particles = decode(file.readAll(), &problem);
    if (!particles && error)
        *error = path + QStringLiteral(": ") + problem;
    return particles;
}

} // namespace ks::render
