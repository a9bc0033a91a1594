#include "engine/robot/urdf_loader.hpp"

#include <array>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "engine/cell/cell.hpp"

namespace fs = std::filesystem;

namespace pdk::robot {

namespace {

/// Collects urdfdom's console messages so a parse error reaches the user in the Error.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (!messages.empty()) messages += "; ";
    messages += text;
  }
  std::string messages;
};

Pose toPose(const urdf::Pose& p) {
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                      .normalized()
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return pose;
}

Eigen::Vector3d toVector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

bool startsWith(const std::string& s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

/// Meshes read so far by one parse, keyed by file and scale, so visual and collision elements
/// naming the same file share one triangle soup.
using MeshCache = std::map<std::pair<std::string, std::array<double, 3>>,
                           std::shared_ptr<const geometry::TriangleSoup>>;

Result<Geometry> toGeometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                            const fs::path& urdfDir, const UrdfOptions& options,
                            const std::string& where, MeshCache& cache) {
  Geometry out;
  out.origin = toPose(origin);
  if (!g) return fail(ErrorCode::FormatError, where + " has no geometry");
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*g);
      out.type = GeometryType::Box;
      out.size = toVector(box.dim);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      out.type = GeometryType::Cylinder;
      out.radius = c.radius;
      out.length = c.length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      out.type = GeometryType::Sphere;
      out.radius = static_cast<const urdf::Sphere&>(*g).radius;
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      out.type = GeometryType::Mesh;
      out.meshUri = m.filename;
      out.scale = toVector(m.scale);
      auto file = resolveMeshUri(m.filename, urdfDir, options.packages);
      if (file)
        out.meshFile = *file;
      else if (options.requireMeshes)
        return fail(file.error().code, where + ": " + file.error().message);
      if (file && options.loadMeshes) {
        const auto key = std::make_pair(file->string(),
                                        std::array{out.scale.x(), out.scale.y(), out.scale.z()});
        if (auto it = cache.find(key); it != cache.end()) {
          out.mesh = it->second;
        } else {
          auto soup = geometry::loadTriangleMesh(*file, out.scale, where + " mesh '" + m.filename + "'");
          if (soup) {
            out.mesh = std::make_shared<const geometry::TriangleSoup>(std::move(*soup));
            cache.emplace(key, out.mesh);
          } else if (options.requireMeshes) {
            return std::unexpected(soup.error());
          }
        }
      }
      break;
    }
  }
  return out;
}

JointType toJointType(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return JointType::Revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::Continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::Prismatic;
    case urdf::Joint::FLOATING:
      return JointType::Floating;
    case urdf::Joint::PLANAR:
      return JointType::Planar;
    default:
      return JointType::Fixed;
  }
}

std::vector<fs::path> splitPathList(const char* value) {
  std::vector<fs::path> out;
  if (!value) return out;
  std::stringstream stream(value);
  std::string item;
  while (std::getline(stream, item, ':'))
    if (!item.empty()) out.emplace_back(item);
  return out;
}

}  // namespace

Result<fs::path> resolveMeshUri(const std::string& uri, const fs::path& urdfDir,
                                const PackagePaths& packages) {
  std::vector<fs::path> tried;
  auto found = [&](const fs::path& candidate) {
    tried.push_back(candidate);
    std::error_code ec;
    return fs::is_regular_file(candidate, ec);
  };
  if (startsWith(uri, "package://")) {
    const std::string rest = uri.substr(10);
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0)
      return fail(ErrorCode::FormatError, "mesh name '" + uri + "' has no package folder");
    const std::string package = rest.substr(0, slash);
    const fs::path inside = rest.substr(slash + 1);
    if (auto it = packages.packages.find(package); it != packages.packages.end())
      if (found(it->second / inside)) return fs::absolute(it->second / inside);
    for (const auto& dir : packages.searchDirs)
      if (found(dir / package / inside)) return fs::absolute(dir / package / inside);
    // The URDF usually lives inside its own package: a folder named like the package above it.
    for (fs::path dir = fs::absolute(urdfDir); !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == package && found(dir / inside)) return dir / inside;
      if (found(dir / package / inside)) return dir / package / inside;
      if (dir == dir.parent_path()) break;
    }
    std::string list;
    for (const auto& t : tried) list += "\n  " + t.string();
    return fail(ErrorCode::NotFound, "mesh '" + uri + "' not found: package '" + package +
                                         "' is not in the package search paths; in a pipeline "
                                         "archive, put the folder '" + package +
                                         "/' inside it (models/" + package +
                                         "/...; the wizard's robot import does this); for a "
                                         "URDF on this machine, add the folder that contains '" +
                                         package + "/' to PDK_PACKAGE_PATH. Tried:" + list);
  }
  fs::path file;
  if (startsWith(uri, "file://")) {
    file = uri.substr(7);
  } else if (uri.find("://") != std::string::npos) {
    return fail(ErrorCode::Unsupported,
                "mesh '" + uri + "': only package://, file:// and plain paths are supported");
  } else {
    file = uri;
  }
  if (file.is_relative()) file = urdfDir / file;
  if (found(file)) return fs::absolute(file);
  return fail(ErrorCode::NotFound, "mesh '" + uri + "' not found at " + file.string());
}

