#include "plugins/grasping_gripper/gripper_grasping.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>

#include "engine/collision/collision_world.hpp"
#include "engine/core/text.hpp"
#include "engine/geometry/part_geometry.hpp"
#include "engine/grasping/grasp_candidates.hpp"
#include "engine/grasping/scene_cloud.hpp"
#include "engine/robot/robot_model.hpp"

namespace pdk::plugins::gripper {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Pose alongApproach(const Pose& tcp, double distance) {
  Pose shift = Pose::Identity();
  shift.translation() = Eigen::Vector3d(0, 0, -distance);
  return tcp * shift;
}

/// Why the candidates of one grasp point were rejected, grouped by check: "5x the cup's rim is
/// not sealed ... (20% ...); 3x no inverse-kinematics solution ...". A rejection's kind is its
/// text without numbers and without the detail in parentheses; the first message of each kind is
/// kept as its example.
class RejectionTally {
 public:
  void add(const std::string& why) {
    std::string kind;
    int depth = 0;
    for (const char c : why) {
      if (c == '(') ++depth;
      if (depth == 0 && !std::isdigit(static_cast<unsigned char>(c))) kind += c;
      if (c == ')' && depth > 0) --depth;
    }
    auto [it, inserted] = kinds_.try_emplace(kind, Kind{why, 0, kinds_.size()});
    ++it->second.count;
    ++total_;
  }
  bool empty() const { return total_ == 0; }
  std::string summary() const {
    std::vector<const Kind*> sorted;
    for (const auto& [key, kind] : kinds_) sorted.push_back(&kind);
    std::sort(sorted.begin(), sorted.end(), [](const Kind* a, const Kind* b) {
      return a->count != b->count ? a->count > b->count : a->order < b->order;
    });
    if (total_ == 1) return sorted.front()->example;
    std::string out = std::to_string(total_) + " candidates rejected: ";
    for (std::size_t i = 0; i < sorted.size(); ++i)
      out += (i ? "; " : "") + std::to_string(sorted[i]->count) + "x " + sorted[i]->example;
    return out;
  }

 private:
  struct Kind {
    std::string example;
    std::size_t count = 0;
    std::size_t order = 0;
  };
  std::map<std::string, Kind> kinds_;
  std::size_t total_ = 0;
};

}  // namespace

GripperGrasping::GripperGrasping() = default;
GripperGrasping::~GripperGrasping() = default;

double GripperGrasping::maxToolTilt() const { return std::numbers::pi; }

std::vector<params::Descriptor> GripperGrasping::commonSchema() {
  using namespace params;
  return {
      choice("strategy", grasping::pickOrderNames())
          .withLabel("Pick order")
          .defaults("highest_first")
          .withDoc("Which part to pick first: the highest in the pile, the best localization "
                   "score, the least occluded, the closest to the bin centre, or the most "
                   "upright approach."),
      real("max_approach_tilt")
          .withLabel("Maximum approach tilt")
          .withUnit("deg")
          .range(0, 90)
          .defaults(45.0)
          .withDoc("Largest angle between the approach and the vertical after "
                   "using the grasp point's tilt tolerance. A grasp point is turned towards "
                   "the vertical by at most its tilt tolerance and at most the angle the tool "
                   "holds at (a cup's seal angle), so a part tilted more than this limit plus "
                   "that angle has no grasp from that point."),
      real("wall_padding")
          .withLabel("Bin padding")
          .withUnit("mm")
          .range(0, 100)
          .defaults(5.0)
          .withDoc("Safety distance between the tool and the bin walls and floor."),
      real("min_score").withLabel("Minimum localization score").range(0, 1).defaults(0.0),
      real("octree_resolution")
          .withLabel("Scene voxel size")
          .withUnit("mm")
          .range(1, 50)
          .defaults(4.0)
          .isAdvanced()
          .withDoc("Voxel edge of the scene cloud's octree that the tool is checked against."),
      integer("max_scene_contacts")
          .withLabel("Scene contacts allowed")
          .range(0, 100000)
          .defaults(4)
          .isAdvanced()
          .withDoc("Contacts between the tool's path and scene voxels of neighbouring parts "
                   "tolerated before a grasp is refused (sensor noise leaves a few)."),
      boolean("check_ik")
          .withLabel("Check reachability")
          .defaults(true)
          .withDoc("Keep only grasps whose pick and pre-pick poses have an inverse-kinematics "
                   "solution within the joint limits."),
      integer("ik_restarts")
          .withLabel("IK restarts")
          .range(0, 100)
          .defaults(4)
          .isAdvanced()
          .withDoc("Random seeds tried when the inverse kinematics from the current joints "
                   "does not converge."),
      boolean("check_robot")
          .withLabel("Check the whole robot")
          .defaults(true)
          .withDoc("Also check the robot's links and tool at pick and pre-pick against the "
                   "cell and the scene cloud."),
      integer("max_grasps_per_part")
          .withLabel("Grasps per part")
          .range(1, 100)
          .defaults(4)
          .withDoc("Feasible grasps kept per part: alternatives for the planner."),
      integer("symmetry_steps")
          .withLabel("Symmetry steps")
          .range(1, 72)
          .defaults(8)
          .isAdvanced()
          .withDoc("Turns tried about the axis of a rotationally symmetric part."),
  };
}

