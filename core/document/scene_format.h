#pragma once

namespace ks::doc {

/// The "format" string of every .keyswarm file.
inline constexpr char kFormatName[] = "keyswarm";

/// Format versions, oldest first. Every version older than kCurrentVersion has a migration to the
/// next one (migrations.cpp); the reader upgrades raw JSON through them before building anything.
enum FormatVersion : int {
    kVersion0 = 0, ///< pre-release: times in seconds ("activationSeconds", ...), no "view"
    kVersion1 = 1, ///< times in frames on the step grid
    kVersion2 = 2, ///< adds obstacles, keyframe plausibility, target morphFrom / morph (issue 6)
    kVersion3 = 3, ///< drawn shapes hold Bézier paths and a fill rule instead of polygons (issue 26)
};
inline constexpr int kCurrentVersion = kVersion3;

/// The top-level keys of a document (each item's own keys are in fields/).
namespace root_keys {
inline constexpr char kFormat[] = "format";
inline constexpr char kVersion[] = "version";
inline constexpr char kSettings[] = "settings";
inline constexpr char kSources[] = "sources";
inline constexpr char kForces[] = "forces";
inline constexpr char kShapes[] = "shapes";
inline constexpr char kKeyframes[] = "keyframes";
inline constexpr char kObstacles[] = "obstacles";
inline constexpr char kExport[] = "export";
} // namespace root_keys

} // namespace ks::doc
