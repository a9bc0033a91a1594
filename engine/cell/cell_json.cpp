#include "engine/cell/cell_json.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/json_io.hpp"

namespace pdk::cell {

using json_io::Json;
using json_io::Reader;
using json_io::toJson;

std::string_view toString(ToolKind kind) {
  switch (kind) {
    case ToolKind::Vacuum: return "vacuum";
    case ToolKind::Magnet: return "magnet";
    case ToolKind::ParallelJaw: return "parallel_jaw";
  }
  return "vacuum";
}

std::string_view toString(Mounting mounting) {
  switch (mounting) {
    case Mounting::Custom: return "custom";
    case Mounting::Floor: return "floor";
    case Mounting::Ceiling: return "ceiling";
    case Mounting::Wall: return "wall";
  }
  return "custom";
}

namespace {

constexpr double kMountingToleranceDeg = 5.0;

Mounting mountingFrom(Reader r) {
  const auto s = r.string("custom");
  for (auto m : {Mounting::Custom, Mounting::Floor, Mounting::Ceiling, Mounting::Wall})
    if (toString(m) == s) return m;
  r.error("'" + s + "' is not one of: custom, floor, ceiling, wall");
  return Mounting::Custom;
}

/// Checks that the base pose fits the declared mounting, within a few degrees.
void checkMounting(Reader r, Mounting mounting, const Pose& basePose) {
  const double up = basePose.linear().col(2).dot(Eigen::Vector3d::UnitZ());
  const double angle = std::acos(std::clamp(up, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  const double tol = kMountingToleranceDeg;
  const std::string actual = " (base_pose's z axis is " +
                             std::to_string(static_cast<int>(std::round(angle))) +
                             " deg from world +Z)";
  if (mounting == Mounting::Floor && angle > tol)
    r.error("'floor' needs base_pose's z axis pointing up" + actual +
            "; fix base_pose.rpy or set mounting to 'custom'");
  else if (mounting == Mounting::Ceiling && angle < 180.0 - tol)
    r.error("'ceiling' needs base_pose's z axis pointing down" + actual +
            "; use rpy [3.14159, 0, yaw] or set mounting to 'custom'");
  else if (mounting == Mounting::Wall && std::abs(angle - 90.0) > tol)
    r.error("'wall' needs base_pose's z axis horizontal" + actual +
            "; use rpy [0, 1.5708, yaw] or set mounting to 'custom'");
}

/// A grasp point as "pose", or as "position" plus "approach" (TCP +Z in the part frame).
Pose graspPoseFrom(Reader g) {
  const bool hasPose = g.has("pose");
  const bool hasApproach = g.has("approach") || g.has("position");
  if (hasPose && hasApproach) {
    g.error("give either 'pose' or 'position' and 'approach', not both");
    return Pose::Identity();
  }
  if (hasPose) return g.at("pose").pose();
  if (!hasApproach) {
    g.error("needs 'pose', or 'position' and 'approach'");
    return Pose::Identity();
  }
  Pose pose = Pose::Identity();
  pose.translation() = g.at("position").vec3();
  auto approachReader = g.at("approach");
  const Eigen::Vector3d approach = approachReader.vec3(Eigen::Vector3d::UnitZ());
  if (approach.norm() < 1e-9) {
    approachReader.error("must not be the zero vector");
    return pose;
  }
  const Eigen::Vector3d z = approach.normalized();
  // The TCP x axis: the part's x axis made orthogonal to z (its y axis when x is along z).
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z * z.x();
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z * z.y();
  x.normalize();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  return pose;
}

ToolKind toolKindFrom(Reader r) {
  const auto s = r.string("vacuum");
  for (auto kind : {ToolKind::Vacuum, ToolKind::Magnet, ToolKind::ParallelJaw})
    if (toString(kind) == s) return kind;
  r.error("'" + s + "' is not one of: vacuum, magnet, parallel_jaw");
  return ToolKind::Vacuum;
}

CameraIntrinsics intrinsicsFrom(Reader r) {
  CameraIntrinsics k;
  k.width = static_cast<std::size_t>(r.at("width").integer(0));
  k.height = static_cast<std::size_t>(r.at("height").integer(0));
  k.fx = r.at("fx").positive();
  k.fy = r.at("fy").positive();
  k.cx = r.at("cx").number();
  k.cy = r.at("cy").number();
  if (k.width == 0 || k.height == 0) r.error("width and height must be positive");
  return k;
}

Json intrinsicsJson(const CameraIntrinsics& k) {
  return Json{{"width", k.width}, {"height", k.height}, {"fx", k.fx},
              {"fy", k.fy},       {"cx", k.cx},         {"cy", k.cy}};
}

}  // namespace

Result<Cell> cellFromJson(const Json& json) {
  Reader root(json, "");
  Cell c;
  c.name = root.optional("name").string("cell");

  for (auto e : root.optional("environment").elements()) {
    MeshPlacement m;
    m.name = e.optional("name").string();
    m.mesh = e.at("mesh").string();
    m.pose = e.optional("pose").pose();
    m.scale = e.optional("scale").positive(1.0);
    c.environment.push_back(m);
  }

  auto bin = root.at("bin");
  c.bin.pose = bin.optional("pose").pose();
  c.bin.innerSize = bin.at("inner_size").vec3();
  if ((c.bin.innerSize.array() <= 0).any()) bin.at("inner_size").error("every size must be > 0");
  c.bin.wallThickness = bin.optional("wall_thickness").positive(0.01);
  c.bin.floorThickness = bin.optional("floor_thickness").positive(0.01);

  auto robot = root.optional("robot");
  if (!robot.isNull()) {
    c.robot.urdf = robot.at("urdf").string();
    c.robot.baseLink = robot.optional("base_link").string();
    c.robot.tipLink = robot.at("tip_link").string();
    c.robot.basePose = robot.optional("base_pose").pose();
    c.robot.mounting = mountingFrom(robot.optional("mounting"));
    checkMounting(robot.optional("mounting"), c.robot.mounting, c.robot.basePose);
    for (auto dir : robot.optional("package_paths").elements()) {
      c.robot.packagePaths.push_back(dir.string());
      if (c.robot.packagePaths.back().empty()) dir.error("must be a folder name");
    }
  }

  auto tool = root.at("tool");
  c.tool.name = tool.optional("name").string("tool");
  c.tool.kind = toolKindFrom(tool.optional("kind"));
  c.tool.mesh = tool.optional("mesh").string();
  c.tool.meshScale = tool.optional("mesh_scale").positive(1.0);
  c.tool.flangeFromTcp = tool.optional("tcp").pose();
  c.tool.contactRadius = tool.optional("contact_radius").positive(0.02);
  c.tool.maxOpening = tool.optional("max_opening").positive(0.08);
  c.tool.fingerThickness = tool.optional("finger_thickness").positive(0.01);

  auto camera = root.at("camera");
  c.camera.model = camera.optional("model").string();
  c.camera.intrinsics = intrinsicsFrom(camera.at("intrinsics"));
  c.camera.worldFromCamera = camera.at("pose").pose();
  c.camera.projectorBaseline = camera.optional("projector_baseline").number(0.1);

  auto part = root.at("part");
  c.part.name = part.optional("name").string("part");
  c.part.mesh = part.at("mesh").string();
  c.part.meshScale = part.optional("mesh_scale").positive(0.001);
  c.part.massKg = part.optional("mass").positive(0.2);
  auto symmetry = part.optional("symmetry");
  c.part.symmetry.discreteOrder = symmetry.optional("discrete_order").integer(1);
  if (c.part.symmetry.discreteOrder < 1) symmetry.at("discrete_order").error("must be >= 1");
  c.part.symmetry.continuous = symmetry.optional("continuous").boolean(false);
  for (auto g : part.optional("grasp_points").elements()) {
    GraspPoint gp;
    gp.name = g.optional("name").string();
    gp.pose = graspPoseFrom(g);
    gp.approachDistance = g.optional("approach_distance").positive(0.08);
    gp.tiltTolerance = g.optional("tilt_tolerance").number(0);
    // Values rounded up in the file (3.1416 for pi) are accepted and clamped.
    if (gp.tiltTolerance < 0 || gp.tiltTolerance > std::numbers::pi / 2 + 1e-3)
      g.at("tilt_tolerance").error("must be within [0, pi/2] rad (0 to 90 deg)");
    gp.tiltTolerance = std::min(gp.tiltTolerance, std::numbers::pi / 2);
    gp.rotationTolerance = g.optional("rotation_tolerance").number(0);
    if (gp.rotationTolerance < 0 || gp.rotationTolerance > std::numbers::pi + 1e-3)
      g.at("rotation_tolerance").error("must be within [0, pi] rad (0 to 180 deg)");
    gp.rotationTolerance = std::min(gp.rotationTolerance, std::numbers::pi);
    gp.priority = g.optional("priority").integer(0);
    c.part.graspPoints.push_back(gp);
  }

  c.homeJoints = root.optional("home_joints").numbers();
  c.dropJoints = root.optional("drop_joints").numbers();
  auto frames = root.optional("frames");
  if (!frames.isNull()) {
    if (!frames.json().is_object()) frames.error("must be an object of named poses");
    else
      for (const auto& [key, value] : frames.json().items())
        c.frames[key] = frames.at(key).pose();
  }

  if (auto status = root.status(); !status) return std::unexpected(status.error());
  return c;
}

Json toJson(const Cell& c) {
  Json env = Json::array();
  for (const auto& m : c.environment)
    env.push_back({{"name", m.name}, {"mesh", m.mesh}, {"pose", toJson(m.pose)}, {"scale", m.scale}});
  Json grasps = Json::array();
  for (const auto& g : c.part.graspPoints)
    grasps.push_back({{"name", g.name},
                      {"pose", toJson(g.pose)},
                      {"approach_distance", g.approachDistance},
                      {"tilt_tolerance", g.tiltTolerance},
                      {"rotation_tolerance", g.rotationTolerance},
                      {"priority", g.priority}});
  Json frames = Json::object();
  for (const auto& [name, pose] : c.frames) frames[name] = toJson(pose);
  Json j{
      {"name", c.name},
      {"environment", env},
      {"bin",
       {{"pose", toJson(c.bin.pose)},
        {"inner_size", toJson(c.bin.innerSize)},
        {"wall_thickness", c.bin.wallThickness},
        {"floor_thickness", c.bin.floorThickness}}},
      {"tool",
       {{"name", c.tool.name},
        {"kind", std::string(toString(c.tool.kind))},
        {"mesh", c.tool.mesh},
        {"mesh_scale", c.tool.meshScale},
        {"tcp", toJson(c.tool.flangeFromTcp)},
        {"contact_radius", c.tool.contactRadius},
        {"max_opening", c.tool.maxOpening},
        {"finger_thickness", c.tool.fingerThickness}}},
      {"camera",
       {{"model", c.camera.model},
        {"intrinsics", intrinsicsJson(c.camera.intrinsics)},
        {"pose", toJson(c.camera.worldFromCamera)},
        {"projector_baseline", c.camera.projectorBaseline}}},
      {"part",
       {{"name", c.part.name},
        {"mesh", c.part.mesh},
        {"mesh_scale", c.part.meshScale},
        {"mass", c.part.massKg},
        {"symmetry",
         {{"discrete_order", c.part.symmetry.discreteOrder},
          {"continuous", c.part.symmetry.continuous}}},
        {"grasp_points", grasps}}},
      {"home_joints", c.homeJoints},
      {"drop_joints", c.dropJoints},
      {"frames", frames}};
  if (!c.robot.urdf.empty())
    j["robot"] = {{"urdf", c.robot.urdf},
                  {"base_link", c.robot.baseLink},
                  {"tip_link", c.robot.tipLink},
                  {"base_pose", toJson(c.robot.basePose)},
                  {"mounting", std::string(toString(c.robot.mounting))},
                  {"package_paths", c.robot.packagePaths}};
  return j;
}

std::vector<std::string> referencedFiles(const Cell& c) {
  std::vector<std::string> files;
  for (const auto& m : c.environment) files.push_back(m.mesh);
  if (!c.robot.urdf.empty()) files.push_back(c.robot.urdf);
  if (!c.tool.mesh.empty()) files.push_back(c.tool.mesh);
  if (!c.part.mesh.empty()) files.push_back(c.part.mesh);
  return files;
}

}  // namespace pdk::cell
