#include "geometry/polygon_union.h"

#include "geometry/shape_error.h"

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Surface_sweep_2.h>
#include <CGAL/Surface_sweep_2/Arr_construction_ss_visitor.h>

#include <algorithm>
#include <climits>
#include <deque>
#include <string>
#include <type_traits>
#include <utility>

namespace ks::geometry {

namespace {

using Kernel = CGAL::Epeck;
using KPoint = Kernel::Point_2;
using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;

/// Net traversals of an edge by each input area, from the edge's lexicographically smaller end to
/// the larger one: (area index, count) pairs sorted by area, no zero counts. The clip rectangle is
/// one more "area" after the input ones.
using Traversals = std::vector<std::pair<int, int>>;

/// Adds two sets of traversals (sparse sum), sorted by area, zeros dropped.
Traversals addSparse(const Traversals& a, const Traversals& b, int sign)
{
    Traversals sum;
    sum.reserve(a.size() + b.size());
    std::size_t i = 0;
    std::size_t j = 0;
    while (i < a.size() || j < b.size()) {
        if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
            sum.push_back(a[i++]);
        } else if (i == a.size() || b[j].first < a[i].first) {
            sum.emplace_back(b[j].first, sign * b[j].second);
            ++j;
        } else {
            const int n = a[i].second + sign * b[j].second;
            if (n != 0)
                sum.emplace_back(a[i].first, n);
            ++i;
            ++j;
        }
    }
    return sum;
}

/// Where input segments overlap, their traversals add up.
struct AddTraversals
{
    Traversals operator()(const Traversals& a, const Traversals& b) const { return addSparse(a, b, 1); }
};
using WindingTraits = CGAL::Arr_curve_data_traits_2<SegmentTraits, Traversals, AddTraversals>;

/// A face's winding number for every area that winds around it (sparse, like Traversals).
struct FaceWindings
{
    bool reached = false;
    Traversals windings;
};
using WindingArrangement =
    CGAL::Arrangement_2<WindingTraits, CGAL::Arr_face_extended_dcel<WindingTraits, FaceWindings>>;

using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using PolygonWithHoles2 = PolygonSet::Polygon_with_holes_2;
using Polygon2 = PolygonSet::Polygon_2;
using GpsArrangement = PolygonSet::Arrangement_2;
using GpsCurve = GpsArrangement::X_monotone_curve_2;

/// CGAL's arrangement-construction sweep with a work budget: after each event (a segment end or a
/// crossing found, each an exact construction and O(log n) status-line work) it counts one unit,
/// and once the budget is spent it stops the sweep (CGAL's own stop_sweep, which frees the sweep's
/// state) so the caller can refuse the input.
template <typename Helper>
class BudgetedConstruction
    : public CGAL::Arr_construction_ss_visitor<Helper, BudgetedConstruction<Helper>>
{
    using Base = CGAL::Arr_construction_ss_visitor<Helper, BudgetedConstruction<Helper>>;

public:
    BudgetedConstruction(typename Base::Arrangement_2* arr, std::size_t budget) : Base(arr), m_left(budget) {}

    bool after_handle_event(typename Base::Event* event, typename Base::Status_line_iterator iter, bool flag)
    {
        const bool release = Base::after_handle_event(event, iter, flag);
        if (m_left > 0 && --m_left == 0)
            this->stop_sweep();
        return release;
    }

    bool exhausted() const { return m_left == 0; }

private:
    std::size_t m_left;
};

/// Builds `arr` (empty) from `curves` by one sweep, as CGAL::insert does for an empty arrangement;
/// false when the work budget ran out first (the arrangement is then incomplete and must be dropped).
template <typename Gt, typename Tt, typename Curves>
bool sweepWithBudget(CGAL::Arrangement_on_surface_2<Gt, Tt>& arr, const Curves& curves, std::size_t budget)
{
    using Arr = CGAL::Arrangement_on_surface_2<Gt, Tt>;
    using Event = CGAL::Arr_construction_event<Gt, Arr, typename Arr::Allocator>;
    using Subcurve = CGAL::Arr_construction_subcurve<Gt, Event, typename Arr::Allocator>;
    using Helper = typename Tt::template Construction_helper<Event, Subcurve>;
    using Visitor = BudgetedConstruction<Helper>;
    using SweepTraits = typename Visitor::Geometry_traits_2;
    static_assert(std::is_same_v<SweepTraits, Gt>);
    Visitor visitor(&arr, budget);
    CGAL::Ss2::Surface_sweep_2<Visitor> sweep(arr.geometry_traits(), &visitor);
    sweep.sweep(curves.begin(), curves.end());
    return !visitor.exhausted();
}

int windingOf(const Traversals& windings, int area)
{
    const auto it = std::lower_bound(windings.begin(), windings.end(), std::make_pair(area, INT_MIN));
    return it != windings.end() && it->first == area ? it->second : 0;
}

bool isFilled(int winding, FillRule rule)
{
    return rule == FillRule::NonZero ? winding != 0 : (winding % 2) != 0;
}

/// Winding numbers of every face: none outside; crossing an edge from the face on its left to the
/// face on its right lowers each area's winding by the edge's traversals in that direction.
void assignWindings(WindingArrangement& arr)
{
    std::deque<WindingArrangement::Face_handle> queue;
    arr.unbounded_face()->data().reached = true;
    queue.push_back(arr.unbounded_face());
    auto visitCcb = [&queue](WindingArrangement::Face_handle f, WindingArrangement::Ccb_halfedge_circulator ccb) {
        auto h = ccb;
        do {
            const WindingArrangement::Face_handle g = h->twin()->face();
            if (!g->data().reached) {
                // Walking left to right, the face on our left is f: the winding drops by the
                // traversals along our direction.
                const int sign = h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? -1 : 1;
                g->data().windings = addSparse(f->data().windings, h->curve().data(), sign);
                g->data().reached = true;
                queue.push_back(g);
            }
        } while (++h != ccb);
    };
    while (!queue.empty()) {
        const WindingArrangement::Face_handle f = queue.front();
        queue.pop_front();
        if (!f->is_unbounded())
            visitCcb(f, f->outer_ccb());
        for (auto inner = f->inner_ccbs_begin(); inner != f->inner_ccbs_end(); ++inner)
            visitCcb(f, *inner);
    }
}

/// Marks the faces of a polygon set's arrangement whose edges all separate filled from empty: the
/// unbounded face is empty and every edge flips.
void markContained(GpsArrangement& arr)
{
    std::deque<GpsArrangement::Face_handle> queue;
    arr.unbounded_face()->set_contained(false);
    arr.unbounded_face()->set_visited(true);
    queue.push_back(arr.unbounded_face());
    auto visitCcb = [&queue](GpsArrangement::Face_handle f, GpsArrangement::Ccb_halfedge_circulator ccb) {
        auto h = ccb;
        do {
            const GpsArrangement::Face_handle g = h->twin()->face();
            if (!g->visited()) {
                g->set_contained(!f->contained());
                g->set_visited(true);
                queue.push_back(g);
            }
        } while (++h != ccb);
    };
    while (!queue.empty()) {
        const GpsArrangement::Face_handle f = queue.front();
        queue.pop_front();
        if (!f->is_unbounded())
            visitCcb(f, f->outer_ccb());
        for (auto inner = f->inner_ccbs_begin(); inner != f->inner_ccbs_end(); ++inner)
            visitCcb(f, *inner);
    }
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
        f->set_visited(false);
}

Ring ringOf(const Polygon2& polygon)
{
    Ring ring;
    ring.points.reserve(polygon.size());
    for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
        ring.points.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
    return ring;
}

void addRing(std::vector<WindingTraits::X_monotone_curve_2>& curves, const Ring& ring, int area)
{
    const std::size_t n = ring.points.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Point& p = ring.points[i];
        const Point& q = ring.points[(i + 1) % n];
        if (p == q)
            continue;
        const bool leftToRight = p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
        curves.emplace_back(SegmentTraits::X_monotone_curve_2(KPoint(p.x(), p.y()), KPoint(q.x(), q.y())),
                            Traversals{{area, leftToRight ? 1 : -1}});
    }
}

} // namespace

