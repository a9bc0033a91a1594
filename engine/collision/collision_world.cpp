#include "engine/collision/collision_world.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <unordered_set>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>
#include <octomap/OcTree.h>

#include "engine/collision/self_collision_matrix.hpp"
#include "engine/geometry/mesh_loader.hpp"

namespace fs = std::filesystem;

namespace pdk::collision {

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;
using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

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

bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

/// Identity of a scene cloud: address, size and a hash of every coordinate's bits.
struct CloudStamp {
  const PointCloud* cloud = nullptr;
  std::size_t size = 0;
  std::uint64_t hash = 0;
  bool operator==(const CloudStamp&) const = default;
};

CloudStamp stampOf(const PointCloud* cloud) {
  CloudStamp s;
  s.cloud = cloud;
  if (!cloud) return s;
  s.size = cloud->points.size();
  std::uint64_t h = 1469598103934665603ULL;
  for (const auto& p : cloud->points)
    for (int i = 0; i < 3; ++i) h = (h ^ std::bit_cast<std::uint32_t>(p[i])) * 1099511628211ULL;
  s.hash = h;
  return s;
}

}  // namespace

struct CollisionWorld::Data {
  /// Where a body is attached.
  enum class Frame { Link, Tcp };
  struct Body {
    std::string name;
    Frame frame = Frame::Link;
    int link = -1;
    int group = -1;
    bool moves = true;
    Pose offset = Pose::Identity();  ///< body in the link (or attached part) frame
    bool attachedPart = false;
    std::unique_ptr<fcl::CollisionObjectd> object;
  };
  struct Obstacle {
    std::string name;
    std::unique_ptr<fcl::CollisionObjectd> object;
    /// m of padding checked by distance: meshes cannot be grown like the bin's boxes.
    double margin = 0;
    fcl::AABBd paddedBox;  ///< the object's box grown by the margin
  };
  std::shared_ptr<const robot::RobotModel> robot;
  WorldOptions options;
  std::vector<Body> bodies;
  std::vector<Obstacle> obstacles;
  std::vector<std::pair<std::size_t, std::size_t>> selfPairs;  ///< checked self pairs
  std::vector<AllowedPair> allowed;
  std::size_t attachedIndex = kNone;
  std::optional<Eigen::AlignedBox3d> partBox;  ///< the part mesh's box, part frame
  int tip = -1;

  // The scene cloud: its voxels, and the octree without the excluded ones.
  CloudStamp cloudStamp;
  std::vector<octomap::OcTreeKey> voxels;
  std::vector<std::size_t> excluded;  ///< indices into voxels left out of the octree
  std::shared_ptr<octomap::OcTree> octomap;
  std::unique_ptr<fcl::CollisionObjectd> octree;
  std::size_t octreeVoxels = 0;

  void addObstacle(std::string name, Geometry geometry, const Pose& pose, double margin = 0) {
    auto object = std::make_unique<fcl::CollisionObjectd>(geometry, pose);
    object->computeAABB();
    fcl::AABBd box = object->getAABB();
    box.expand(Eigen::Vector3d::Constant(margin));
    obstacles.push_back({std::move(name), std::move(object), margin, box});
  }
  /// Whether the posed `body` is within the obstacle's padding (touching included).
  bool withinPadding(const fcl::CollisionObjectd& body, const Obstacle& obstacle) const {
    if (!body.getAABB().overlap(obstacle.paddedBox)) return false;
    if (collide(body, *obstacle.object)) return true;
    if (obstacle.margin <= 0) return false;
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&body, obstacle.object.get(), request, result);
    return result.min_distance < obstacle.margin;
  }
  void addBody(std::string name, Frame frame, int link, int group, bool moves, Geometry geometry,
               const Pose& offset, bool attached = false) {
    bodies.push_back({std::move(name), frame, link, group, moves, offset, attached,
                      std::make_unique<fcl::CollisionObjectd>(geometry)});
  }
  /// Poses every body for `q`; false when FK fails.
  bool pose(const std::vector<double>& q, const std::optional<Pose>& tcpFromPart) const {
    auto poses = robot->linkPoses(q);
    if (!poses) return false;
    const Pose worldFromTcp = (*poses)[static_cast<std::size_t>(tip)] * robot->flangeFromTcp();
    for (const auto& body : bodies) {
      if (body.attachedPart && !tcpFromPart) continue;
      const Pose pose = body.frame == Frame::Tcp
                            ? Pose(worldFromTcp * *tcpFromPart * body.offset)
                            : Pose((*poses)[static_cast<std::size_t>(body.link)] * body.offset);
      body.object->setTransform(pose);
      body.object->computeAABB();
    }
    return true;
  }
  bool present(const Body& body, const std::optional<Pose>& tcpFromPart) const {
    return !body.attachedPart || tcpFromPart.has_value();
  }
  /// Colliding self pairs among `pairs` (indices returned) for the posed bodies.
  std::vector<std::size_t> collidingSelfPairs(
      const std::vector<std::pair<std::size_t, std::size_t>>& pairs) const {
    std::vector<std::size_t> hits;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto& a = *bodies[pairs[k].first].object;
      const auto& b = *bodies[pairs[k].second].object;
      if (a.getAABB().overlap(b.getAABB()) && collide(a, b)) hits.push_back(k);
    }
    return hits;
  }
};

