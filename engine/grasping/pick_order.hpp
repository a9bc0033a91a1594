#pragma once
// Pick-ordering strategies: which of the feasible grasps the robot tries first. Shared by every
// Grasping implementation so that a strategy means the same in all of them.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/core/grasp.hpp"
#include "engine/core/object_pose.hpp"
#include "engine/core/point_cloud.hpp"

namespace pdk::grasping {

/// How grasps are ordered, best first.
enum class PickOrder {
  HighestFirst,        ///< the grasp highest above the bin floor (the top of the pile)
  Score,               ///< the best localization score
  LeastOccluded,       ///< the part least covered by others (visibility, or cloud above it)
  ClosestToBinCentre,  ///< the grasp nearest the bin's vertical centre axis
  LeastTilted          ///< the most upright approach
};

/// Stable name of a strategy: highest_first, score, least_occluded, closest_to_bin_centre,
/// least_tilted.
std::string_view toString(PickOrder order);
/// Inverse of toString; also accepts the older names best_score and closest_to_center.
std::optional<PickOrder> pickOrderFromString(std::string_view name);
/// Every strategy name, for parameter schemas.
std::vector<std::string> pickOrderNames();

/// What ordering knows about one feasible grasp.
struct PickCandidate {
  Grasp grasp;
  double partScore = 0;  ///< the part's localization score
  double occlusion = 0;  ///< in [0, 1]: 0 free, 1 fully covered
  double tilt = 0;       ///< rad between the approach and the bin's downward axis
  int priority = 0;      ///< the grasp point's priority
  int variant = 0;       ///< 0 for the preferred pose of a grasp point, higher for alternatives
};

/// The strategy's key of a candidate: higher is picked first.
double pickOrderKey(PickOrder order, const PickCandidate& candidate, const cell::Bin& bin);

/// Sorts candidates best first: by the strategy's key, keeping a part's grasps together (its
/// best key counts for all of them), then grasp point priority, then variant. Writes the rank
/// into grasp.score (1 for the first, falling towards 0) and returns the grasps.
std::vector<Grasp> orderGrasps(PickOrder order, std::vector<PickCandidate> candidates,
                               const cell::Bin& bin);

/// Occlusion of a part from the scene cloud (world frame): the fraction of cloud points within
/// `radius` of the part's vertical axis (bin frame) that lie more than `above` m above its
/// origin, among the points within that radius. 0 when no point is near.
double occlusionFromCloud(const PointCloud& worldCloud, const ObjectPose& part,
                          const cell::Bin& bin, double radius, double above);

/// Occlusion of a part: 1 - visibleFraction when the localizer gave it, otherwise from the cloud
/// (occlusionFromCloud with `radius` and `above`, e.g. the part's footprint radius and its height
/// plus a margin; null cloud: 0).
double occlusionOf(const ObjectPose& part, const PointCloud* worldCloud, const cell::Bin& bin,
                   double radius, double above);

}  // namespace pdk::grasping
