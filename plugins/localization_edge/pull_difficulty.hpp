#pragma once
// Picking preference of a plate: how many measured points lie above it, around its outline,
// along the pulling direction (its normal). A plate under others is hard to pull out.

#include "engine/core/frame.hpp"
#include "plugins/localization_edge/plate_fit.hpp"

namespace pdk::plugins::localization_edge {

/// Occluding points over the plate's footprint grown by `margin`, between `clearance` and
/// `height` above its top face, per point measured on the plate itself (0 = free to pull).
double pullDifficulty(const PlateFit& plate, const Frame& frame, double margin, double clearance,
                      double height);

}  // namespace pdk::plugins::localization_edge