Status GripperGrasping::configureCommon(const nlohmann::json& p, const ServiceContext& context,
                                        const std::string& who) {
  if (!context.cell)
    return fail(ErrorCode::InvalidInput, who + " needs the cell (grasp points, tool, bin, part)");
  cell_ = *context.cell;
  log_ = context.log;
  if (cell_.part.graspPoints.empty())
    return fail(ErrorCode::InvalidInput,
                "the part has no grasp points (cell.part.grasp_points); add them in the wizard's "
                "grasp step");
  if (cell_.part.mesh.empty())
    return fail(ErrorCode::InvalidInput,
                who + " needs the part's CAD model (cell.part.mesh) to fit the tool to it");
  auto mesh = geometry::loadTriangleMesh(context.resolve(cell_.part.mesh), cell_.part.meshScale,
                                         "cell.part.mesh");
  if (!mesh) return std::unexpected(mesh.error());
  partMesh_ = std::move(*mesh);
  const auto box = geometry::boundingBox(partMesh_.vertices);
  partBoxCentre_ = box.center();
  partBoxSize_ = box.sizes();

  const auto order = grasping::pickOrderFromString(p.at("strategy").get<std::string>());
  if (!order)
    return fail(ErrorCode::InvalidParameter,
                "strategy: '" + p.at("strategy").get<std::string>() + "' is not a pick order");
  order_ = *order;
  maxApproachTilt_ = p.at("max_approach_tilt").get<double>() * kDeg;
  wallPadding_ = p.at("wall_padding").get<double>() * 1e-3;
  minScore_ = p.at("min_score").get<double>();
  octreeResolution_ = p.at("octree_resolution").get<double>() * 1e-3;
  maxSceneContacts_ = p.at("max_scene_contacts").get<std::size_t>();
  checkIk_ = p.at("check_ik").get<bool>();
  ikRestarts_ = p.at("ik_restarts").get<int>();
  checkRobot_ = p.at("check_robot").get<bool>();
  maxGraspsPerPart_ = p.at("max_grasps_per_part").get<std::size_t>();
  symmetrySteps_ = p.at("symmetry_steps").get<int>();
  toolLength_ = std::max(cell_.tool.flangeFromTcp.translation().norm(), 1e-3);

  robot_ = context.robot;
  if ((checkIk_ || checkRobot_) && !robot_)
    return fail(ErrorCode::InvalidInput,
                who +
                    " checks reachability but the cell has no robot model (cell.robot.urdf); "
                    "add the robot or set check_ik and check_robot to false");
  world_.reset();
  if (checkRobot_) {
    collision::WorldOptions options;
    options.selfCollision = false;
    options.selfCollisionSamples = 0;
    options.toolAsCylinder = cell_.tool.mesh.empty();
    options.octreeResolution = octreeResolution_;
    auto world = collision::CollisionWorld::build(cell_, context.dataDir, robot_, options);
    if (!world)
      return fail(world.error().code, who +
                                          ": the robot check needs the cell's collision "
                                          "model: " +
                                          world.error().message);
    world_ = std::make_unique<collision::CollisionWorld>(std::move(*world));
  }
  tool_ = std::make_unique<ToolCollision>(cell_.bin);
  tool_->setPartMesh(partMesh_.vertices, partMesh_.triangles);
  return {};
}

GripperGrasping::PartAtRest GripperGrasping::partAtRest(const ObjectPose& object) const {
  PartAtRest rest;
  // The part being picked is not an obstacle: its own voxels are those within its bounding box,
  // grown by a voxel's diagonal. A contact lies anywhere in an occupied voxel, and a voxel
  // holding a point of the part's surface reaches up to that far from it: with less, the voxels
  // of a tilted crown poke into the cup just above the face and the part blocks its own grasp.
  // The same box is left out of the robot check's scene and of the planner's.
  rest.ownVoxelsBox = object.pose;
  rest.ownVoxelsBox.translation() = object.pose * partBoxCentre_;
  rest.ownVoxelsSize =
      partBoxSize_ + Eigen::Vector3d::Constant(2 * std::sqrt(3.0) * octreeResolution_);
  rest.wallsTouched = tool_->partNearBin(object.pose, 0.0);
  return rest;
}

