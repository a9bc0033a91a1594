#include "plugins/planning_interpolation/collision_world.hpp"

#include <map>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "engine/geometry/mesh_loader.hpp"

namespace fs = std::filesystem;

namespace pdk::plugins {

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;
using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

/// Meshes read once per file and scale.
class MeshCache {
 public:
  Result<Geometry> load(const fs::path& file, const Eigen::Vector3d& scale,
                        const std::string& what) {
    const auto key =
        std::make_pair(file.string(), std::make_tuple(scale.x(), scale.y(), scale.z()));
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    auto soup = geometry::loadTriangleMesh(file, scale, what);
    if (!soup) return std::unexpected(soup.error());
    std::vector<fcl::Vector3d> points(soup->vertices.begin(), soup->vertices.end());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(soup->triangles.size());
    for (const auto& t : soup->triangles) triangles.emplace_back(t[0], t[1], t[2]);
    auto mesh = std::make_shared<Mesh>();
    mesh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
    mesh->addSubModel(points, triangles);
    mesh->endModel();
    mesh->computeLocalAABB();
    cache_[key] = mesh;
    return Geometry(mesh);
  }

 private:
  std::map<std::pair<std::string, std::tuple<double, double, double>>, Geometry> cache_;
};

Geometry boxOf(const Eigen::Vector3d& size) {
  return std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
}

}  // namespace

struct CollisionWorld::Data {
  /// Where a body is attached.
  enum class Frame { Link, Tcp };
  struct Body {
    std::string name;
    Frame frame = Frame::Link;
    int link = -1;
    Pose offset = Pose::Identity();  ///< body in the link (or attached part) frame
    bool attachedPart = false;
    std::unique_ptr<fcl::CollisionObjectd> object;
  };
  struct Obstacle {
    std::string name;
    std::unique_ptr<fcl::CollisionObjectd> object;
  };
  std::shared_ptr<const robot::RobotModel> robot;
  std::vector<Body> bodies;
  std::vector<Obstacle> obstacles;
  std::size_t attachedIndex = static_cast<std::size_t>(-1);
  int tip = -1;

  void addObstacle(std::string name, Geometry geometry, const Pose& pose) {
    auto object = std::make_unique<fcl::CollisionObjectd>(geometry, pose);
    object->computeAABB();
    obstacles.push_back({std::move(name), std::move(object)});
  }
  void addBody(std::string name, Frame frame, int link, Geometry geometry, const Pose& offset,
               bool attached = false) {
    bodies.push_back({std::move(name), frame, link, offset, attached,
                      std::make_unique<fcl::CollisionObjectd>(geometry)});
  }
};

CollisionWorld::CollisionWorld() = default;
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

