#pragma once

// An animated value that follows the soundtrack (issue 28): `{ "audio": "low", "min": a, "max": b,
// "attack": s, "release": s }` in place of a value or keys; on a vector or colour field `min` and
// `max` are [x, y, z] / [r, g, b, a], all components driven together by the one signal.
//
// Plain data and pure functions, no Qt, no sound: the document decodes and analyses the soundtrack
// (audio::analyseAudio) and hands the signal's per-frame values in [0, 1] here. The driver's level
// at frame f, e[f], follows the signal with a one-pole attack/release (time constants in seconds
// at the scene's fps; 0: no smoothing):
//   e[0] = s[0];  e[f] = e[f-1] + (s[f] - e[f-1]) * (1 - exp(-1 / (T * fps))),
//   T = attack when s[f] > e[f-1], release otherwise,
// and its value is  min + (max - min) * e[f]  in each component.
// Between frames the value is linear (the keys bakeAudioDriver makes): the engine evaluates a
// driven field per substep from ordinary linear keys, the same on every thread.

#include <array>
#include <string>
#include <vector>

namespace ks::sim {

struct Animation; // sim/animation.h, which holds a driver

/// Up to four components, as sim::AnimationValue (a number uses [0]; a vec3 [0..2]; a colour r g b a).
using DriverValue = std::array<double, 4>;

struct AudioDriver
{
    std::string signal = "envelope"; ///< audio::audioSignalName: envelope, low, mid, high, onsets, beats
    DriverValue min{0.0, 0.0, 0.0, 0.0}; ///< the value at signal 0 (the animation's components used)
    DriverValue max{1.0, 1.0, 1.0, 1.0}; ///< the value at signal 1 (may be below min: the signal inverted)
    double attack = 0.0;             ///< seconds to rise (63 %) towards a louder signal
    double release = 0.0;            ///< seconds to fall towards a quieter one

    bool operator==(const AudioDriver&) const = default;
};

/// The smoothed level e[f] in [0, 1] at each frame of `signal` (values in [0, 1], one per frame at `fps`).
std::vector<double> audioDriverLevels(const AudioDriver& driver, const std::vector<float>& signal, double fps);

/// The driven value at each frame: min + (max - min) * level, per component.
std::vector<DriverValue> audioDriverFrames(const AudioDriver& driver, const std::vector<float>& signal, double fps);

/// The driver as ordinary keys (times in frames, `components` 1 for a number, 2 / 3 for a vector,
/// 4 for a colour), linear between frames, giving audioDriverFrames() at every frame and the live
/// driver's value between them. A key is left out where the line through its neighbours passes
/// within `tolerance` of it in every component (0: only where the frames are exactly on a line, so
/// every frame's value is kept, to rounding). An empty signal gives one key at frame 0 with the
/// value `min`.
Animation bakeAudioDriver(const AudioDriver& driver, const std::vector<float>& signal, double fps,
                          double tolerance = 0.0, int components = 1);

} // namespace ks::sim
