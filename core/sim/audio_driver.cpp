#include "sim/audio_driver.h"

#include "sim/animation.h"

#include <cmath>

namespace ks::sim {

namespace {

double coefficient(double seconds, double fps)
{
    return seconds > 0.0 ? 1.0 - std::exp(-1.0 / (seconds * fps)) : 1.0;
}

DriverValue valueAt(const AudioDriver& driver, double level)
{
    DriverValue v{};
    for (std::size_t c = 0; c < v.size(); ++c)
        v[c] = driver.min[c] + (driver.max[c] - driver.min[c]) * level;
    return v;
}

} // namespace

std::vector<double> audioDriverLevels(const AudioDriver& driver, const std::vector<float>& signal, double fps)
{
    const double up = coefficient(driver.attack, fps);
    const double down = coefficient(driver.release, fps);
    std::vector<double> out(signal.size());
    double e = 0.0;
    for (std::size_t f = 0; f < signal.size(); ++f) {
        const double s = signal[f];
        e = f == 0 ? s : e + (s - e) * (s > e ? up : down);
        out[f] = e;
    }
    return out;
}

std::vector<DriverValue> audioDriverFrames(const AudioDriver& driver, const std::vector<float>& signal, double fps)
{
    const std::vector<double> levels = audioDriverLevels(driver, signal, fps);
    std::vector<DriverValue> out;
    out.reserve(levels.size());
    for (const double e : levels)
        out.push_back(valueAt(driver, e));
    return out;
}

Animation bakeAudioDriver(const AudioDriver& driver, const std::vector<float>& signal, double fps, double tolerance,
                          int components)
{
    const std::vector<DriverValue> v = audioDriverFrames(driver, signal, fps);
    const auto n = static_cast<std::size_t>(components);
    Animation a;
    a.components = components;
    auto key = [n](double frame, const DriverValue& value) {
        AnimationKey k;
        k.time = frame;
        for (std::size_t c = 0; c < n; ++c)
            k.value[c] = value[c];
        k.interpolation = Interpolation::Linear;
        return k;
    };
    if (v.empty()) {
        a.keys.push_back(key(0.0, driver.min));
        return a;
    }
    // Greedy: keep a frame when the line from the last kept key to the next frame misses it.
    a.keys.push_back(key(0.0, v[0]));
    for (std::size_t f = 1; f + 1 < v.size(); ++f) {
        const AnimationKey& last = a.keys.back();
        const double t0 = last.time;
        const DriverValue& next = v[f + 1];
        const double span = static_cast<double>(f + 1) - t0;
        // Every frame between the last key and f+1 must lie on the line within tolerance.
        bool onLine = true;
        for (std::size_t g = static_cast<std::size_t>(t0) + 1; g <= f && onLine; ++g)
            for (std::size_t c = 0; c < n && onLine; ++c) {
                const double v0 = last.value[c];
                const double line = v0 + (next[c] - v0) * ((static_cast<double>(g) - t0) / span);
                onLine = tolerance > 0.0 ? std::abs(line - v[g][c]) <= tolerance : line == v[g][c];
            }
        if (!onLine)
            a.keys.push_back(key(static_cast<double>(f), v[f]));
    }
    if (v.size() > 1)
        a.keys.push_back(key(static_cast<double>(v.size() - 1), v.back()));
    return a;
}

} // namespace ks::sim