CollisionWorld::CollisionWorld() = default;
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

std::string_view toString(AllowedReason reason) {
  switch (reason) {
    case AllowedReason::Adjacent: return "adjacent";
    case AllowedReason::Never: return "never";
    case AllowedReason::Always: return "always";
    case AllowedReason::AtHome: return "at home";
  }
  return "?";
}

Result<CollisionWorld> CollisionWorld::build(const cell::Cell& cell, const fs::path& dataDir,
                                             std::shared_ptr<const robot::RobotModel> robot,
                                             const WorldOptions& options) {
  if (!robot) return fail(ErrorCode::InvalidInput, "the collision world needs a robot model");
  if (!(options.padding >= 0))
    return fail(ErrorCode::InvalidParameter, "collision padding must be >= 0 m");
  if (!(options.octreeResolution > 0))
    return fail(ErrorCode::InvalidParameter, "the octree resolution must be > 0 m");
  CollisionWorld world;
  world.data_ = std::make_unique<Data>();
  auto& d = *world.data_;
  d.robot = robot;
  d.options = options;
  d.tip = robot->linkIndex(robot->tipLink());
  MeshCache meshes;

  // The bin: floor and four walls around the inner box, in the bin frame (inner floor centre).
  const auto& bin = cell.bin;
  const double m = options.padding;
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
    d.addObstacle(placement.name.empty() ? placement.mesh : placement.name, *mesh, placement.pose,
                  options.padding);
  }

  // Rigid groups: a link and the links below it through fixed joints move as one.
  const auto& links = robot->links();
  const auto& joints = robot->joints();
  std::vector<int> groupOf(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) groupOf[i] = static_cast<int>(i);
  for (const auto& joint : joints) {  // parents before children
    const int parent = robot->linkIndex(joint.parent), child = robot->linkIndex(joint.child);
    if (parent >= 0 && child >= 0 && joint.type == robot::JointType::Fixed)
      groupOf[static_cast<std::size_t>(child)] = groupOf[static_cast<std::size_t>(parent)];
  }
  std::vector<std::pair<int, int>> adjacentGroups;
  for (const auto& joint : joints) {
    const int parent = robot->linkIndex(joint.parent), child = robot->linkIndex(joint.child);
    if (parent < 0 || child < 0 || joint.type == robot::JointType::Fixed) continue;
    const int a = groupOf[static_cast<std::size_t>(parent)];
    const int b = groupOf[static_cast<std::size_t>(child)];
    adjacentGroups.emplace_back(std::min(a, b), std::max(a, b));
  }
  const int tipGroup = groupOf[static_cast<std::size_t>(d.tip)];

  // Robot links with their collision geometry (the visual geometry when a link has none). Fixed
  // links are bodies too: the tool may swing into the robot's base.
  if (options.checkRobotLinks) {
    for (std::size_t i = 0; i < links.size(); ++i) {
      const bool moves = robot->linkMoves(static_cast<int>(i));
      if (!moves && !options.selfCollision) continue;
      const auto& geometries = links[i].collisions.empty() ? links[i].visuals : links[i].collisions;
      for (const auto& g : geometries) {
        Geometry geometry;
        switch (g.type) {
          case robot::GeometryType::Box: geometry = boxOf(g.size); break;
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
        d.addBody(links[i].name, Data::Frame::Link, static_cast<int>(i), groupOf[i], moves,
                  geometry, g.origin);
      }
    }
  }

  // The tool on the flange.
  const auto& tool = cell.tool;
  if (!tool.mesh.empty() && !options.toolAsCylinder) {
    auto mesh = meshes.load(dataDir / tool.mesh, Eigen::Vector3d::Constant(tool.meshScale),
                            "cell.tool.mesh");
    if (!mesh) return std::unexpected(mesh.error());
    d.addBody("tool", Data::Frame::Link, d.tip, tipGroup, true, *mesh, Pose::Identity());
  } else {
    const Eigen::Vector3d tcp = tool.flangeFromTcp.translation();
    const double length = tcp.norm();
    if (length > 1e-6) {
      Pose offset = Pose::Identity();
      offset.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), tcp / length)
                            .toRotationMatrix();
      offset.translation() = 0.5 * tcp;
      d.addBody("tool", Data::Frame::Link, d.tip, tipGroup, true,
                std::make_shared<fcl::Cylinderd>(std::max(tool.contactRadius, 0.005), length),
                offset);
    }
  }

  // Self-collision matrix over links and tool (the carried part varies: it is added after).
  if (options.selfCollision) {
    SelfCollisionInput input;
    for (const auto& body : d.bodies) input.group.push_back(body.group);
    input.adjacentGroups = adjacentGroups;
    const std::set<std::pair<int, int>> adjacent(adjacentGroups.begin(), adjacentGroups.end());
    for (std::size_t a = 0; a < d.bodies.size(); ++a)
      for (std::size_t b = a + 1; b < d.bodies.size(); ++b) {
        const int ga = std::min(d.bodies[a].group, d.bodies[b].group);
        const int gb = std::max(d.bodies[a].group, d.bodies[b].group);
        if (ga == gb || adjacent.contains({ga, gb})) continue;
        if (!d.bodies[a].moves && !d.bodies[b].moves) continue;
        input.candidates.emplace_back(a, b);
      }
    input.collidingCandidates = [&](const std::vector<double>& q) {
      if (!d.pose(q, std::nullopt)) return std::vector<std::size_t>{};
      return d.collidingSelfPairs(input.candidates);
    };
    if (cell.homeJoints.size() == robot->dof()) input.home = cell.homeJoints;
    for (const auto& l : robot->limits()) {
      const double pi = std::numbers::pi;
      input.jointRanges.emplace_back(std::isfinite(l.lower) ? l.lower : -pi,
                                     std::isfinite(l.upper) ? l.upper : pi);
    }
    input.samples = options.selfCollisionSamples;
    input.seed = options.seed;
    d.allowed = computeAllowedPairs(input);
    std::set<std::pair<std::size_t, std::size_t>> skip;
    for (const auto& a : d.allowed) skip.insert({a.a, a.b});
    for (const auto& c : input.candidates)
      if (!skip.contains(c)) d.selfPairs.push_back(c);
  }

  // The part, when one is carried: checked against the links off the tip's rigid group.
  if (!cell.part.mesh.empty()) {
    auto mesh = meshes.load(dataDir / cell.part.mesh,
                            Eigen::Vector3d::Constant(cell.part.meshScale), "cell.part.mesh");
    if (!mesh) return std::unexpected(mesh.error());
    const auto& local = (*mesh)->aabb_local;
    d.partBox = Eigen::AlignedBox3d(local.min_, local.max_);
    d.attachedIndex = d.bodies.size();
    d.addBody("attached part", Data::Frame::Tcp, d.tip, tipGroup, true, *mesh, Pose::Identity(),
              true);
    if (options.selfCollision)
      for (std::size_t b = 0; b < d.attachedIndex; ++b)
        if (d.bodies[b].group != tipGroup) d.selfPairs.emplace_back(b, d.attachedIndex);
  }
  return world;
}