Result<RobotDescription> parseUrdf(const std::string& xml, const fs::path& urdfDir,
                                   const UrdfOptions& options) {
  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  {
    // console_bridge's handler is process-global.
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.messages += e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    messages = std::move(handler.messages);
  }
  if (!model)
    return fail(ErrorCode::FormatError,
                "not a valid URDF" + (messages.empty() ? std::string() : ": " + messages));

  RobotDescription out;
  out.name = model->getName();
  MeshCache meshes;
  // Links and joints in depth-first tree order from the root, parents before children.
  std::vector<urdf::LinkConstSharedPtr> open{model->getRoot()};
  while (!open.empty()) {
    auto link = open.back();
    open.pop_back();
    if (!link) continue;
    Link l;
    l.name = link->name;
    for (const auto& v : link->visual_array) {
      if (!v) continue;
      auto g =
          toGeometry(v->geometry, v->origin, urdfDir, options, "visual of link '" + l.name + "'", meshes);
      if (!g) return std::unexpected(g.error());
      if (v->material)
        g->rgba = Eigen::Vector4d(v->material->color.r, v->material->color.g, v->material->color.b,
                                  v->material->color.a);
      l.visuals.push_back(std::move(*g));
    }
    for (const auto& c : link->collision_array) {
      if (!c) continue;
      auto g = toGeometry(c->geometry, c->origin, urdfDir, options,
                          "collision of link '" + l.name + "'", meshes);
      if (!g) return std::unexpected(g.error());
      l.collisions.push_back(std::move(*g));
    }
    out.links.push_back(std::move(l));
    for (auto it = link->child_joints.rbegin(); it != link->child_joints.rend(); ++it) {
      const auto& j = **it;
      Joint joint;
      joint.name = j.name;
      joint.type = toJointType(j.type);
      joint.parent = j.parent_link_name;
      joint.child = j.child_link_name;
      joint.origin = toPose(j.parent_to_joint_origin_transform);
      joint.axis = toVector(j.axis);
      auto& lim = joint.limits;
      if (joint.type == JointType::Continuous || joint.type == JointType::Fixed ||
          joint.type == JointType::Floating || joint.type == JointType::Planar) {
        lim.hasPositionLimits = false;
      } else if (j.limits) {
        lim.lower = j.limits->lower;
        lim.upper = j.limits->upper;
      }
      if (j.limits) {
        lim.velocity = j.limits->velocity;
        lim.effort = j.limits->effort;
      }
      if (lim.velocity <= 0) lim.velocity = options.defaultVelocity;
      auto acc = options.accelerationLimits.find(joint.name);
      lim.acceleration = acc != options.accelerationLimits.end()
                             ? acc->second
                             : options.defaultAccelerationFactor * lim.velocity;
      out.joints.push_back(std::move(joint));
    }
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it)
      open.push_back(*it);
  }
  return out;
}

Result<RobotDescription> readUrdf(const fs::path& file, const UrdfOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(ErrorCode::NotFound, "cannot open URDF file " + file.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  auto description = parseUrdf(buffer.str(), file.parent_path(), options);
  if (!description)
    return fail(description.error().code, file.string() + ": " + description.error().message);
  return description;
}

Result<std::shared_ptr<RobotModel>> loadUrdf(const fs::path& file, const ModelOptions& model,
                                             const UrdfOptions& options) {
  auto description = readUrdf(file, options);
  if (!description) return std::unexpected(description.error());
  auto built = RobotModel::create(std::move(*description), model);
  if (!built) return fail(built.error().code, file.string() + ": " + built.error().message);
  return built;
}

std::vector<fs::path> packageSearchDirsFromEnvironment() {
  auto dirs = splitPathList(std::getenv("PDK_PACKAGE_PATH"));
  for (auto& d : splitPathList(std::getenv("ROS_PACKAGE_PATH"))) dirs.push_back(std::move(d));
  return dirs;
}

Result<std::shared_ptr<RobotModel>> loadRobotModel(const cell::Cell& cell, const fs::path& dataDir,
                                                   const PackagePaths& packages) {
  if (cell.robot.urdf.empty())
    return fail(ErrorCode::NotFound, "the cell has no robot: cell.robot.urdf is empty");
  const fs::path file = dataDir / cell.robot.urdf;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    return fail(ErrorCode::NotFound, "robot URDF '" + cell.robot.urdf + "' not found at " +
                                         file.string() + "; check cell.robot.urdf");
  UrdfOptions options;
  options.packages = packages;
  for (const auto& dir : cell.robot.packagePaths) {
    const fs::path path(dir);
    options.packages.searchDirs.push_back(path.is_absolute() ? path : dataDir / path);
  }
  options.packages.searchDirs.push_back(dataDir);
  options.packages.searchDirs.push_back(dataDir / "models");
  for (auto& d : packageSearchDirsFromEnvironment()) options.packages.searchDirs.push_back(d);
  ModelOptions model;
  model.baseLink = cell.robot.baseLink;
  model.tipLink = cell.robot.tipLink;
  model.worldFromBase = cell.robot.basePose;
  model.flangeFromTcp = cell.tool.flangeFromTcp;
  return loadUrdf(file, model, options);
}

}  // namespace pdk::robot