UnionResult filledUnion(const std::vector<FilledRings>& areas, const Bounds& clip)
{
    // Every segment of every area, and the clip rectangle's, go into one arrangement, so each
    // crossing is one exact construction from input points (no Boolean operation builds on
    // constructed points) and the whole costs O((n + k) log n) for n segments and k crossings.
    std::vector<WindingTraits::X_monotone_curve_2> curves;
    const int clipArea = static_cast<int>(areas.size());
    for (std::size_t a = 0; a < areas.size(); ++a)
        for (const Ring& ring : areas[a].rings)
            addRing(curves, ring, static_cast<int>(a));
    if (curves.size() > kMaxUnionSegments)
        throw ShapeError("the outlines have " + std::to_string(curves.size()) + " segments (at most " +
                         std::to_string(kMaxUnionSegments) + ")");
    UnionResult result;
    if (curves.empty())
        return result;
    if (!clip.empty)
        addRing(curves, Ring{{{clip.min.x(), clip.min.y()}, {clip.max.x(), clip.min.y()},
                              {clip.max.x(), clip.max.y()}, {clip.min.x(), clip.max.y()}}},
                clipArea);

    WindingArrangement arr;
    if (!sweepWithBudget(arr, curves, kMaxUnionWork))
        throw ShapeError("the outlines cross each other too often to fill (more than " +
                         std::to_string(kMaxUnionWork) + " segment ends and crossings)");
    assignWindings(arr);

    auto drawnFilled = [&areas](const Traversals& windings) {
        return std::any_of(windings.begin(), windings.end(), [&areas](const std::pair<int, int>& w) {
            return w.first < static_cast<int>(areas.size()) && isFilled(w.second, areas[w.first].rule);
        });
    };
    auto resultFilled = [&](const Traversals& windings) {
        return drawnFilled(windings) && (clip.empty || windingOf(windings, clipArea) != 0);
    };
    if (!clip.empty)
        for (auto f = arr.faces_begin(); f != arr.faces_end() && !result.clipped; ++f)
            result.clipped = drawnFilled(f->data().windings) && windingOf(f->data().windings, clipArea) == 0;

    // Each boundary curve is directed with the filled side on its left, as the polygon set's own
    // arrangements keep them (it reads a polygon's vertices off the curves' targets).
    std::vector<GpsCurve> boundary;
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
        const bool leftFilled = resultFilled(e->face()->data().windings);
        if (leftFilled == resultFilled(e->twin()->face()->data().windings))
            continue;
        if (leftFilled)
            boundary.emplace_back(e->source()->point(), e->target()->point());
        else
            boundary.emplace_back(e->target()->point(), e->source()->point());
    }
    PolygonSet drawn;
    // The boundary edges are pieces of one planar arrangement: they meet only at their ends.
    CGAL::insert_non_intersecting_curves(drawn.arrangement(), boundary.begin(), boundary.end());
    markContained(drawn.arrangement());

    std::vector<PolygonWithHoles2> polygons;
    drawn.polygons_with_holes(std::back_inserter(polygons));
    for (const PolygonWithHoles2& pwh : polygons) {
        PolygonWithHoles part;
        part.outer = ringOf(pwh.outer_boundary());
        for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
            part.holes.push_back(ringOf(*h));
        result.shape.parts.push_back(std::move(part));
    }
    return result;
}

} // namespace ks::geometry
