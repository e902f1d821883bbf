#pragma once

#include <QString>
#include <cstdint>
#include <vector>

namespace ks::render {

/// The layout of a farm folder: the particle cache the simulation job writes, and the frames the
/// chunks draw from it.
inline constexpr char kFarmCacheFolder[] = "cache";
inline constexpr char kFarmFramesFolder[] = "frames";

/// An inclusive range of frames that one farm task renders.
struct FrameChunk
{
    std::int64_t first = 0;
    std::int64_t last = 0;

    bool operator==(const FrameChunk&) const = default;
};

/// How a shot is split for a render farm: one simulation of `first`-`last`, then the drawing in
/// chunks of `framesPerChunk` frames, each drawn from the particle cache on its own.
struct FarmPlanDef
{
    std::int64_t first = 0; ///< inclusive
    std::int64_t last = 0;  ///< inclusive
    std::int64_t framesPerChunk = 1;
};

/// The chunks of `def` in frame order: consecutive, covering `first`-`last` exactly once, all of
/// `framesPerChunk` frames but the last, which takes what is left. Empty when `def` is not a
/// plan (a reversed range, a negative frame, chunks of fewer than one frame).
std::vector<FrameChunk> planChunks(const FarmPlanDef& def);

/// "manifest-0100-0119.json": the manifest a chunk writes instead of manifest.json, so that chunks
/// drawing into one folder at the same time never rewrite the same file. Frame numbers are padded
/// to 4 digits like the frame files.
QString chunkManifestName(const FrameChunk& chunk);

/// The pattern that matches every chunkManifestName() (for QDir::entryList).
QString chunkManifestPattern();

} // namespace ks::render
