#include "render/vdb_writer.h"

#include "render/atomic_file.h"

// OpenVDB stays inside this file: its headers are heavy, and the public header speaks plain data.
#include <openvdb/io/Archive.h>
#include <openvdb/openvdb.h>

#include <QCryptographicHash>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace ks::render {

namespace {

/// Index coordinates stay well inside int32 (OpenVDB's Coord), with room for a kernel's box.
constexpr double kMaxIndex = 1 << 30;

/// OpenVDB's archive writer, aimed at a memory stream. The archive is written the way io::File
/// writes it (seekable: with grid offsets, which readers such as Blender's use), but into a buffer,
/// so the file can be finished (its UUID made deterministic) and then written atomically.
class MemoryArchive final : public openvdb::io::Archive
{
public:
    void writeTo(std::ostream& os, const openvdb::GridCPtrVec& grids) const
    {
        Archive::write(os, grids, /*seekable=*/true);
    }
};

/// The header OpenVDB writes: magic (8 bytes), file version, library major and minor (4 each),
/// the grid-offsets flag (1), then the archive's UUID as 36 characters, drawn at random per write.
constexpr std::size_t kUuidOffset = 8 + 4 + 4 + 4 + 1;
constexpr std::size_t kUuidLength = 36;

bool isUuidText(const std::string& bytes, std::size_t at)
{
    if (bytes.size() < at + kUuidLength)
        return false;
    for (std::size_t i = 0; i < kUuidLength; ++i) {
        const char c = bytes[at + i];
        const bool dash = i == 8 || i == 13 || i == 18 || i == 23;
        if (dash ? c != '-' : !std::isxdigit(static_cast<unsigned char>(c)))
            return false;
    }
    return true;
}

/// Replaces the random UUID by one made from a SHA-256 of the rest of the file (version and
/// variant bits set as for a name-based UUID): the same grids give the same bytes, different grids
/// a different UUID, as readers that cache by UUID expect.
bool makeUuidDeterministic(std::string& bytes)
{
    if (!isUuidText(bytes, kUuidOffset))
        return false;
    const std::size_t rest = kUuidOffset + kUuidLength;
    QByteArray digest = QCryptographicHash::hash(
        QByteArrayView(bytes.data() + rest, static_cast<qsizetype>(bytes.size() - rest)),
        QCryptographicHash::Sha256);
    digest[6] = static_cast<char>((digest[6] & 0x0f) | 0x50);
    digest[8] = static_cast<char>((digest[8] & 0x3f) | 0x80);
    const QByteArray hex = digest.left(16).toHex();
    const std::string uuid = hex.mid(0, 8).toStdString() + '-' + hex.mid(8, 4).toStdString() + '-' +
                             hex.mid(12, 4).toStdString() + '-' + hex.mid(16, 4).toStdString() + '-' +
                             hex.mid(20, 12).toStdString();
    bytes.replace(kUuidOffset, kUuidLength, uuid);
    return true;
}

float clampUnit(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

/// One particle as the splat sees it: kernel centre and radius, mass, colour, and its box of voxel
/// indices (inclusive).
struct Splat
{
    double x, y, z;
    double kernelRadius;
    double mass;
    float r, g, b;
    openvdb::Coord lo, hi;

    std::uint64_t voxels() const
    {
        return static_cast<std::uint64_t>(hi.x() - lo.x() + 1) * static_cast<std::uint64_t>(hi.y() - lo.y() + 1) *
               static_cast<std::uint64_t>(hi.z() - lo.z() + 1);
    }
};

void initializeOpenVdb()
{
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
}

QString significant(double v)
{
    return QString::number(v, 'g', 3);
}

/// The splats of the particles and their total voxel visits; empty with a message (not prefixed)
/// when a particle lies beyond the index range or the visits exceed kMaxVolumeVoxelVisits.
QString prepareSplats(const ParticleView& p, const RenderSettings& look, const Camera& camera, double voxelSize,
                      std::vector<Splat>& splats, double& visits)
{
    const double vs = voxelSize;
    const double minRadius = static_cast<double>(look.minRadiusPx) / camera.pixelsPerUnit();
    const double minKernel = kMinKernelVoxels * vs;
    splats.clear();
    splats.reserve(p.count);
    visits = 0.0; // a double: a runaway sum must not wrap
    for (std::size_t i = 0; i < p.count; ++i) {
        const float zf = p.z ? p.z[i] : 0.0f;
        // Skipped like the renderer skips them: nothing to splat, or nothing finite to splat.
        if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(zf) || !std::isfinite(p.size[i]) ||
            !std::isfinite(p.r[i]) || !std::isfinite(p.g[i]) || !std::isfinite(p.b[i]) || !std::isfinite(p.a[i]))
            continue;
        const float alpha = clampUnit(p.a[i]);
        const double radius = std::max(static_cast<double>(std::fabs(p.size[i]) * look.sizeMultiplier), minRadius);
        if (alpha <= 0.0f || !std::isfinite(radius) || radius <= 0.0)
            continue;
        Splat s;
        s.x = p.x[i];
        s.y = p.y[i];
        s.z = zf;
        s.kernelRadius = std::max(radius, minKernel);
        s.mass = static_cast<double>(alpha) * (4.0 / 3.0) * std::numbers::pi * radius * radius * radius;
        s.r = clampUnit(p.r[i]) * look.exposure;
        s.g = clampUnit(p.g[i]) * look.exposure;
        s.b = clampUnit(p.b[i]) * look.exposure;
        const double h = s.kernelRadius / vs;
        const double cx = s.x / vs, cy = s.y / vs, cz = s.z / vs;
        if (std::fabs(cx) + h > kMaxIndex || std::fabs(cy) + h > kMaxIndex || std::fabs(cz) + h > kMaxIndex)
            return QStringLiteral("particle %1 at (%2, %3, %4) is more than 2^30 voxels of %5 from the origin")
                .arg(p.idAt(i))
                .arg(significant(s.x), significant(s.y), significant(s.z), significant(vs));
        s.lo = openvdb::Coord(static_cast<int>(std::ceil(cx - h)), static_cast<int>(std::ceil(cy - h)),
                              static_cast<int>(std::ceil(cz - h)));
        s.hi = openvdb::Coord(static_cast<int>(std::floor(cx + h)), static_cast<int>(std::floor(cy + h)),
                              static_cast<int>(std::floor(cz + h)));
        visits += static_cast<double>(s.voxels());
        splats.push_back(s);
    }
    if (visits > static_cast<double>(kMaxVolumeVoxelVisits))
        // Visits grow as 1 / voxelSize^3 for particles of many voxels: the size that would fit.
        return QStringLiteral("the particles would visit %1 voxels of size %2 (at most %3); use a voxel size of "
                              "%4 (about 1 s a frame; %5 is the smallest that fits)")
            .arg(significant(visits), significant(vs), QString::number(kMaxVolumeVoxelVisits))
            .arg(significant(vs * std::cbrt(visits / static_cast<double>(kRecommendedVolumeVoxelVisits)) * 1.05))
            .arg(significant(vs * std::cbrt(visits / static_cast<double>(kMaxVolumeVoxelVisits)) * 1.05));
    return {};
}

} // namespace

