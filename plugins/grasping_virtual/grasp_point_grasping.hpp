#pragma once
// VirtualGrasping: turns localized part poses into grasps at the part's grasp points.
//
// For every part and grasp point: the TCP pose is the grasp point on the part, tilted towards
// the vertical within the point's tilt tolerance and turned about the approach axis within its
// rotation tolerance to keep the wrist near a preferred direction.
// Variants leaned towards the bin centre and with the wrist turned give the planner choices near
// the walls. Grasps whose tool would hit the bin or plunge into neighbouring parts are dropped,
// the rest are ordered by the chosen pick strategy.

#include <variant>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/grasping.hpp"
#include "engine/grasping/pick_order.hpp"
#include "engine/grasping/tool_clearance.hpp"

namespace pdk::plugins {

class GraspPointGrasping : public Grasping {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<std::vector<Grasp>> computeGrasps(const GraspRequest& request, std::stop_token stop) override;

  /// Why the last call rejected each candidate ("part 3, grasp point 0: ..."), for logs and tests.
  const std::vector<std::string>& rejections() const { return rejections_; }

 private:
  /// The grasps for one part and grasp point (the best first, then variants leaned away from
  /// the walls and with the wrist turned), or why there is none.
  std::variant<std::vector<Grasp>, std::string> graspsFor(const ObjectPose& object, int pointIndex,
                                                          const PointCloud* worldCloud) const;
  double strategyScore(const Grasp& grasp, const ObjectPose& object, double tilt) const;

  cell::Cell cell_;
  grasping::ToolCylinder tool_;
  grasping::PickOrder strategy_ = grasping::PickOrder::HighestFirst;
  double maxApproachTilt_ = 0.7;  // rad from the vertical
  double padding_ = 0.005;
  double minScore_ = 0;
  std::size_t maxPathPoints_ = 20;
  double contactDepth_ = 0.01;
  std::vector<std::string> rejections_;
  std::function<void(LogLevel, const std::string&)> log_;
};

}  // namespace pdk::plugins
