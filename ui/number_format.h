#pragma once

#include <QString>
#include <cstdint>

namespace ks::ui {

/// Numbers as an artist reads them in labels and messages: at most `maxDecimals` decimals and no
/// trailing zeros ("191", "2.5", not "191.0000"), the locale's separators.
QString formatNumber(double value, int maxDecimals = 2);
/// A frame number or count ("1,240").
QString formatFrames(std::int64_t frames);
/// Seconds of `frames` at `fps` ("2.5 s").
QString formatSeconds(double frames, int fps);

} // namespace ks::ui
