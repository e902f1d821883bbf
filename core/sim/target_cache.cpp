#include "sim/target_cache.h"

#include <array>
#include <cstring>
#include <variant>

namespace ks::sim {

namespace {

std::uint64_t mixIn(std::uint64_t h, std::uint64_t v)
{
    h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h;
}

std::uint64_t mixInBits(std::uint64_t h, double v)
{
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    return mixIn(h, bits);
}

/// Any sequence of fixed-size coordinate tuples (2D or 3D points, RGBA colours), by their bits.
template <typename P>
std::uint64_t hashPoints(std::uint64_t h, std::span<const P> points)
{
    h = mixIn(h, points.size());
    for (const P& p : points)
        for (const double v : p)
            h = mixInBits(h, v);
    return h;
}

std::uint64_t hashShape(const geometry::Shape& s)
{
    std::uint64_t h = mixIn(0, s.parts.size());
    for (const geometry::PolygonWithHoles& part : s.parts) {
        h = hashPoints<geometry::Point>(h, part.outer.points);
        for (const geometry::Ring& hole : part.holes)
            h = hashPoints<geometry::Point>(h, hole.points);
    }
    return h;
}

std::size_t bytesOf(const geometry::Shape& s)
{
    std::size_t n = 0;
    for (const geometry::PolygonWithHoles& part : s.parts) {
        n += part.outer.points.size();
        for (const geometry::Ring& hole : part.holes)
            n += hole.points.size();
    }
    return n * sizeof(geometry::Point);
}

std::uint64_t hashMesh(const geometry::Mesh& m)
{
    std::uint64_t h = hashPoints<geometry::Point3>(mixIn(0, m.closed), m.vertices);
    h = mixIn(h, m.triangles.size());
    for (const auto& t : m.triangles)
        h = mixIn(mixIn(mixIn(h, t[0]), t[1]), t[2]);
    return hashPoints<std::array<double, 4>>(h, m.colors);
}

std::size_t bytesOf(const geometry::Mesh& m)
{
    return m.vertices.size() * sizeof(geometry::Point3) + m.triangles.size() * sizeof(m.triangles[0]) +
           m.colors.size() * sizeof(m.colors[0]);
}

} // namespace

struct TargetCache::Entry
{
    struct SamplerKey
    {
        geometry::Shape shape;
        bool operator==(const SamplerKey&) const = default;
    };
    struct SampleKey
    {
        geometry::Shape shape;
        std::size_t count;
        geometry::SamplingMethod method;
        std::uint64_t seed;
        bool operator==(const SampleKey&) const = default;
    };
    struct AssignKey
    {
        std::vector<geometry::Point> sources, targets;
        geometry::AssignmentMethod method;
        std::uint64_t seed;
        bool operator==(const AssignKey&) const = default;
    };

    struct MeshSampleKey
    {
        geometry::Mesh mesh;
        geometry::MeshFill fill;
        std::size_t count;
        std::uint64_t seed;
        bool operator==(const MeshSampleKey&) const = default;
    };
    struct Assign3dKey
    {
        std::vector<geometry::Point3> sources, targets;
        geometry::AssignmentMethod method;
        std::uint64_t seed;
        bool operator==(const Assign3dKey&) const = default;
    };

    struct MorphKey
    {
        geometry::Shape source, target;
        geometry::MorphDef def;
        bool operator==(const MorphKey&) const = default;
    };

