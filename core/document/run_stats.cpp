#include "document/run_stats.h"

#include "document/fields/common_fields.h"
#include "document/scene_enums.h"
#include "sim/world.h"

#include <QJsonObject>

namespace ks::doc {

QJsonArray keyframeStats(const Scene& scene, const sim::World& world)
{
    QJsonArray keyframes;
    for (const Keyframe& k : scene.keyframes) {
        QJsonObject o;
        // A keyframe is named as in the document (its fields' keys), then its figures.
        o[keys::id] = static_cast<double>(k.id);
        o[keys::name] = QString::fromStdString(k.name);
        o[keys::kind] = enumName(keyframeKindNames(), k.kind);
        o["plausibility"] = k.plausibility.enabled;
        if (const sim::KeyframeDiagnostics* d = world.keyframeDiagnostics(k.id)) {
            QJsonObject diag;
            diag["evaluations"] = static_cast<double>(d->evaluations);
            diag["candidates"] = static_cast<double>(d->candidates);
            diag["replacements"] = static_cast<double>(d->replacements);
            diag["meanG"] = d->meanG;
            diag["minG"] = d->minG;
            diag["meanAttempts"] = d->meanAttempts;
            diag["maxAttemptsUsed"] = d->maxAttemptsUsed;
            diag["acceptanceRate"] = d->acceptanceRate;
            diag["velocityChangeP99"] = d->velocityChangeP99;
            diag["velocitySamples"] = static_cast<double>(d->velocitySamples);
            diag["obstacleEntries"] = static_cast<double>(d->obstacleEntries);
            o["diagnostics"] = diag;
        } else {
            o["diagnostics"] = QJsonValue::Null;
        }
        keyframes.append(o);
    }
    return keyframes;
}

} // namespace ks::doc