void CollisionWorld::setSceneCloud(const PointCloud* cloud, const Eigen::Vector3d& excludeCentre,
                                   double excludeRadius) {
  const double r2 = excludeRadius * excludeRadius;
  setSceneCloud(cloud, [&](const Eigen::Vector3d& voxel) {
    return excludeRadius > 0 && (voxel - excludeCentre).squaredNorm() <= r2;
  });
}

void CollisionWorld::setSceneCloud(const PointCloud* cloud, const Pose& excludeBox,
                                   const Eigen::Vector3d& excludeBoxSize) {
  const Pose boxFromWorld = excludeBox.inverse();
  const Eigen::Vector3d half = excludeBoxSize / 2;
  setSceneCloud(cloud, [&](const Eigen::Vector3d& voxel) {
    return ((boxFromWorld * voxel).cwiseAbs().array() <= half.array()).all();
  });
}

void CollisionWorld::setSceneCloud(const PointCloud* cloud,
                                   const std::function<bool(const Eigen::Vector3d&)>& isExcluded) {
  auto& d = *data_;
  if (!cloud || cloud->empty()) {
    d.cloudStamp = {};
    d.voxels.clear();
    d.excluded.clear();
    d.octomap.reset();
    d.octree.reset();
    d.octreeVoxels = 0;
    return;
  }
  const double resolution = d.options.octreeResolution;
  const CloudStamp stamp = stampOf(cloud);
  bool rebuild = false;
  if (!(stamp == d.cloudStamp)) {
    // Voxel keys of the valid points, dilated by the padding.
    octomap::OcTree keyer(resolution);
    std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash> keys;
    keys.reserve(cloud->size() / 8 + 16);
    for (const auto& p : cloud->points) {
      if (!p.allFinite()) continue;
      octomap::OcTreeKey key;
      if (keyer.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), key)) keys.insert(key);
    }
    const int grow = static_cast<int>(std::ceil(d.options.padding / resolution - 1e-9));
    if (grow > 0) {
      const std::vector<octomap::OcTreeKey> core(keys.begin(), keys.end());
      for (const auto& key : core)
        for (int axis = 0; axis < 3; ++axis)
          for (int s = -grow; s <= grow; ++s) {
            if (s == 0) continue;
            octomap::OcTreeKey k = key;
            k[static_cast<unsigned>(axis)] = static_cast<octomap::key_type>(k[static_cast<unsigned>(axis)] + s);
            keys.insert(k);
          }
    }
    d.voxels.assign(keys.begin(), keys.end());
    std::sort(d.voxels.begin(), d.voxels.end(), [](const auto& a, const auto& b) {
      return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
    });
    d.cloudStamp = stamp;
    rebuild = true;
  }
  // The voxels near the target part are left out.
  octomap::OcTree keyer(resolution);
  std::vector<std::size_t> excluded;
  for (std::size_t i = 0; i < d.voxels.size(); ++i) {
    const auto c = keyer.keyToCoord(d.voxels[i]);
    if (isExcluded(Eigen::Vector3d(c.x(), c.y(), c.z()))) excluded.push_back(i);
  }
  if (!rebuild && excluded == d.excluded && d.octree) return;
  d.excluded = std::move(excluded);
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  std::size_t next = 0, kept = 0;
  for (std::size_t i = 0; i < d.voxels.size(); ++i) {
    if (next < d.excluded.size() && d.excluded[next] == i) {
      ++next;
      continue;
    }
    tree->updateNode(d.voxels[i], true, true);
    ++kept;
  }
  tree->updateInnerOccupancy();
  d.octomap = tree;
  d.octreeVoxels = kept;
  if (kept == 0) {
    d.octree.reset();
    return;
  }
  auto geometry = std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree));
  d.octree = std::make_unique<fcl::CollisionObjectd>(geometry, fcl::Transform3d::Identity());
  d.octree->computeAABB();
}