double defaultVoxelSize(const Camera& camera)
{
    return camera.visibleHeight / static_cast<double>(camera.height);
}

QString validateVoxelSize(double voxelSize, const Camera& camera, const QString& option)
{
    if (!std::isfinite(voxelSize) || voxelSize <= 0.0)
        return QStringLiteral("%1: must be a positive number of scene units, got %2").arg(option).arg(voxelSize);
    const double visibleWidth = camera.visibleHeight * camera.width / camera.height;
    const double across = std::max(camera.visibleHeight, visibleWidth) / voxelSize;
    if (across > kMaxVolumeVoxelsAcross)
        return QStringLiteral("%1: %2 makes %3 voxels across the view (at most %4: use at least %5)")
            .arg(option, significant(voxelSize), significant(across), QString::number(kMaxVolumeVoxelsAcross))
            .arg(significant(std::max(camera.visibleHeight, visibleWidth) / kMaxVolumeVoxelsAcross));
    return {};
}

QString checkVolumeWork(const ParticleView& particles, const RenderSettings& look, const Camera& camera,
                        double voxelSize)
{
    if (QString problem = validateVoxelSize(voxelSize, camera, QStringLiteral("voxel size")); !problem.isEmpty())
        return QStringLiteral("vdb: ") + problem;
    if (!particles.complete())
        return QStringLiteral("vdb: particles: x, y, size, r, g, b and a arrays are required");
    std::vector<Splat> splats;
    double visits = 0.0;
    const QString problem = prepareSplats(particles, look, camera, voxelSize, splats, visits);
    return problem.isEmpty() ? problem : QStringLiteral("vdb: ") + problem;
}

