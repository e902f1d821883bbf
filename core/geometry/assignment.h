#pragma once

#include "geometry/mesh.h"
#include "geometry/shape.h"

#include <cstdint>
#include <span>
#include <vector>

namespace ks::geometry {

enum class AssignmentMethod
{
    Random,      ///< the paper's §5: a seeded random permutation
    LeastTravel, ///< approximate minimum total distance (optimal transport): calm, crossing-free morphs
};

/// result[i] = index of the target given to source i; sources.size() == targets.size() (else
/// std::invalid_argument). A permutation, deterministic in (sources, targets, method, seed).
/// LeastTravel: lockstep median bisection of both sets along the longer axis with equal counts,
/// down to small leaves solved exactly (Hungarian), exact re-solves of overlapping windows of
/// neighbouring leaves to repair the cuts, then 2-opt swaps between spatial neighbours.
std::vector<std::uint32_t> assign(std::span<const Point> sources, std::span<const Point> targets,
                                  AssignmentMethod method, std::uint64_t seed);

/// assign() in three dimensions: the bisection cuts the longest of the three axes; the 2-opt
/// neighbour grid is over x and y.
std::vector<std::uint32_t> assign3d(std::span<const Point3> sources, std::span<const Point3> targets,
                                    AssignmentMethod method, std::uint64_t seed);

/// Sum over i of |sources[i] - targets[assignment[i]]|.
double totalTravel(std::span<const Point> sources, std::span<const Point> targets,
                   std::span<const std::uint32_t> assignment);
double totalTravel3d(std::span<const Point3> sources, std::span<const Point3> targets,
                     std::span<const std::uint32_t> assignment);

} // namespace ks::geometry
