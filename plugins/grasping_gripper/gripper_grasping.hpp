#pragma once
// The common part of PassiveGripperGrasping and ActiveGripperGrasping: candidate TCP poses from
// the part's grasp points (tilt, lean, wrist turns, part symmetry), the tool's swept shapes
// against the bin walls and the scene cloud (FCL), inverse kinematics at pick and pre-pick, the
// whole robot against the cell (engine/collision), an avoid list and a pick-ordering strategy.
// A subclass says how its tool fits the part at a candidate and which shapes it is made of.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/grasping/pick_order.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/grasping.hpp"
#include "plugins/grasping_gripper/tool_collision.hpp"

namespace pdk::collision {
class CollisionWorld;
}
namespace pdk::robot {
class RobotModel;
}

namespace pdk::plugins::gripper {

/// How a tool fits the part at one candidate.
struct ToolFit {
  std::optional<std::string> rejection;  ///< why it does not fit, or nothing
  std::vector<ToolShape> shapes;         ///< the tool at this grasp, TCP frame
};

class GripperGrasping : public Grasping {
 public:
  GripperGrasping();
  ~GripperGrasping() override;

  Result<std::vector<Grasp>> computeGrasps(const GraspRequest& request,
                                           std::stop_token stop) override;

  /// Why the last call rejected candidates ("part 3, grasp point 0: ..."), one line per part
  /// and grasp point, for logs and tests.
  const std::vector<std::string>& rejections() const { return rejections_; }

 protected:
  /// Parameters every gripper shares, added to each plugin's schema.
  static std::vector<params::Descriptor> commonSchema();
  /// Reads the common parameters, the cell, the part mesh and the robot. `who` names the plugin
  /// in errors.
  Status configureCommon(const nlohmann::json& params, const ServiceContext& context,
                         const std::string& who);
  /// The tool at a TCP pose given in the part frame, for grasp point `pointIndex`.
  virtual ToolFit fitTool(const Pose& partFromTcp, int pointIndex) const = 0;
  /// Largest angle (rad) between the approach and the surface normal at which the tool still
  /// holds, such as a suction cup's seal angle. The search tilts a grasp point towards the
  /// vertical by no more than this, whatever the point's own tilt tolerance allows.
  virtual double maxToolTilt() const;

  /// Distance from the TCP back to the flange along the approach axis.
  double toolLength() const { return toolLength_; }

  cell::Cell cell_;
  geometry::TriangleSoup partMesh_;  ///< part frame, metres

 private:
  /// Candidates of one part, checked, at most maxGraspsPerPart.
  void graspsFor(const ObjectPose& object, const PointCloud* worldCloud,
                 std::vector<grasping::PickCandidate>& out, const std::vector<double>& seed,
                 std::stop_token stop);
  /// What the checks of one part's candidates share, worked out once per part.
  struct PartAtRest {
    Pose ownVoxelsBox;              ///< world pose of the box holding the part's own voxels
    Eigen::Vector3d ownVoxelsSize;  ///< its size, m
    std::vector<std::string> wallsTouched;  ///< bin walls and floor the part touches at rest
  };
  PartAtRest partAtRest(const ObjectPose& object) const;
  std::optional<std::string> checkCandidate(const ObjectPose& object, const PartAtRest& rest,
                                            const Pose& tcp, int pointIndex,
                                            const std::vector<double>& seed,
                                            std::vector<double>& qPick);

  grasping::PickOrder order_ = grasping::PickOrder::HighestFirst;
  double maxApproachTilt_ = 0.8;
  double wallPadding_ = 0.005;
  double octreeResolution_ = 0.004;
  std::size_t maxSceneContacts_ = 4;
  double minScore_ = 0;
  bool checkIk_ = true;
  int ikRestarts_ = 4;
  bool checkRobot_ = true;
  std::size_t maxGraspsPerPart_ = 4;
  int symmetrySteps_ = 8;
  double toolLength_ = 0.2;
  Eigen::Vector3d partBoxCentre_ = Eigen::Vector3d::Zero();  ///< part-frame bounding box
  Eigen::Vector3d partBoxSize_ = Eigen::Vector3d::Zero();
  std::shared_ptr<const robot::RobotModel> robot_;
  std::unique_ptr<collision::CollisionWorld> world_;
  std::unique_ptr<ToolCollision> tool_;
  std::vector<std::string> rejections_;
  std::function<void(LogLevel, const std::string&)> log_;
};

}  // namespace pdk::plugins::gripper
