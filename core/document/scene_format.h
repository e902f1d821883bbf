#pragma once

namespace ks::doc {

/// The "format" string of every .keyswarm file.
inline constexpr char kFormatName[] = "keyswarm";

/// Format versions, oldest first. Every version older than kCurrentVersion has a migration to the
/// next one (migrations.cpp); the reader upgrades raw JSON through them before building anything.
enum FormatVersion : int {
    kVersion0 = 0, ///< pre-release: times in seconds ("activationSeconds", ...), no "view"
    kVersion1 = 1, ///< times in frames on the step grid
};
inline constexpr int kCurrentVersion = kVersion1;

} // namespace ks::doc
