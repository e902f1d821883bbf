#pragma once

#include "sim/force_def.h"
#include "sim/keyframe_def.h"
#include "sim/obstacle_def.h"
#include "sim/source_def.h"
#include "sim/time_grid.h"

#include <cstdint>
#include <vector>

namespace ks::sim {

/// Everything that defines a simulation; plain data, validated by World's constructor. Ids are
/// stable handles (the document stores them); vectors are in evaluation order.
struct SceneDef
{
    TimeGrid grid;
    std::uint64_t seed = 1;
    std::vector<SourceDef> sources;
    std::vector<ForceDef> forces;
    std::vector<KeyframeDef> keyframes;
    std::vector<ObstacleDef> obstacles;
};

} // namespace ks::sim
