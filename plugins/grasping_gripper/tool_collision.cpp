#include "plugins/grasping_gripper/tool_collision.hpp"

#include <array>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

namespace pdk::plugins::gripper {

namespace {

using CollisionObject = fcl::CollisionObjectd;

std::shared_ptr<fcl::CollisionGeometryd> geometryOf(const ToolShape& shape) {
  if (shape.kind == ToolShape::Kind::Cylinder)
    return std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
  return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
}

fcl::Transform3d toFcl(const Pose& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = pose.linear();
  t.translation() = pose.translation();
  return t;
}

struct NamedObstacle {
  std::string name;
  std::unique_ptr<CollisionObject> object;
  Eigen::Vector3d size;  ///< box size, m
  Pose pose;             ///< world pose of the box centre
};

}  // namespace

ToolShape sweptAlongApproach(const ToolShape& shape, double distance, double padding) {
  ToolShape out = shape;
  // Stretch along the shape's z (the approach axis) by `distance`, towards the flange, and grow
  // it by the padding at the back, the sides and, unless the shape's face meets the part, at
  // the front.
  const double front = shape.padFront ? padding : 0.0;
  Pose shift = Pose::Identity();
  shift.translation() = Eigen::Vector3d(0, 0, -(distance + padding - front) / 2);
  out.tcpFromShape = shift * shape.tcpFromShape;
  const double length = distance + padding + front;
  if (shape.kind == ToolShape::Kind::Cylinder) {
    out.length = shape.length + length;
    out.radius = shape.radius + padding;
  } else {
    out.size = shape.size + Eigen::Vector3d(2 * padding, 2 * padding, length);
  }
  return out;
}

struct ToolCollision::Impl {
  std::vector<NamedObstacle> bin;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> part;
  std::shared_ptr<fcl::OcTreed> octree;
  std::unique_ptr<CollisionObject> scene;
};

ToolCollision::ToolCollision(const cell::Bin& bin) : impl_(std::make_unique<Impl>()) {
  const Eigen::Vector3d in = bin.innerSize;
  const double t = bin.wallThickness, f = bin.floorThickness;
  // Boxes in the bin frame (origin at the centre of the inner floor, +Z up).
  struct Piece {
    const char* name;
    Eigen::Vector3d size, centre;
  };
  const std::array<Piece, 5> pieces{{
      {"bin floor", {in.x() + 2 * t, in.y() + 2 * t, f}, {0, 0, -f / 2}},
      {"bin wall +x", {t, in.y() + 2 * t, in.z()}, {in.x() / 2 + t / 2, 0, in.z() / 2}},
      {"bin wall -x", {t, in.y() + 2 * t, in.z()}, {-in.x() / 2 - t / 2, 0, in.z() / 2}},
      {"bin wall +y", {in.x(), t, in.z()}, {0, in.y() / 2 + t / 2, in.z() / 2}},
      {"bin wall -y", {in.x(), t, in.z()}, {0, -in.y() / 2 - t / 2, in.z() / 2}},
  }};
  for (const auto& p : pieces) {
    Pose local = Pose::Identity();
    local.translation() = p.centre;
    auto object = std::make_unique<CollisionObject>(
        std::make_shared<fcl::Boxd>(p.size.x(), p.size.y(), p.size.z()), toFcl(bin.pose * local));
    object->computeAABB();
    impl_->bin.push_back({p.name, std::move(object), p.size, bin.pose * local});
  }
}

ToolCollision::~ToolCollision() = default;

std::optional<std::string> ToolCollision::hitsBin(const ToolShape& shape,
                                                  const Pose& worldFromTcp) const {
  CollisionObject tool(geometryOf(shape), toFcl(worldFromTcp * shape.tcpFromShape));
  tool.computeAABB();
  for (const auto& obstacle : impl_->bin) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&tool, obstacle.object.get(), request, result);
    if (result.isCollision()) return obstacle.name;
  }
  return std::nullopt;
}

void ToolCollision::setPartMesh(const std::vector<Eigen::Vector3d>& vertices,
                                const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> faces;
  faces.reserve(triangles.size());
  for (const auto& t : triangles)
    faces.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(vertices, faces);
  model->endModel();
  model->computeLocalAABB();
  impl_->part = std::move(model);
}

std::vector<std::string> ToolCollision::partNearBin(const Pose& worldFromPart,
                                                    double padding) const {
  std::vector<std::string> near;
  if (!impl_->part) return near;
  CollisionObject part(impl_->part, toFcl(worldFromPart));
  part.computeAABB();
  for (const auto& obstacle : impl_->bin) {
    // The box grown on every side, as the planner pads its obstacles.
    const Eigen::Vector3d grown = obstacle.size + Eigen::Vector3d::Constant(2 * padding);
    CollisionObject padded(std::make_shared<fcl::Boxd>(grown.x(), grown.y(), grown.z()),
                           toFcl(obstacle.pose));
    padded.computeAABB();
    if (!part.getAABB().overlap(padded.getAABB())) continue;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(&part, &padded, request, result) > 0) near.push_back(obstacle.name);
  }
  return near;
}

void ToolCollision::setScene(const PointCloud& worldCloud, double resolution) {
  impl_->scene.reset();
  impl_->octree.reset();
  if (worldCloud.empty()) return;
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  for (const auto& p : worldCloud.points)
    if (p.allFinite()) tree->updateNode(octomap::point3d(p.x(), p.y(), p.z()), true, true);
  tree->updateInnerOccupancy();
  impl_->octree = std::make_shared<fcl::OcTreed>(tree);
  impl_->scene = std::make_unique<CollisionObject>(impl_->octree, fcl::Transform3d::Identity());
  impl_->scene->computeAABB();
}

bool ToolCollision::hasScene() const { return impl_->scene != nullptr; }

std::size_t ToolCollision::sceneContacts(const ToolShape& shape, const Pose& worldFromTcp,
                                         const Pose& worldFromIgnoreBox,
                                         const Eigen::Vector3d& ignoreSize,
                                         std::size_t maxContacts) const {
  if (!impl_->scene) return 0;
  CollisionObject tool(geometryOf(shape), toFcl(worldFromTcp * shape.tcpFromShape));
  tool.computeAABB();
  fcl::CollisionRequestd request(maxContacts, true);
  fcl::CollisionResultd result;
  fcl::collide(&tool, impl_->scene.get(), request, result);
  if (!result.isCollision()) return 0;
  const Pose ignoreFromWorld = worldFromIgnoreBox.inverse();
  const Eigen::Vector3d half = ignoreSize / 2;
  std::size_t count = 0;
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const Eigen::Vector3d local = ignoreFromWorld * result.getContact(i).pos;
    if ((local.cwiseAbs().array() <= half.array()).all()) continue;
    ++count;
  }
  return count;
}

}  // namespace pdk::plugins::gripper
