#include "document/bare_source.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks::doc {

namespace {

/// Sprite radius in particle spacings, about the "Smoke forms text" template's (3.5): so many overlap
/// that the ball reads as one soft cloud. That template's opacity (0.12) is white at its first
/// frames and only looks soft once turbulence has spread the ball; a bare source has no forces yet,
/// so its opacity is what keeps the middle of the ball below white at frame 0 (about 0.42 of
/// white in linear light, test_ui_canvas_gestures).
constexpr double kSpacings = 4.0;

} // namespace

void applyBareSourceLook(Source& source, std::optional<double> frontArea)
{
    sim::SourceDef& d = source.def;
    // The area the particles cover seen from the front, and how much denser the middle is than
    // that area spread flat: a ball's middle column holds 1.5 times the mean.
    double area = frontArea.value_or(1.0);
    double pile = 1.0;
    if (!frontArea) {
        switch (d.shape) {
        case sim::SourceShape::Ball:
            area = std::numbers::pi * d.radius * d.radius;
            pile = 1.5;
            break;
        case sim::SourceShape::Disk:
            area = std::numbers::pi * d.radius * d.radius;
            break;
        case sim::SourceShape::Rectangle:
            area = 4.0 * d.halfExtents.x() * d.halfExtents.y();
            break;
        case sim::SourceShape::Points:
            break;
        }
    }
    d.count = kBareSourceCount;
    d.color = sim::Vec4(0.85, 0.88, 0.95, kBareSourceOpacity);
    d.colorJitter = 0.05;
    d.sizeJitter = 0.3;
    const double spacing = std::sqrt(std::max(area, 1e-6) / (static_cast<double>(d.count) * pile));
    d.size = std::clamp(kSpacings * spacing, 0.002, 0.2);
}

} // namespace ks::doc
