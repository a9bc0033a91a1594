#include "engine/grasping/pick_order.hpp"

#include <algorithm>
#include <map>

namespace pdk::grasping {

std::string_view toString(PickOrder order) {
  switch (order) {
    case PickOrder::HighestFirst:
      return "highest_first";
    case PickOrder::Score:
      return "score";
    case PickOrder::LeastOccluded:
      return "least_occluded";
    case PickOrder::ClosestToBinCentre:
      return "closest_to_bin_centre";
    case PickOrder::LeastTilted:
      return "least_tilted";
  }
  return "highest_first";
}

std::optional<PickOrder> pickOrderFromString(std::string_view name) {
  for (auto o : {PickOrder::HighestFirst, PickOrder::Score, PickOrder::LeastOccluded,
                 PickOrder::ClosestToBinCentre, PickOrder::LeastTilted})
    if (toString(o) == name) return o;
  if (name == "best_score") return PickOrder::Score;
  if (name == "closest_to_center") return PickOrder::ClosestToBinCentre;
  return std::nullopt;
}

std::vector<std::string> pickOrderNames() {
  return {"highest_first", "score", "least_occluded", "closest_to_bin_centre", "least_tilted"};
}

double pickOrderKey(PickOrder order, const PickCandidate& c, const cell::Bin& bin) {
  const Eigen::Vector3d inBin = bin.pose.inverse() * c.grasp.tcpPose.translation();
  switch (order) {
    case PickOrder::HighestFirst:
      return inBin.z();
    case PickOrder::Score:
      return c.partScore;
    case PickOrder::LeastOccluded:
      return -c.occlusion;
    case PickOrder::ClosestToBinCentre:
      return -inBin.head<2>().norm();
    case PickOrder::LeastTilted:
      return -c.tilt;
  }
  return 0;
}

std::vector<Grasp> orderGrasps(PickOrder order, std::vector<PickCandidate> candidates,
                               const cell::Bin& bin) {
  // A part ranks by its best grasp, so all of its grasps stay together.
  std::map<std::int64_t, double> partKey;
  std::vector<double> keys(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    keys[i] = pickOrderKey(order, candidates[i], bin);
    auto [it, inserted] = partKey.emplace(candidates[i].grasp.objectId, keys[i]);
    if (!inserted) it->second = std::max(it->second, keys[i]);
  }
  std::vector<std::size_t> index(candidates.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  std::stable_sort(index.begin(), index.end(), [&](std::size_t a, std::size_t b) {
    const auto& ca = candidates[a];
    const auto& cb = candidates[b];
    const double pa = partKey[ca.grasp.objectId], pb = partKey[cb.grasp.objectId];
    if (pa != pb) return pa > pb;
    if (ca.grasp.objectId != cb.grasp.objectId) return ca.grasp.objectId < cb.grasp.objectId;
    if (ca.priority != cb.priority) return ca.priority > cb.priority;
    if (keys[a] != keys[b]) return keys[a] > keys[b];
    return ca.variant < cb.variant;
  });
  std::vector<Grasp> out;
  out.reserve(index.size());
  for (std::size_t rank = 0; rank < index.size(); ++rank) {
    Grasp g = candidates[index[rank]].grasp;
    g.score = 1.0 - static_cast<double>(rank) / static_cast<double>(index.size());
    out.push_back(g);
  }
  return out;
}

double occlusionFromCloud(const PointCloud& worldCloud, const ObjectPose& part,
                          const cell::Bin& bin, double radius, double above) {
  const Pose binFromWorld = bin.pose.inverse();
  const Eigen::Vector3d centre = binFromWorld * part.pose.translation();
  std::size_t near = 0, over = 0;
  for (const auto& p : worldCloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = binFromWorld * p.cast<double>();
    if ((q.head<2>() - centre.head<2>()).norm() > radius) continue;
    ++near;
    if (q.z() > centre.z() + above) ++over;
  }
  return near == 0 ? 0.0 : static_cast<double>(over) / static_cast<double>(near);
}

double occlusionOf(const ObjectPose& part, const PointCloud* worldCloud, const cell::Bin& bin,
                   double radius, double above) {
  if (part.visibleFraction >= 0) return std::clamp(1.0 - part.visibleFraction, 0.0, 1.0);
  if (!worldCloud) return 0.0;
  return occlusionFromCloud(*worldCloud, part, bin, radius, above);
}

}  // namespace pdk::grasping
