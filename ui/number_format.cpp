#include "number_format.h"

#include <QLocale>
#include <QObject>
#include <algorithm>
#include <cmath>

namespace ks::ui {

QString formatNumber(double value, int maxDecimals)
{
    if (!std::isfinite(value))
        return QLocale().toString(value);
    const double scale = std::pow(10.0, std::clamp(maxDecimals, 0, 9));
    double rounded = std::round(value * scale) / scale;
    if (rounded == 0.0)
        rounded = 0.0; // no "-0"
    // The shortest digits that read back as the rounded value: 2.5 stays "2.5", 191.0 is "191".
    return QLocale().toString(rounded, 'f', QLocale::FloatingPointShortest);
}

QString formatFrames(std::int64_t frames)
{
    return QLocale().toString(static_cast<qlonglong>(frames));
}

QString formatSeconds(double frames, int fps)
{
    return QObject::tr("%1 s").arg(formatNumber(frames / std::max(1, fps)));
}

} // namespace ks::ui
