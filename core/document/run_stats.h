#pragma once

#include "document/scene.h"

#include <QJsonArray>

namespace ks::sim {
class World;
}

namespace ks::doc {

/// Every keyframe's diagnostics from a run, as `keyswarm render --stats` prints them and the Python
/// module's Simulation.diagnostics() returns them: per keyframe its id, name, kind, whether
/// plausibility is on, and the engine's KeyframeDiagnostics ("diagnostics": null before it
/// activates).
QJsonArray keyframeStats(const Scene& scene, const sim::World& world);

} // namespace ks::doc
