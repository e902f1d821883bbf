#include "geometry/polygon_union.h"

#include "geometry/shape_error.h"

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <climits>
#include <deque>
#include <string>

namespace ks::geometry {

namespace {

using Kernel = CGAL::Epeck;
using KPoint = Kernel::Point_2;
using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;

/// An edge's datum is its net number of traversals from its lexicographically smaller end to the
/// larger one; where input segments overlap, their traversals add up.
struct AddTraversals
{
    int operator()(int a, int b) const { return a + b; }
};
using WindingTraits = CGAL::Arr_curve_data_traits_2<SegmentTraits, int, AddTraversals>;
/// A face's datum is its winding number (INT_MIN until the walk reaches it).
using WindingArrangement = CGAL::Arrangement_2<WindingTraits, CGAL::Arr_face_extended_dcel<WindingTraits, int>>;

using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using PolygonWithHoles2 = PolygonSet::Polygon_with_holes_2;
using Polygon2 = PolygonSet::Polygon_2;
using GpsArrangement = PolygonSet::Arrangement_2;
using GpsCurve = GpsArrangement::X_monotone_curve_2;

/// Refuses, before any exact construction, an input whose segments cross more than
/// kMaxUnionCrossings times: the segments' bounding boxes are intersected (CGAL's box intersection,
/// O(n log n) plus the overlapping pairs, at most kMaxUnionBoxPairs looked at) and each overlapping
/// pair is tested with exact predicates only.
void checkCrossings(const std::vector<FilledRings>& areas)
{
    using Fast = CGAL::Epick;
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
    std::vector<Fast::Segment_2> segments;
    std::vector<Box> boxes;
    for (const FilledRings& area : areas)
        for (const Ring& ring : area.rings) {
            const std::size_t n = ring.points.size();
            for (std::size_t i = 0; i < n; ++i) {
                const Point& p = ring.points[i];
                const Point& q = ring.points[(i + 1) % n];
                if (p == q)
                    continue;
                double lo[2] = {std::min(p.x(), q.x()), std::min(p.y(), q.y())};
                double hi[2] = {std::max(p.x(), q.x()), std::max(p.y(), q.y())};
                boxes.emplace_back(lo, hi, segments.size());
                segments.emplace_back(Fast::Point_2(p.x(), p.y()), Fast::Point_2(q.x(), q.y()));
            }
        }
    if (segments.size() > kMaxUnionSegments)
        throw ShapeError("the outlines have " + std::to_string(segments.size()) + " segments (at most " +
                         std::to_string(kMaxUnionSegments) + ")");
    std::size_t pairs = 0;
    std::size_t crossings = 0;
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
        if (++pairs > kMaxUnionBoxPairs)
            throw ShapeError("the outlines overlap each other too much (more than " +
                             std::to_string(kMaxUnionBoxPairs) + " pairs of segments to compare)");
        const Fast::Segment_2& s = segments[a.info()];
        const Fast::Segment_2& t = segments[b.info()];
        // Neighbours along a ring share an end; that is not a crossing.
        const bool shareEnd = s.source() == t.source() || s.source() == t.target() || s.target() == t.source() ||
                              s.target() == t.target();
        if (!shareEnd && CGAL::do_intersect(s, t) && ++crossings > kMaxUnionCrossings)
            throw ShapeError("the outlines cross each other more than " + std::to_string(kMaxUnionCrossings) +
                             " times (too complex to fill)");
    });
}

bool isFilled(int winding, FillRule rule)
{
    return rule == FillRule::NonZero ? winding != 0 : (winding % 2) != 0;
}

/// Winding numbers of every face: 0 outside; crossing an edge from the face on its left to the face
/// on its right lowers the winding by the edge's traversals in that direction.
void assignWindings(WindingArrangement& arr)
{
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
        f->set_data(INT_MIN);
    std::deque<WindingArrangement::Face_handle> queue;
    arr.unbounded_face()->set_data(0);
    queue.push_back(arr.unbounded_face());
    auto visitCcb = [&queue](WindingArrangement::Face_handle f, WindingArrangement::Ccb_halfedge_circulator ccb) {
        auto h = ccb;
        do {
            const WindingArrangement::Face_handle g = h->twin()->face();
            if (g->data() == INT_MIN) {
                const int along = h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? h->curve().data() : -h->curve().data();
                g->set_data(f->data() - along);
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

/// The filled area of one FilledRings as a polygon set: the arrangement of all its segments gives
/// every face a winding number, and the edges between a filled and an empty face bound the area.
PolygonSet filledArea(const FilledRings& area)
{
    std::vector<WindingTraits::Curve_2> curves;
    for (const Ring& ring : area.rings) {
        const std::size_t n = ring.points.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Point& p = ring.points[i];
            const Point& q = ring.points[(i + 1) % n];
            if (p == q)
                continue;
            const bool leftToRight = p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
            curves.emplace_back(SegmentTraits::Curve_2(KPoint(p.x(), p.y()), KPoint(q.x(), q.y())),
                                leftToRight ? 1 : -1);
        }
    }
    WindingArrangement arr;
    CGAL::insert(arr, curves.begin(), curves.end());
    assignWindings(arr);

    // Each boundary curve is directed with the filled side on its left, as the polygon set's own
    // arrangements keep them (it reads a polygon's vertices off the curves' targets).
    std::vector<GpsCurve> boundary;
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
        const bool leftFilled = isFilled(e->face()->data(), area.rule);
        if (leftFilled == isFilled(e->twin()->face()->data(), area.rule))
            continue;
        if (leftFilled)
            boundary.emplace_back(e->source()->point(), e->target()->point());
        else
            boundary.emplace_back(e->target()->point(), e->source()->point());
    }
    PolygonSet set;
    // The boundary edges are pieces of one planar arrangement: they meet only at their ends.
    CGAL::insert_non_intersecting_curves(set.arrangement(), boundary.begin(), boundary.end());
    markContained(set.arrangement());
    return set;
}

Ring ringOf(const Polygon2& polygon)
{
    Ring ring;
    ring.points.reserve(polygon.size());
    for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
        ring.points.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
    return ring;
}

} // namespace

UnionResult filledUnion(const std::vector<FilledRings>& areas, const Bounds& clip)
{
    checkCrossings(areas);
    std::vector<PolygonSet> sets;
    sets.reserve(areas.size());
    for (const FilledRings& area : areas)
        sets.push_back(filledArea(area));
    // Balanced pairwise merging, so each union sees inputs of similar size.
    while (sets.size() > 1) {
        std::vector<PolygonSet> next;
        for (std::size_t i = 0; i + 1 < sets.size(); i += 2) {
            sets[i].join(sets[i + 1]);
            next.push_back(std::move(sets[i]));
        }
        if (sets.size() % 2 == 1)
            next.push_back(std::move(sets.back()));
        sets = std::move(next);
    }
    UnionResult result;
    if (sets.empty())
        return result;
    PolygonSet& drawn = sets.front();
    if (!clip.empty) {
        Polygon2 rect;
        rect.push_back(KPoint(clip.min.x(), clip.min.y()));
        rect.push_back(KPoint(clip.max.x(), clip.min.y()));
        rect.push_back(KPoint(clip.max.x(), clip.max.y()));
        rect.push_back(KPoint(clip.min.x(), clip.max.y()));
        PolygonSet outside = drawn;
        outside.difference(rect);
        result.clipped = !outside.is_empty();
        drawn.intersection(rect);
    }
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