std::optional<std::string> GripperGrasping::checkCandidate(const ObjectPose& object,
                                                           const PartAtRest& rest,
                                                           const Pose& tcp, int pointIndex,
                                                           const std::vector<double>& seed,
                                                           std::vector<double>& qPick) {
  const auto& point = cell_.part.graspPoints[static_cast<std::size_t>(pointIndex)];
  const ToolFit fit = fitTool(object.pose.inverse() * tcp, pointIndex);
  if (fit.rejection) return fit.rejection;

  for (const auto& shape : fit.shapes) {
    const ToolShape swept = sweptAlongApproach(shape, point.approachDistance, wallPadding_);
    if (auto wall = tool_->hitsBin(swept, tcp))
      return "the " + shape.name + " would hit the " + *wall;
  }
  // The part goes back out along the approach (post-pick): it must not be driven into the bin.
  // Checked as the planner checks that straight retreat: without padding, and leaving out the
  // walls the part already touches at rest (what touches at the start of a motion may).
  const Pose tcpFromPart = tcp.inverse() * object.pose;
  const auto& atRest = rest.wallsTouched;
  for (const double share : {0.5, 1.0}) {
    const Pose lifted = alongApproach(tcp, share * point.approachDistance) * tcpFromPart;
    for (const auto& wall : tool_->partNearBin(lifted, 0.0))
      if (std::find(atRest.begin(), atRest.end(), wall) == atRest.end())
        return "the part would hit the " + wall + " as the tool lifts it out along the approach";
  }
  if (tool_->hasScene()) {
    for (const auto& shape : fit.shapes) {
      const ToolShape swept = sweptAlongApproach(shape, point.approachDistance, 0.0);
      const auto contacts = tool_->sceneContacts(swept, tcp, rest.ownVoxelsBox,
                                                 rest.ownVoxelsSize, maxSceneContacts_ + 1);
      if (contacts > maxSceneContacts_)
        return "the " + shape.name + " would hit a neighbouring part (more than " +
               std::to_string(maxSceneContacts_) + " scene voxels in its path, max_scene_contacts)";
    }
  }
  if (!checkIk_ && !checkRobot_) return std::nullopt;

  robot::IkOptions ik;
  ik.randomRestarts = ikRestarts_;
  auto pick = robot_->inverseKinematics(tcp, seed, ik);
  if (!pick) return "no inverse-kinematics solution at the pick pose";
  auto prePick = robot_->inverseKinematics(alongApproach(tcp, point.approachDistance), *pick, ik);
  if (!prePick) return "no inverse-kinematics solution at the pre-pick pose";
  if (world_) {
    for (const auto* q : {&*pick, &*prePick})
      if (auto hit = world_->firstCollision(*q, std::nullopt))
        return std::string(q == &*pick ? "at pick" : "at pre-pick") +
               " the robot collides: " + hit->describe();
  }
  qPick = *pick;
  return std::nullopt;
}

