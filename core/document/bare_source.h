#pragma once

#include "document/scene.h"

#include <optional>

namespace ks::doc {

/// The look of a source nobody has tuned yet (Add > Source, the canvas's ball and box tools): soft
/// smoke like the "Smoke forms text" template's, never a solid white disc. Sprites a few particle
/// spacings wide and faint enough that, added up along the view in additive blending, the middle of
/// a ball stays well below white, whatever the region's size: the particle size follows the region
/// (the spacing of kBareSourceCount particles over it), the opacity does not.
inline constexpr std::uint64_t kBareSourceCount = 6000;
inline constexpr double kBareSourceOpacity = 0.016;

/// Sets count, colour, opacity, particle size and their jitter on `source` from its region (ball,
/// disk, rectangle or box); a Points source filling a shape passes the shape's area seen from the
/// front in `frontArea` (unknown: one square unit). Region, name, id and start are left as they are.
void applyBareSourceLook(Source& source, std::optional<double> frontArea = std::nullopt);

} // namespace ks::doc