    std::uint64_t hash = 0;
    std::variant<SamplerKey, SampleKey, AssignKey, MeshSampleKey, Assign3dKey, MorphKey> key;
    std::shared_ptr<const geometry::ShapeSampler> sampler;
    std::shared_ptr<const geometry::Morph> morph;
    std::vector<geometry::Point> points;
    geometry::MeshSamples meshSamples;
    std::vector<std::uint32_t> permutation;
    std::size_t bytes = 0;
};

TargetCache::TargetCache(std::size_t budgetBytes) : m_budget(budgetBytes) {}

void TargetCache::insert(std::shared_ptr<Entry> entry)
{
    m_stats.bytes += entry->bytes;
    ++m_stats.entries;
    m_entries.push_front(std::move(entry));
    while (m_stats.bytes > m_budget && m_entries.size() > 1) {
        m_stats.bytes -= m_entries.back()->bytes;
        --m_stats.entries;
        m_entries.pop_back();
    }
}

template <typename Key>
std::shared_ptr<const TargetCache::Entry> TargetCache::find(std::uint64_t hash, const Key& key, std::size_t Stats::*hits)
{
    const std::lock_guard lock(m_mutex);
    for (auto it = m_entries.begin(); it != m_entries.end(); ++it) {
        const Key* k = std::get_if<Key>(&(*it)->key);
        if ((*it)->hash == hash && k && *k == key) {
            m_entries.splice(m_entries.begin(), m_entries, it); // now the most recently used
            ++(m_stats.*hits);
            return m_entries.front();
        }
    }
    return nullptr;
}

void TargetCache::add(std::shared_ptr<Entry> entry, std::size_t Stats::*misses)
{
    const std::lock_guard lock(m_mutex);
    ++(m_stats.*misses);
    // Another thread may have computed the same key meanwhile (the editor and an export): one copy.
    for (const std::shared_ptr<Entry>& held : m_entries)
        if (held->hash == entry->hash && held->key == entry->key)
            return;
    insert(std::move(entry));
}

std::shared_ptr<const geometry::ShapeSampler> TargetCache::sampler(const geometry::Shape& shape)
{
    const std::uint64_t hash = mixIn(hashShape(shape), 1);
    Entry::SamplerKey key{shape};
    if (const auto hit = find(hash, key, &Stats::samplerHits))
        return hit->sampler;
    // Built outside the lock: a triangulation may take a while.
    auto entry = std::make_shared<Entry>();
    entry->hash = hash;
    entry->sampler = std::make_shared<const geometry::ShapeSampler>(shape);
    // The key's shape, the sampler's normalised copy and its triangles.
    entry->bytes = 2 * bytesOf(shape) + entry->sampler->triangles().size() * 3 * sizeof(geometry::Point);
    entry->key = std::move(key);
    auto sampler = entry->sampler;
    add(std::move(entry), &Stats::samplerMisses);
    return sampler;
}

std::vector<geometry::Point> TargetCache::sample(const geometry::Shape& shape, std::size_t count,
                                                 geometry::SamplingMethod method, std::uint64_t seed)
{
    const std::uint64_t hash =
        mixIn(mixIn(mixIn(mixIn(hashShape(shape), 2), count), static_cast<std::uint64_t>(method)), seed);
    Entry::SampleKey key{shape, count, method, seed};
    if (const auto hit = find(hash, key, &Stats::sampleHits))
        return hit->points;
    auto entry = std::make_shared<Entry>();
    entry->hash = hash;
    entry->points = sampler(shape)->sample(count, method, seed);
    entry->bytes = bytesOf(shape) + entry->points.size() * sizeof(geometry::Point);
    entry->key = std::move(key);
    std::vector<geometry::Point> points = entry->points;
    add(std::move(entry), &Stats::sampleMisses);
    return points;
}

std::vector<std::uint32_t> TargetCache::assign(std::span<const geometry::Point> sources,
                                               std::span<const geometry::Point> targets,
                                               geometry::AssignmentMethod method, std::uint64_t seed)
{
    const std::uint64_t hash =
        mixIn(mixIn(hashPoints(hashPoints(3, sources), targets), static_cast<std::uint64_t>(method)), seed);
    Entry::AssignKey key{{sources.begin(), sources.end()}, {targets.begin(), targets.end()}, method, seed};
    if (const auto hit = find(hash, key, &Stats::assignHits))
        return hit->permutation;
    auto entry = std::make_shared<Entry>();
    entry->hash = hash;
    entry->permutation = geometry::assign(sources, targets, method, seed);
    entry->bytes = (sources.size() + targets.size()) * sizeof(geometry::Point) +
                   entry->permutation.size() * sizeof(std::uint32_t);
    entry->key = std::move(key);
    std::vector<std::uint32_t> permutation = entry->permutation;
    add(std::move(entry), &Stats::assignMisses);
    return permutation;
}

geometry::MeshSamples TargetCache::meshSample(const geometry::Mesh& mesh, geometry::MeshFill fill,
                                              std::size_t count, std::uint64_t seed)
{
    const std::uint64_t hash =
        mixIn(mixIn(mixIn(mixIn(hashMesh(mesh), 4), static_cast<std::uint64_t>(fill)), count), seed);
    Entry::MeshSampleKey key{mesh, fill, count, seed};
    if (const auto hit = find(hash, key, &Stats::meshSampleHits))
        return hit->meshSamples;
    // Sampled outside the lock: a blue-noise fill of a big mesh takes seconds.
    auto entry = std::make_shared<Entry>();
    entry->hash = hash;
    entry->meshSamples = geometry::MeshSampler(mesh, fill).sample(count, seed);
    entry->bytes = bytesOf(mesh) + entry->meshSamples.points.size() * sizeof(geometry::Point3) +
                   entry->meshSamples.colors.size() * sizeof(entry->meshSamples.colors[0]);
    entry->key = std::move(key);
    geometry::MeshSamples samples = entry->meshSamples;
    add(std::move(entry), &Stats::meshSampleMisses);
    return samples;
}

std::vector<std::uint32_t> TargetCache::assign3d(std::span<const geometry::Point3> sources,
                                                 std::span<const geometry::Point3> targets,
                                                 geometry::AssignmentMethod method, std::uint64_t seed)
{
    const std::uint64_t hash =
        mixIn(mixIn(hashPoints(hashPoints(5, sources), targets), static_cast<std::uint64_t>(method)), seed);
    Entry::Assign3dKey key{{sources.begin(), sources.end()}, {targets.begin(), targets.end()}, method, seed};
    if (const auto hit = find(hash, key, &Stats::assign3dHits))
        return hit->permutation;
    auto entry = std::make_shared<Entry>();
    entry->hash = hash;
    entry->permutation = geometry::assign3d(sources, targets, method, seed);
    entry->bytes = (sources.size() + targets.size()) * sizeof(geometry::Point3) +
                   entry->permutation.size() * sizeof(std::uint32_t);
    entry->key = std::move(key);
    std::vector<std::uint32_t> permutation = entry->permutation;
    add(std::move(entry), &Stats::assign3dMisses);
    return permutation;
}

std::shared_ptr<const geometry::Morph> TargetCache::morph(const geometry::Shape& source,
                                                          const geometry::Shape& target,
                                                          const geometry::MorphDef& def)
{
    std::uint64_t hash = mixIn(mixIn(hashShape(source), 6), hashShape(target));
    hash = mixIn(mixInBits(mixInBits(mixIn(hash, static_cast<std::uint64_t>(def.samples)), def.stretchWeight),
                           def.bendWeight),
                 7);
    Entry::MorphKey key{source, target, def};
    if (const auto hit = find(hash, key, &Stats::morphHits))
        return hit->morph;
    // Built outside the lock: the correspondence takes seconds at high `samples`.
    auto entry = std::make_shared<Entry>();
    entry->hash = hash;
    entry->morph = std::make_shared<const geometry::Morph>(source, target, def);
    // The key's shapes and an estimate of the morph from its corresponded vertices V: the source
    // and target vertices, about V triangles of the target's triangulation and its grid's indices.
    const std::size_t vertices = bytesOf(entry->morph->at(1.0)) / sizeof(geometry::Point);
    entry->bytes =
        bytesOf(source) + bytesOf(target) +
        vertices * (2 * sizeof(geometry::Point) + 3 * sizeof(std::uint32_t) + 2 * sizeof(std::uint32_t));
    entry->key = std::move(key);
    auto built = entry->morph;
    add(std::move(entry), &Stats::morphMisses);
    return built;
}

TargetCache::Stats TargetCache::stats() const
{
    const std::lock_guard lock(m_mutex);
    return m_stats;
}

} // namespace ks::sim
