#pragma once
// Supervoxels (Papon et al. 2013) and Locally Convex Connected Patches (Stein et al. 2014), both
// from PCL: splits a scene into pieces that are each, most likely, one part or one face of it.

#include <cstdint>
#include <vector>

#include "plugins/localization_common/scene_cloud.hpp"
#include "plugins/localization_lccp/lccp_settings.hpp"

namespace pdk::plugins::localization_lccp {

/// Segments of `scene` (camera frame): indices into scene.points, largest first; points the supervoxels drop
/// (isolated ones) belong to no segment.
std::vector<std::vector<std::uint32_t>> segmentScene(
    const localization_common::OrientedPoints& scene,
    const LccpSettings& settings);

}  // namespace pdk::plugins::localization_lccp
