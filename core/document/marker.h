#pragma once

#include <QString>

#include <cstdint>

namespace ks::doc {

/// A named frame on the timeline's ruler (settings.markers): a beat the artist times things to.
/// Keys and keyframe edges dragged near one snap to it. Cosmetic: nothing simulated reads it.
struct Marker
{
    std::int64_t frame = 0;
    QString name;

    bool operator==(const Marker&) const = default;
};

} // namespace ks::doc