Result<CollisionWorld> CollisionWorld::build(const cell::Cell& cell, const fs::path& dataDir,
                                             std::shared_ptr<const robot::RobotModel> robot,
                                             const CollisionWorldOptions& options) {
  if (!robot) return fail(ErrorCode::InvalidInput, "the collision world needs a robot model");
  CollisionWorld world;
  world.data_ = std::make_unique<Data>();
  auto& d = *world.data_;
  d.robot = robot;
  d.tip = robot->linkIndex(robot->tipLink());
  MeshCache meshes;

  // The bin: floor and four walls around the inner box, in the bin frame (inner floor centre).
  const auto& bin = cell.bin;
  const double m = options.margin;
  const double L = bin.innerSize.x(), W = bin.innerSize.y(), H = bin.innerSize.z();
  const double w = bin.wallThickness, f = bin.floorThickness;
  auto binBox = [&](const char* name, Eigen::Vector3d size, Eigen::Vector3d centre) {
    Pose p = Pose::Identity();
    p.translation() = centre;
    d.addObstacle(name, boxOf(size + Eigen::Vector3d::Constant(2 * m)), bin.pose * p);
  };
  binBox("bin floor", {L + 2 * w, W + 2 * w, f}, {0, 0, -0.5 * f});
  binBox("bin wall +x", {w, W + 2 * w, H + f}, {0.5 * (L + w), 0, 0.5 * (H - f)});
  binBox("bin wall -x", {w, W + 2 * w, H + f}, {-0.5 * (L + w), 0, 0.5 * (H - f)});
  binBox("bin wall +y", {L, w, H + f}, {0, 0.5 * (W + w), 0.5 * (H - f)});
  binBox("bin wall -y", {L, w, H + f}, {0, -0.5 * (W + w), 0.5 * (H - f)});
  if (options.checkFloor) {
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(0, 0, -0.5 + m);
    d.addObstacle("floor", boxOf({40, 40, 1}), p);
  }
  for (const auto& placement : cell.environment) {
    auto mesh = meshes.load(dataDir / placement.mesh, Eigen::Vector3d::Constant(placement.scale),
                            "cell.environment '" + placement.name + "'");
    if (!mesh) return std::unexpected(mesh.error());
    d.addObstacle(placement.name.empty() ? placement.mesh : placement.name, *mesh, placement.pose);
  }

  // Robot links that move, with their collision geometry.
  if (options.checkRobotLinks) {
    const auto& links = robot->links();
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (!robot->linkMoves(static_cast<int>(i))) continue;
      for (const auto& g : links[i].collisions) {
        Geometry geometry;
        switch (g.type) {
          case robot::GeometryType::Box:
            geometry = boxOf(g.size);
            break;
          case robot::GeometryType::Cylinder:
            geometry = std::make_shared<fcl::Cylinderd>(g.radius, g.length);
            break;
          case robot::GeometryType::Sphere:
            geometry = std::make_shared<fcl::Sphered>(g.radius);
            break;
          case robot::GeometryType::Mesh: {
            if (g.meshFile.empty()) continue;
            auto mesh =
                meshes.load(g.meshFile, g.scale, "collision mesh of link '" + links[i].name + "'");
            if (!mesh) return std::unexpected(mesh.error());
            geometry = *mesh;
            break;
          }
        }
        d.addBody(links[i].name, Data::Frame::Link, static_cast<int>(i), geometry, g.origin);
      }
    }
  }

  // The tool on the flange.
  const auto& tool = cell.tool;
  if (!tool.mesh.empty() && !options.toolAsCylinder) {
    auto mesh = meshes.load(dataDir / tool.mesh, Eigen::Vector3d::Constant(tool.meshScale),
                            "cell.tool.mesh");
    if (!mesh) return std::unexpected(mesh.error());
    d.addBody("tool", Data::Frame::Link, d.tip, *mesh, Pose::Identity());
  } else {
    const Eigen::Vector3d tcp = tool.flangeFromTcp.translation();
    const double length = tcp.norm();
    if (length > 1e-6) {
      Pose offset = Pose::Identity();
      offset.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), tcp / length)
                            .toRotationMatrix();
      offset.translation() = 0.5 * tcp;
      d.addBody("tool", Data::Frame::Link, d.tip,
                std::make_shared<fcl::Cylinderd>(std::max(tool.contactRadius, 0.005), length),
                offset);
    }
  }

  // The part, when one is carried.
  if (!cell.part.mesh.empty()) {
    auto mesh = meshes.load(dataDir / cell.part.mesh,
                            Eigen::Vector3d::Constant(cell.part.meshScale), "cell.part.mesh");
    if (!mesh) return std::unexpected(mesh.error());
    d.attachedIndex = d.bodies.size();
    d.addBody("attached part", Data::Frame::Tcp, d.tip, *mesh, Pose::Identity(), true);
  }
  return world;
}

std::vector<CollisionPair> CollisionWorld::query(const std::vector<double>& q,
                                                 const std::optional<Pose>& tcpFromPart,
                                                 const std::set<CollisionPair>* allowed,
                                                 bool firstOnly) const {
  std::vector<CollisionPair> found;
  auto& d = *data_;
  auto poses = d.robot->linkPoses(q);
  if (!poses) return found;
  const Pose worldFromTcp = (*poses)[static_cast<std::size_t>(d.tip)] * d.robot->flangeFromTcp();
  fcl::CollisionRequestd request;
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    auto& body = d.bodies[b];
    if (body.attachedPart && !tcpFromPart) continue;
    const Pose pose = body.frame == Data::Frame::Tcp
                          ? Pose(worldFromTcp * *tcpFromPart * body.offset)
                          : Pose((*poses)[static_cast<std::size_t>(body.link)] * body.offset);
    body.object->setTransform(pose);
    body.object->computeAABB();
    for (std::size_t o = 0; o < d.obstacles.size(); ++o) {
      const auto& obstacle = d.obstacles[o];
      if (!body.object->getAABB().overlap(obstacle.object->getAABB())) continue;
      CollisionPair pair{body.name, obstacle.name, b, o};
      if (allowed && allowed->contains(pair)) continue;
      fcl::CollisionResultd result;
      fcl::collide(body.object.get(), obstacle.object.get(), request, result);
      if (!result.isCollision()) continue;
      found.push_back(std::move(pair));
      if (firstOnly) return found;
    }
  }
  return found;
}

std::optional<CollisionPair> CollisionWorld::firstCollision(
    const std::vector<double>& q, const std::optional<Pose>& tcpFromPart,
    const std::set<CollisionPair>& allowed) const {
  auto found = query(q, tcpFromPart, &allowed, true);
  if (found.empty()) return std::nullopt;
  return found.front();
}

std::vector<CollisionPair> CollisionWorld::allCollisions(
    const std::vector<double>& q, const std::optional<Pose>& tcpFromPart) const {
  return query(q, tcpFromPart, nullptr, false);
}

std::size_t CollisionWorld::attachedPartBody() const { return data_->attachedIndex; }
std::size_t CollisionWorld::bodyCount() const { return data_->bodies.size(); }
std::size_t CollisionWorld::obstacleCount() const { return data_->obstacles.size(); }

}  // namespace pdk::plugins