std::size_t CollisionWorld::sceneVoxelCount() const { return data_->octree ? data_->octreeVoxels : 0; }

std::vector<CollisionPair> CollisionWorld::query(const std::vector<double>& q,
                                                 const std::optional<Pose>& tcpFromPart,
                                                 const std::set<CollisionPair>* allowed,
                                                 bool firstOnly) const {
  std::vector<CollisionPair> found;
  auto& d = *data_;
  if (!d.pose(q, tcpFromPart)) return found;
  auto report = [&](CollisionPair pair) {
    if (allowed && allowed->contains(pair)) return false;
    found.push_back(std::move(pair));
    return firstOnly;
  };
  // Self pairs first: cheap and often decisive when the arm folds.
  for (const auto& [a, b] : d.selfPairs) {
    const auto& A = d.bodies[a];
    const auto& B = d.bodies[b];
    if (!d.present(A, tcpFromPart) || !d.present(B, tcpFromPart)) continue;
    if (!A.object->getAABB().overlap(B.object->getAABB())) continue;
    CollisionPair pair = b == d.attachedIndex ? CollisionPair{B.name, A.name, b, a, PairKind::Self}
                                              : CollisionPair{A.name, B.name, a, b, PairKind::Self};
    if (allowed && allowed->contains(pair)) continue;
    if (collide(*A.object, *B.object) && report(std::move(pair))) return found;
  }
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    auto& body = d.bodies[b];
    if (!body.moves || !d.present(body, tcpFromPart)) continue;
    for (std::size_t o = 0; o < d.obstacles.size(); ++o) {
      const auto& obstacle = d.obstacles[o];
      if (!body.object->getAABB().overlap(obstacle.paddedBox)) continue;
      CollisionPair pair{body.name, obstacle.name, b, o, PairKind::Environment};
      if (allowed && allowed->contains(pair)) continue;
      if (d.withinPadding(*body.object, obstacle) && report(std::move(pair))) return found;
    }
    const bool cloudBody = body.attachedPart || body.link == d.tip || d.options.cloudChecksLinks;
    if (d.octree && cloudBody && body.object->getAABB().overlap(d.octree->getAABB())) {
      CollisionPair pair{body.name, "scene cloud", b, 0, PairKind::SceneCloud};
      if (allowed && allowed->contains(pair)) continue;
      if (collide(*body.object, *d.octree) && report(std::move(pair))) return found;
    }
  }
  return found;
}