QByteArray encodeVdb(const ParticleView& p, const RenderSettings& look, const Camera& camera, double voxelSize,
                     QString* error)
{
    auto fail = [error](const QString& message) {
        if (error)
            *error = QStringLiteral("vdb: ") + message;
        return QByteArray();
    };
    if (QString problem = validateVoxelSize(voxelSize, camera, QStringLiteral("voxel size")); !problem.isEmpty())
        return fail(problem);
    if (!p.complete())
        return fail(QStringLiteral("particles: x, y, size, r, g, b and a arrays are required"));

    std::vector<Splat> splats;
    double visits = 0.0;
    if (QString problem = prepareSplats(p, look, camera, voxelSize, splats, visits); !problem.isEmpty())
        return fail(problem);
    const double vs = voxelSize;

    try {
        initializeOpenVdb();
        openvdb::FloatGrid::Ptr density = openvdb::FloatGrid::create(0.0f);
        openvdb::Vec3SGrid::Ptr colour = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
        auto densityAt = density->getAccessor();
        auto colourAt = colour->getAccessor();
        std::vector<double> weights;
        for (const Splat& s : splats) {
            // Weights first, so they can be normalised over exactly the voxels that get them.
            weights.resize(s.voxels());
            const double inv2 = 1.0 / (s.kernelRadius * s.kernelRadius);
            double sum = 0.0;
            std::size_t n = 0;
            for (int i = s.lo.x(); i <= s.hi.x(); ++i)
                for (int j = s.lo.y(); j <= s.hi.y(); ++j)
                    for (int k = s.lo.z(); k <= s.hi.z(); ++k) {
                        const double dx = i * vs - s.x, dy = j * vs - s.y, dz = k * vs - s.z;
                        const double q2 = (dx * dx + dy * dy + dz * dz) * inv2;
                        const double w = q2 < 1.0 ? (1.0 - q2) * (1.0 - q2) * (1.0 - q2) : 0.0;
                        weights[n++] = w;
                        sum += w;
                    }
            // The nearest voxel centre is at most sqrt(3)/2 voxels away, inside the kernel.
            const double scale = s.mass / (sum * vs * vs * vs);
            n = 0;
            for (int i = s.lo.x(); i <= s.hi.x(); ++i)
                for (int j = s.lo.y(); j <= s.hi.y(); ++j)
                    for (int k = s.lo.z(); k <= s.hi.z(); ++k) {
                        const float d = static_cast<float>(weights[n++] * scale);
                        if (d <= 0.0f)
                            continue; // outside the kernel: leave the voxel inactive
                        const openvdb::Coord ijk(i, j, k);
                        densityAt.modifyValue(ijk, [d](float& v) { v += d; });
                        colourAt.modifyValue(ijk, [d, &s](openvdb::Vec3s& v) {
                            v += openvdb::Vec3s(s.r * d, s.g * d, s.b * d);
                        });
                    }
        }
        // Colour sums -> density-weighted means; both grids have the same active voxels.
        for (auto it = colour->beginValueOn(); it; ++it)
            it.setValue(it.getValue() / densityAt.getValue(it.getCoord()));

        const openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(vs);
        density->setTransform(transform);
        colour->setTransform(transform->copy());
        density->setName("density");
        density->setGridClass(openvdb::GRID_FOG_VOLUME);
        colour->setName("Cd");
        colour->setVectorType(openvdb::VEC_INVARIANT);

        std::ostringstream stream(std::ios::out | std::ios::binary);
        MemoryArchive archive;
        archive.writeTo(stream, openvdb::GridCPtrVec{density, colour});
        std::string bytes = std::move(stream).str();
        if (!makeUuidDeterministic(bytes))
            return fail(QStringLiteral("OpenVDB %1 wrote a header this writer does not know (no UUID at byte %2)")
                            .arg(QString::fromLatin1(openvdb::getLibraryVersionString()))
                            .arg(kUuidOffset));
        return QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size()));
    } catch (const std::bad_alloc&) {
        return fail(QStringLiteral("out of memory for %1 voxel visits").arg(significant(visits)));
    } catch (const std::exception& e) {
        return fail(QString::fromUtf8(e.what()));
    }
}

bool writeVdb(const ParticleView& particles, const RenderSettings& look, const Camera& camera, double voxelSize,
              const QString& path, QString* error)
{
    QString problem;
    const QByteArray bytes = encodeVdb(particles, look, camera, voxelSize, &problem);
    if (bytes.isEmpty()) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, problem);
        return false;
    }
    return writeFileAtomically(path, bytes, error);
}

} // namespace ks::render
