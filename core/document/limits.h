#pragma once

#include <cstdint>

namespace ks::doc {

/// Sane upper bounds a document must respect; the loader refuses anything beyond them with a
/// DocumentError (hostile files: 10^12 particles, 10^6 frames, a 1e308 coordinate, a 100 MB
/// string). The file size and the number of JSON values are checked by a streaming scan
/// (json_scan.h) before the JSON is parsed, so they bound the parser's memory; the
/// other limits are checked as each field is read, before the engine allocates anything for it.
inline constexpr std::int64_t kMaxParticles = 10'000'000;  ///< all sources together (a 3-frame render: <= 30 s, <= 2 GB)
inline constexpr std::int64_t kMaxFrames = 100'000;        ///< duration and every time, in frames
inline constexpr int kMaxFps = 1000;
inline constexpr int kMaxSubsteps = 1000;
inline constexpr int kMaxFrameSide = 16384;                ///< pixels (render::Camera::kMaxSide)
inline constexpr double kMaxCoordinate = 1.0e6;            ///< |any position, size, strength|
inline constexpr std::int64_t kMaxFileBytes = 256LL * 1024 * 1024; ///< the whole .keyswarm file
inline constexpr int kMaxStringLength = 1 << 20;           ///< names, text, file names (chars)
inline constexpr int kMaxEmbeddedBytes = 64 * 1024 * 1024; ///< one base64 asset, decoded
inline constexpr int kMaxItems = 10'000;                   ///< sources, forces, shapes, keyframes each
inline constexpr int kMaxPoints = 1'000'000;               ///< points of one list (polygon, target)
inline constexpr std::int64_t kMaxSteps = kMaxFrames * kMaxSubsteps; ///< step counts (plausibility cadence)
inline constexpr std::int64_t kMaxPlausibilityWindow = 100'000; ///< steps (World::validate's bound)
inline constexpr int kMaxDepth = 32;                       ///< JSON nesting (the format needs ~8)
/// Every number, string, array and object of the file counted once: a 2D point is three. Reading
/// costs about 0.4 us and 75 bytes a value (QJsonDocument plus the checks), so this bounds reading
/// a document at about 2 s and 300 MB (docs/file-format.md, "Limits and what they cost").
inline constexpr std::int64_t kMaxJsonValues = 4'000'000;

inline constexpr std::int64_t kMaxId = 0xFFFFFFFFLL;         ///< item ids are uint32
inline constexpr std::int64_t kMaxSeed = std::int64_t{1} << 53; ///< seeds are JSON numbers, exact up to 2^53
} // namespace ks::doc