StateValidity CollisionWorld::isStateValid(const std::vector<double>& q,
                                           const std::optional<Pose>& tcpFromPart,
                                           const std::set<CollisionPair>& allowed) const {
  if (!data_->robot->withinLimits(q, 1e-9)) return {false, std::nullopt};
  auto hit = firstCollision(q, tcpFromPart, allowed);
  return {!hit.has_value(), std::move(hit)};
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

double CollisionWorld::clearance(const std::vector<double>& q,
                                 const std::optional<Pose>& tcpFromPart) const {
  auto& d = *data_;
  if (!d.pose(q, tcpFromPart)) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& body : d.bodies) {
    if (!body.moves || !d.present(body, tcpFromPart)) continue;
    for (const auto& obstacle : d.obstacles) {
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      fcl::distance(body.object.get(), obstacle.object.get(), request, result);
      best = std::min(best, std::max(0.0, result.min_distance - obstacle.margin));
      if (best <= 0) return 0;
    }
  }
  return best;
}

std::size_t CollisionWorld::attachedPartBody() const { return data_->attachedIndex; }

const std::optional<Eigen::AlignedBox3d>& CollisionWorld::partBox() const { return data_->partBox; }
std::size_t CollisionWorld::bodyCount() const { return data_->bodies.size(); }
std::size_t CollisionWorld::obstacleCount() const { return data_->obstacles.size(); }
const std::string& CollisionWorld::bodyName(std::size_t index) const {
  return data_->bodies.at(index).name;
}
const std::vector<AllowedPair>& CollisionWorld::allowedPairs() const { return data_->allowed; }
std::size_t CollisionWorld::checkedSelfPairCount() const { return data_->selfPairs.size(); }

}  // namespace pdk::collision
