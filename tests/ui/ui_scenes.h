#pragma once

// Scenes for the editor tests, built on the shared simulator scenes (tests/shared/sim_scenes.h).

#include "sim_scenes.h"

namespace ks::testing {

/// The stand-in for the default "howdy" scene until the document can load it: a ball of n
/// smoke particles in turbulence and drag, formed into a target cloud on frames 30..150, held,
/// then released.
inline sim::SceneDef howdyLikeScene(std::uint64_t n = 12000)
{
    sim::SceneDef def = ballScene(n);
    def.sources[0].size = 0.02;
    def.sources[0].color = {0.9, 0.85, 0.8, 0.35};
    def.forces = {drag(1), turbulence(2, 2, 3.0)};
    sim::KeyframeDef k = pointsKeyframe(1, n, 30 * 4, 150 * 4);
    k.hold.duration = 40 * 4;
    def.keyframes = {k};
    return def;
}

} // namespace ks::testing
