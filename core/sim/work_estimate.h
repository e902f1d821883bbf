#pragma once

#include "sim/scene_def.h"

#include <string>

namespace ks::sim {

/// What one frame of a scene can cost, estimated from its def before anything is simulated
/// (issue 29: documents whose counts are each within their limits can still ask for days of
/// work). Upper bounds: every particle counts as driven by every keyframe and free for obstacles.
struct WorkEstimate
{
    double particles = 0.0;
    double obstacles = 0.0;
    /// Obstacle tests of one frame: particles x obstacles x steps per frame.
    double obstacleTests = 0.0;
    /// The keyframe whose plausibility costs most in one frame, and that cost: driven particles x
    /// evaluations a frame x candidates x steps a candidate simulates x (1 + obstacles).
    double plausibilityTests = 0.0;
    std::string plausibilityField; ///< "keyframes[i].plausibility", or empty
    /// The largest least-travel assignment of one keyframe (points), and whether it is in 3D.
    double assignmentPoints = 0.0;
    bool assignment3d = false;
    std::string assignmentField; ///< "keyframes[i].target.assignment", or empty
};

/// Tests of one frame (obstacle and plausibility together, as estimated: an upper bound that
/// counts every candidate of every evaluation) past which validation warns. Measured on the
/// 2-core CI machine (docs/file-format.md, "Limits and what they cost"): 3.2e9 cost about 0.7 s
/// a frame, 3.2e10 about 10 s (and more with obstacles that block the paths).
inline constexpr double kFrameTestBudget = 1e10;
/// Points of one least-travel assignment past which validation warns: 200k in 3D took 1.4 s more
/// than a random assignment, but clustered points can take a minute (the stage is interruptible).
inline constexpr double kAssignmentBudget = 500'000;

WorkEstimate estimateWork(const SceneDef& def);

/// One line naming the field and the figures when the estimate is past a budget, or empty.
std::string workWarning(const WorkEstimate& work);

} // namespace ks::sim
