#include "sim/work_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ks::sim {
namespace {

std::string figure(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, v < 1e6 && v == std::floor(v) ? "%.0f" : "%.3g", v);
    return buf;
}

} // namespace

WorkEstimate estimateWork(const SceneDef& def)
{
    WorkEstimate w;
    for (const SourceDef& s : def.sources)
        w.particles += s.shape == SourceShape::Points ? static_cast<double>(s.points.size()) : static_cast<double>(s.count);
    const double steps = std::max(1, def.grid.stepsPerFrame());
    const double obstacles = static_cast<double>(def.obstacles.size());
    w.obstacles = obstacles;
    w.obstacleTests = w.particles * obstacles * steps;
    for (std::size_t i = 0; i < def.keyframes.size(); ++i) {
        const KeyframeDef& k = def.keyframes[i];
        if (!k.enabled || k.kind == KeyframeKind::Attribute)
            continue;
        double driven = w.particles;
        if (k.kind == KeyframeKind::Position && k.target.kind == TargetKind::Points)
            driven = std::min(driven, static_cast<double>(k.target.points.size()));
        const PlausibilityDef& p = k.plausibility;
        if (p.enabled && p.cadence > 0) {
            const double evaluations = std::ceil(steps / static_cast<double>(p.cadence));
            const double window =
                p.window > 0 ? static_cast<double>(p.window) : static_cast<double>(std::max<std::int64_t>(1, k.arrival - k.activation));
            const double tests = driven * evaluations * std::max(1, p.maxAttempts) * window * (1.0 + obstacles);
            if (tests > w.plausibilityTests) {
                w.plausibilityTests = tests;
                w.plausibilityField = "keyframes[" + std::to_string(i) + "].plausibility";
            }
        }
        const bool assigned = k.kind == KeyframeKind::Position &&
            (k.target.kind == TargetKind::Shape || k.target.kind == TargetKind::Mesh) &&
            k.target.assignment == geometry::AssignmentMethod::LeastTravel;
        if (assigned && driven > w.assignmentPoints) {
            w.assignmentPoints = driven;
            w.assignment3d = k.target.kind == TargetKind::Mesh;
            w.assignmentField = "keyframes[" + std::to_string(i) + "].target.assignment";
        }
    }
    return w;
}

std::string workWarning(const WorkEstimate& w)
{
    if (w.obstacleTests + w.plausibilityTests > kFrameTestBudget) {
        const bool plausibility = w.plausibilityTests >= w.obstacleTests;
        return (plausibility ? w.plausibilityField : std::string("obstacles")) + ": a frame may cost " +
            figure(w.obstacleTests + w.plausibilityTests) + " obstacle and plausibility tests (" + figure(w.particles) +
            " particles, " + figure(w.obstacles) + " obstacles" + (plausibility ? ", every candidate path" : "") +
            "), more than the budget of " + figure(kFrameTestBudget) + " (seconds to minutes a frame); expect slow frames";
    }
    if (w.assignmentPoints > kAssignmentBudget)
        return w.assignmentField + ": a least-travel assignment of up to " + figure(w.assignmentPoints) + " points" +
            (w.assignment3d ? " in 3D" : "") + ", more than the budget of " + figure(kAssignmentBudget) +
            " (seconds to a minute, as the points cluster); 'random' costs a small fraction of it";
    return {};
}

} // namespace ks::sim
