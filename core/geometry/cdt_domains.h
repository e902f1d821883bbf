#pragma once

// Private to keyswarm_geometry: templates over CGAL types, instantiated only in geometry .cpp files.

#include <deque>

namespace ks::geometry {

/// The classic nesting-level flood fill over a CGAL constrained triangulation whose face info has
/// an `int nesting`: faces reached from the infinite face without crossing a constraint get level
/// 0, each constraint crossed adds one; odd levels are inside the shape. A template so this header
/// needs no CGAL include (CGAL stays inside the geometry .cpp files that instantiate it).
template <typename Cdt>
void markNestingDomains(Cdt& cdt)
{
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
        f->info().nesting = -1;
    std::deque<typename Cdt::Edge> nextBorder;
    auto flood = [&](typename Cdt::Face_handle start, int level) {
        if (start->info().nesting != -1)
            return;
        std::deque<typename Cdt::Face_handle> queue{start};
        while (!queue.empty()) {
            typename Cdt::Face_handle f = queue.front();
            queue.pop_front();
            if (f->info().nesting != -1)
                continue;
            f->info().nesting = level;
            for (int i = 0; i < 3; ++i) {
                const typename Cdt::Edge e(f, i);
                typename Cdt::Face_handle n = f->neighbor(i);
                if (n->info().nesting == -1) {
                    if (cdt.is_constrained(e))
                        nextBorder.push_back(e);
                    else
                        queue.push_back(n);
                }
            }
        }
    };
    flood(cdt.infinite_face(), 0);
    while (!nextBorder.empty()) {
        std::deque<typename Cdt::Edge> current;
        current.swap(nextBorder);
        for (const typename Cdt::Edge& e : current) {
            typename Cdt::Face_handle n = e.first->neighbor(e.second);
            if (n->info().nesting == -1)
                flood(n, e.first->info().nesting + 1);
        }
    }
}

} // namespace ks::geometry
