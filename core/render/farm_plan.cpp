#include "render/farm_plan.h"

namespace ks::render {

std::vector<FrameChunk> planChunks(const FarmPlanDef& def)
{
    std::vector<FrameChunk> chunks;
    if (def.first < 0 || def.last < def.first || def.framesPerChunk < 1)
        return chunks;
    const std::int64_t frames = def.last - def.first + 1;
    chunks.reserve(static_cast<std::size_t>((frames - 1) / def.framesPerChunk + 1));
    // Subtraction, not first + framesPerChunk: a chunk larger than the range must not overflow.
    for (std::int64_t first = def.first; first <= def.last;) {
        const std::int64_t last =
            def.last - first < def.framesPerChunk ? def.last : first + def.framesPerChunk - 1;
        chunks.push_back({first, last});
        if (last == def.last)
            break;
        first = last + 1;
    }
    return chunks;
}

QString chunkManifestName(const FrameChunk& chunk)
{
    return QStringLiteral("manifest-%1-%2.json")
        .arg(chunk.first, 4, 10, QLatin1Char('0'))
        .arg(chunk.last, 4, 10, QLatin1Char('0'));
}

QString chunkManifestPattern()
{
    return QStringLiteral("manifest-*-*.json");
}

} // namespace ks::render
