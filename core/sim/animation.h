#pragma once

// An animated value: keys in time with constant, linear or Bézier segments (issue 25).
//
// Plain data and pure functions, no Qt: the document reads and writes it (document/animation_json.h,
// in frames), the scene builder converts its times to steps, and the engine evaluates it at each
// step's time. Evaluation is a pure function of (keys, time) in doubles, so it is the same on every
// thread and after save -> load.
//
// API (stable; the editor builds on it):
//   AnimationKey  one key: time, value (up to 4 components), the interpolation of the segment that
//                 leaves it, and its Bézier handles as offsets from the key.
//   Animation     `components` (1 for numbers, 2/3 for vectors, 4 for colours) and the keys in
//                 strictly increasing time. evaluate(t) / evaluate1(t); validate(); keyAt(t);
//                 insertKey(key) (adds, or replaces the key at the same time); scaledTime(f).
//
// Segment i (keys[i] -> keys[i+1]) uses keys[i].interpolation:
//   Constant  keys[i].value until keys[i+1].time (exclusive);
//   Linear    the straight line between the two keys;
//   Bezier    the cubic Bézier in (time, value) with control points
//             P0 = (t0, v0), P1 = P0 + keys[i].out, P2 = P3 + keys[i+1].in, P3 = (t1, v1),
//             solved for time (After Effects' and Blender's curves). Each handle's time length is
//             clamped at evaluation to the segment's length (scaling its value offset with it, so
//             its tangent is kept), which keeps x(u) monotone: the curve stays a function of time.
//             A handle pointing the wrong way in time (out.time < 0, in.time > 0) is refused by
//             validate().
// Before the first key: the first key's value; after the last: the last key's value.
// The handles of a key matter only where a Bézier segment uses them (out: the segment leaving the
// key, if it is Bézier; in: the segment arriving, if the previous key's interpolation is Bézier).

#include "sim/audio_driver.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ks::sim {

enum class Interpolation {
    Constant, ///< hold the value to the next key
    Linear,   ///< straight line to the next key
    Bezier,   ///< cubic Bézier with the keys' handles
};

/// Up to four components (a number uses [0]; a vec3 [0..2]; a colour r g b a).
using AnimationValue = std::array<double, 4>;

/// A Bézier handle as an offset from its key: `time` (frames in the document, steps in the
/// engine) and the value offset per component.
struct AnimationHandle
{
    double time = 0.0;
    AnimationValue value{};

    bool operator==(const AnimationHandle&) const = default;
};

struct AnimationKey
{
    double time = 0.0; ///< frames in the document, steps in the engine
    AnimationValue value{};
    Interpolation interpolation = Interpolation::Linear; ///< of the segment leaving this key
    AnimationHandle in;  ///< incoming handle, in.time <= 0
    AnimationHandle out; ///< outgoing handle, out.time >= 0

    bool operator==(const AnimationKey&) const = default;
};

/// What validate() found wrong: the key's index and its sub-field ("frame", "value", "in", "out",
/// "" for the key list itself) and a message ("must be after the previous key's frame (12)").
struct AnimationProblem
{
    int key = -1;      ///< -1: the whole animation (no keys)
    std::string field; ///< "frame", "value", "in", "out"
    std::string message;
};

struct Animation
{
    int components = 1;
    std::vector<AnimationKey> keys; ///< strictly increasing time, at least one
    /// Set: the value follows the soundtrack (issue 28, sim/audio_driver.h). The document holds
    /// one key (the driver's `min` at frame 0, what shows without a sound); the scene builder
    /// replaces the keys with the baked driver, so the engine only ever evaluates keys.
    std::optional<AudioDriver> audio;

    bool operator==(const Animation&) const = default;

    /// The value at time t (all components). Requires at least one key.
    AnimationValue evaluate(double t) const;
    /// Component 0 at time t (numbers).
    double evaluate1(double t) const { return evaluate(t)[0]; }
    /// The integral of component 0 over [a, b] (a <= b), exact for every segment kind (a Bézier
    /// segment's y(u) x'(u) is a quintic in u: 3-point Gauss-Legendre is exact). Outside the keys
    /// the curve is the end keys' constant. An emitter's count at a keyed rate.
    double integral(double a, double b) const;
    /// A lower bound of component 0 over all time: the least key value and Bézier control value
    /// (the curve lies in its control points' hull).
    double lowerBound() const;

    /// The least and greatest value of component c over segment i (keys[i] -> keys[i+1]), exact:
    /// a Bézier's overshoot between its keys included (its handles clamped as evaluate() does).
    std::array<double, 2> segmentRange(std::size_t i, int c) const;

    /// The first problem, or nothing: no keys, a non-finite time / value / handle, a value
    /// component outside [lo, hi] (each bound open when its flag says so), times not strictly
    /// increasing, a handle pointing the wrong way in time.
    std::optional<AnimationProblem> validate(double lo, double hi, bool loOpen = false, bool hiOpen = false) const;

    /// Index of the key at exactly time t, if any.
    std::optional<std::size_t> keyAt(double t) const;
    /// Adds `key` in time order, or replaces the key at the same time; returns its index.
    std::size_t insertKey(const AnimationKey& key);
    /// The same animation with every time (keys' and handles') multiplied by `factor` (> 0): frames
    /// to steps for the engine.
    Animation scaledTime(double factor) const;
};

/// The cubic Bézier's parameter u in [0, 1] at which x(u) = x for the monotone cubic with control
/// abscissae x0 <= x1, x2 <= x3 (x1, x2 inside [x0, x3]); Newton steps safeguarded by bisection.
/// Exposed for the tests.
double solveBezierParameter(double x0, double x1, double x2, double x3, double x);

/// CSS's cubic-bezier(x1, y1, x2, y2) at x in [0, 1]: the cubic from (0, 0) to (1, 1) with control
/// points (x1, y1) and (x2, y2), x1 and x2 in [0, 1], solved for x as the keys' Bézier segments are.
/// Exactly 0 at x <= 0 and 1 at x >= 1; inside [0, 1] when y1 and y2 are (an attribute keyframe's
/// easing, sim/easing.h).
double cubicBezierEase(double x1, double y1, double x2, double y2, double x);

} // namespace ks::sim
