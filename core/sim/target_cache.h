#pragma once

#include "geometry/assignment.h"
#include "geometry/mesh_sampling.h"
#include "geometry/morph.h"
#include "geometry/sampling.h"
#include "geometry/shape.h"

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace ks::sim {

/// Sampled targets, assignments and morphs kept across simulations of edited scenes (the editor
/// builds a new World for every edit): a keyframe's destinations are a pure function of its shape
/// (or, for a mesh target and an extruded shape, of the mesh's vertices, triangles and colours and
/// the fill), count, sampling method and seed; its assignment of the particles' positions at
/// activation and those destinations, method and seed; a morph of its source and target shapes and
/// MorphDef. So an edit that touches none of these (a colour, a later keyframe, the shot's end)
/// finds them here instead of triangulating, sampling, assigning and corresponding again, and so
/// does a World restored from a checkpoint that prepares its morph again. Entries are found by their
/// whole key (compared exactly, not by a hash alone), so a hit returns exactly what computing would:
/// frames are bit-identical with or without a cache. Bounded: the least recently used entries go
/// once the held bytes (keys included; a morph's internals estimated from its vertex count) pass
/// the budget. Thread-safe; two threads missing the same key at once both compute it, one copy is kept.
class TargetCache
{
public:
    explicit TargetCache(std::size_t budgetBytes = std::size_t{512} << 20);

    /// The shape's sampler (normalised and triangulated once); throws ShapeError like its constructor.
    std::shared_ptr<const geometry::ShapeSampler> sampler(const geometry::Shape& shape);
    /// ShapeSampler::sample(count, method, seed) of the shape.
    std::vector<geometry::Point> sample(const geometry::Shape& shape, std::size_t count,
                                        geometry::SamplingMethod method, std::uint64_t seed);
    /// geometry::assign(sources, targets, method, seed).
    std::vector<std::uint32_t> assign(std::span<const geometry::Point> sources, std::span<const geometry::Point> targets,
                                      geometry::AssignmentMethod method, std::uint64_t seed);
    /// MeshSampler(mesh, fill).sample(count, seed); throws ShapeError like them.
    geometry::MeshSamples meshSample(const geometry::Mesh& mesh, geometry::MeshFill fill, std::size_t count,
                                     std::uint64_t seed);
    /// geometry::assign3d(sources, targets, method, seed).
    std::vector<std::uint32_t> assign3d(std::span<const geometry::Point3> sources,
                                        std::span<const geometry::Point3> targets,
                                        geometry::AssignmentMethod method, std::uint64_t seed);
    /// geometry::Morph(source, target, def), built once; throws ShapeError like its constructor.
    std::shared_ptr<const geometry::Morph> morph(const geometry::Shape& source, const geometry::Shape& target,
                                                 const geometry::MorphDef& def);

    struct Stats
    {
        std::size_t samplerHits = 0, samplerMisses = 0;
        std::size_t sampleHits = 0, sampleMisses = 0;
        std::size_t assignHits = 0, assignMisses = 0;
        std::size_t meshSampleHits = 0, meshSampleMisses = 0;
        std::size_t assign3dHits = 0, assign3dMisses = 0;
        std::size_t morphHits = 0, morphMisses = 0;
        std::size_t bytes = 0;   ///< held now
        std::size_t entries = 0; ///< held now
    };
    Stats stats() const;

private:
    struct Entry;
    template <typename Key>
    std::shared_ptr<const Entry> find(std::uint64_t hash, const Key& key, std::size_t Stats::*hits);
    void add(std::shared_ptr<Entry> entry, std::size_t Stats::*misses);
    void insert(std::shared_ptr<Entry> entry); // with m_mutex held

    mutable std::mutex m_mutex;
    std::size_t m_budget;
    std::list<std::shared_ptr<Entry>> m_entries; // most recently used first
    Stats m_stats;
};

} // namespace ks::sim
