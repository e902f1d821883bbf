#pragma once

#include <cstdint>

namespace ks::render {

/// Linear [0, 1] -> 8-bit sRGB (IEC 61966-2-1 transfer curve), through a 16384-entry table:
/// fine enough that dark gradients do not band (the curve's slope near 0 is 12.92). Values
/// outside [0, 1] and NaN are clamped to the nearest end (NaN -> 0).
std::uint8_t linearToSrgb8(float linear);

/// Linear [0, 1] -> 8-bit, no curve (opacity). Clamped like linearToSrgb8.
std::uint8_t unitToByte(float value);

/// Entries of the table behind linearToSrgb8, for hot loops that index it themselves:
/// byte = table[int(clamp(linear, 0, 1) * (kSrgbTableSize - 1) + 0.5)].
inline constexpr int kSrgbTableSize = 16384;
const std::uint8_t* linearToSrgbTable();

/// 8-bit sRGB -> linear (exact curve, for tests and importers).
float srgb8ToLinear(std::uint8_t value);

} // namespace ks::render
