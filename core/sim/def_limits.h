#pragma once

namespace ks::sim {

// Ranges of Def fields that World::validate enforces and the document's field descriptions
// (core/document/fields) state to the reader and the inspector: one place for both.

inline constexpr int kMaxOctaves = 8;               ///< ForceDef::octaves in [1, kMaxOctaves]
inline constexpr int kMaxPlausibilityAttempts = 64; ///< PlausibilityDef::maxAttempts in [1, this]
inline constexpr int kMinMorphSamples = 8;          ///< MorphDef::samples in [kMin, kMax]
inline constexpr int kMaxMorphSamples = 4096;
inline constexpr double kRMinEnd = 1.0;             ///< KeyframeDef::rMin in [0, kRMinEnd)

} // namespace ks::sim