void GripperGrasping::graspsFor(const ObjectPose& object, const PointCloud* worldCloud,
                                std::vector<grasping::PickCandidate>& out,
                                const std::vector<double>& seed, std::stop_token stop) {
  const PartAtRest rest = partAtRest(object);
  // A neighbour just outside the part's own box is an obstacle to the robot too.
  if (world_ && worldCloud)
    world_->setSceneCloud(worldCloud, rest.ownVoxelsBox, rest.ownVoxelsSize);
  const double partTop = partBoxCentre_.z() + partBoxSize_.z() / 2;
  const double occlusion = grasping::occlusionOf(object, worldCloud, cell_.bin,
                                                 partBoxSize_.head<2>().norm() / 2, partTop + 0.01);
  const auto partPoses =
      grasping::symmetricPartPoses(object.pose, cell_.part.symmetry, symmetrySteps_);
  std::size_t found = 0;
  for (int i = 0; i < static_cast<int>(cell_.part.graspPoints.size()); ++i) {
    // Tilting the tool further off the surface than it can hold only yields rejected candidates.
    cell::GraspPoint point = cell_.part.graspPoints[static_cast<std::size_t>(i)];
    point.tiltTolerance = std::min(point.tiltTolerance, maxToolTilt());
    RejectionTally rejected;
    std::size_t foundHere = 0;
    int variant = 0;
    for (const auto& partPose : partPoses) {
      const Pose onPart = partPose * point.pose;
      const std::size_t foundBefore = found;
      // The most upright approach first; where the tool cannot sit on the part that tilted
      // (a cup does not seal far off the surface normal), the least tilt the robot needs.
      for (const double correction :
           grasping::tiltCorrections(onPart, point, cell_.bin, maxApproachTilt_)) {
        if (found > foundBefore) break;  // the more upright correction fits
        double tilt = 0;
        auto upright = grasping::uprightGraspPose(onPart, point, cell_.bin, maxApproachTilt_, tilt,
                                                  correction);
        if (auto* why = std::get_if<std::string>(&upright)) {
          rejected.add(*why);
          continue;
        }
        for (const auto& leaned : grasping::leanedVariants(std::get<Pose>(upright), onPart, point,
                                                           cell_.bin, maxApproachTilt_)) {
          for (const auto& tcp : grasping::wristTurnVariants(leaned.tcp, point, cell_.bin)) {
            if (found >= maxGraspsPerPart_ || stop.stop_requested()) break;
            std::vector<double> q;
            if (auto why = checkCandidate(object, rest, tcp, i, seed, q)) {
              rejected.add(*why);
              ++variant;
              continue;
            }
            grasping::PickCandidate c;
            c.grasp.objectId = object.id;
            c.grasp.graspPointIndex = i;
            c.grasp.tcpPose = tcp;
            c.grasp.partInTcp = tcp.inverse() * object.pose;
            c.grasp.approachDistance = point.approachDistance;
            c.partScore = object.score;
            c.occlusion = occlusion;
            c.tilt = leaned.tilt;
            c.priority = point.priority;
            c.variant = variant++;
            out.push_back(c);
            ++found;
            ++foundHere;
          }
        }
      }
    }
    if (foundHere == 0)
      rejections_.push_back(
          "part " + std::to_string(object.id) + ", grasp point " + std::to_string(i) + ": " +
          (rejected.empty() ? std::string("enough grasps found before it") : rejected.summary()));
  }
}

Result<std::vector<Grasp>> GripperGrasping::computeGrasps(const GraspRequest& request,
                                                          std::stop_token stop) {
  rejections_.clear();
  if (!tool_) return fail(ErrorCode::InvalidInput, "computeGrasps called before configure");
  std::optional<PointCloud> worldCloud;
  if (request.frame && !request.frame->cloud.empty())
    worldCloud = grasping::worldCloud(*request.frame, 1);
  tool_->setScene(worldCloud ? *worldCloud : PointCloud{}, octreeResolution_);

  std::vector<double> seed;
  if (robot_) {
    if (request.robotState.positions.size() == robot_->dof())
      seed = request.robotState.positions;
    else if (cell_.homeJoints.size() == robot_->dof())
      seed = cell_.homeJoints;
    else
      seed.assign(robot_->dof(), 0.0);
  }
  std::vector<grasping::PickCandidate> candidates;
  for (const auto& object : request.objects) {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "grasp computation stopped");
    if (request.avoidObjectIds.contains(object.id)) {
      rejections_.push_back("part " + std::to_string(object.id) +
                            ": on the avoid list (failed before)");
      continue;
    }
    if (object.score < minScore_) {
      rejections_.push_back(
          "part " + std::to_string(object.id) +
          formatText(": localization score %.2f below min_score %.2f", object.score, minScore_));
      continue;
    }
    graspsFor(object, worldCloud ? &*worldCloud : nullptr, candidates, seed, stop);
  }
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "grasp computation stopped");
  if (world_) world_->setSceneCloud(nullptr);
  if (log_) {
    for (const auto& why : rejections_) log_(LogLevel::Debug, "grasp rejected: " + why);
    // No grasp at all: say why at warning level, so the cycle's outcome names it.
    if (candidates.empty() && !rejections_.empty()) {
      std::string summary;
      for (std::size_t i = 0; i < std::min<std::size_t>(rejections_.size(), 2); ++i)
        summary += (i ? "; " : "") + rejections_[i];
      if (rejections_.size() > 2)
        summary += formatText(" (and %zu more; -v lists them)", rejections_.size() - 2);
      log_(LogLevel::Warning, formatText("no grasp for the %zu part(s) found: ",
                                         request.objects.size()) + summary);
    }
  }
  return grasping::orderGrasps(order_, std::move(candidates), cell_.bin);
}

}  // namespace pdk::plugins::gripper
