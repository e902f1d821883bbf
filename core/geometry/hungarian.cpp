#include "geometry/hungarian.h"

#include <limits>

namespace ks::geometry {

void minimumCostAssignment(std::size_t rows, std::size_t cols, const std::vector<double>& cost,
                           std::vector<std::size_t>& rowToCol, HungarianWorkspace& ws)
{
    // 1-based potentials u (rows) and v (columns); p[j] is the row matched to column j, 0 none.
    const double inf = std::numeric_limits<double>::infinity();
    ws.u.assign(rows + 1, 0.0);
    ws.v.assign(cols + 1, 0.0);
    ws.p.assign(cols + 1, 0);
    ws.way.assign(cols + 1, 0);
    for (std::size_t i = 1; i <= rows; ++i) {
        ws.p[0] = i;
        std::size_t j0 = 0;
        ws.minv.assign(cols + 1, inf);
        ws.used.assign(cols + 1, 0);
        do {
            ws.used[j0] = 1;
            const std::size_t i0 = ws.p[j0];
            double delta = inf;
            std::size_t j1 = 0;
            for (std::size_t j = 1; j <= cols; ++j) {
                if (ws.used[j])
                    continue;
                const double cur = cost[(i0 - 1) * cols + (j - 1)] - ws.u[i0] - ws.v[j];
                if (cur < ws.minv[j]) {
                    ws.minv[j] = cur;
                    ws.way[j] = j0;
                }
                if (ws.minv[j] < delta) {
                    delta = ws.minv[j];
                    j1 = j;
                }
            }
            for (std::size_t j = 0; j <= cols; ++j) {
                if (ws.used[j]) {
                    ws.u[ws.p[j]] += delta;
                    ws.v[j] -= delta;
                } else {
                    ws.minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (ws.p[j0] != 0);
        do {
            const std::size_t j1 = ws.way[j0];
            ws.p[j0] = ws.p[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    rowToCol.assign(rows, 0);
    for (std::size_t j = 1; j <= cols; ++j)
        if (ws.p[j] != 0)
            rowToCol[ws.p[j] - 1] = j - 1;
}

} // namespace ks::geometry
