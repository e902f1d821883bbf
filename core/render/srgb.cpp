#include "render/srgb.h"

#include <array>
#include <cmath>

namespace ks::render {

namespace {

constexpr int kTableSize = kSrgbTableSize;

double encodeSrgb(double linear)
{
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

const std::array<std::uint8_t, kTableSize>& table()
{
    static const std::array<std::uint8_t, kTableSize> lut = [] {
        std::array<std::uint8_t, kTableSize> t{};
        for (int i = 0; i < kTableSize; ++i)
            t[i] = static_cast<std::uint8_t>(std::lround(encodeSrgb(double(i) / (kTableSize - 1)) * 255.0));
        return t;
    }();
    return lut;
}

} // namespace

std::uint8_t linearToSrgb8(float linear)
{
    // Written so that NaN fails the first test and lands on 0.
    if (!(linear > 0.0f))
        return 0;
    if (linear >= 1.0f)
        return 255;
    return table()[static_cast<int>(linear * (kTableSize - 1) + 0.5f)];
}

const std::uint8_t* linearToSrgbTable()
{
    return table().data();
}

std::uint8_t unitToByte(float value)
{
    if (!(value > 0.0f))
        return 0;
    if (value >= 1.0f)
        return 255;
    return static_cast<std::uint8_t>(value * 255.0f + 0.5f);
}

float srgb8ToLinear(std::uint8_t value)
{
    const double s = value / 255.0;
    return static_cast<float>(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
}

} // namespace ks::render
