#pragma once

// Private to keyswarm_geometry: the dense assignment solver behind assignment.cpp.

#include <cstddef>
#include <vector>

namespace ks::geometry {

/// Scratch arrays of minimumCostAssignment(), kept by callers that solve many small problems.
struct HungarianWorkspace
{
    std::vector<double> u, v, minv;
    std::vector<std::size_t> p, way;
    std::vector<char> used;
};

/// Exact minimum-cost assignment of `rows` rows to distinct columns out of `cols` (rows <= cols):
/// the Hungarian algorithm with Jonker-Volgenant style potentials, O(rows^2 cols). `cost` is
/// row-major rows x cols and finite; rowToCol[i] receives the column of row i.
void minimumCostAssignment(std::size_t rows, std::size_t cols, const std::vector<double>& cost,
                           std::vector<std::size_t>& rowToCol, HungarianWorkspace& ws);

} // namespace ks::geometry
