#include "plugins/capture_virtual/bin_physics.hpp"

#include <algorithm>
#include <limits>

#include <btBulletDynamicsCommon.h>

namespace pdk::capture_virtual {
namespace {

// Bullet's tolerances suit bodies of 0.1 to 10 units; parts of a few centimetres with 2 mm walls
// are simulated in decimetres. Everything crossing this file's boundary stays in metres.
constexpr double kScale = 10.0;

// Collision margins sized for parts of a few centimetres: Bullet's default (4 cm) would float
// every part on a cushion thicker than its sheet.
constexpr double kHullMargin = 0.0005;
constexpr double kStaticMeshMargin = 0.0005;

btTransform toBullet(const Pose& pose) {
  const Eigen::Matrix3d r = pose.linear();
  const Eigen::Vector3d t = kScale * pose.translation();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      btVector3(t.x(), t.y(), t.z()));
}

Pose fromBullet(const btTransform& transform) {
  Pose pose = Pose::Identity();
  const btMatrix3x3& r = transform.getBasis();
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotation(i, j) = r[i][j];
  // Bullet works in single precision; re-orthonormalize so poses are rigid in double precision.
  pose.linear() = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();
  const btVector3& t = transform.getOrigin();
  pose.translation() = Eigen::Vector3d(t.x(), t.y(), t.z()) / kScale;
  return pose;
}

/// A length vector (m) in simulation units.
btVector3 toBullet(const Eigen::Vector3d& v) {
  return btVector3(kScale * v.x(), kScale * v.y(), kScale * v.z());
}

}  // namespace

BinPhysics::BinPhysics(const cell::Bin& bin, const PartCollisionModel& part,
                       PhysicsSettings settings)
    : bin_(bin), part_(part), settings_(settings) {
  configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                     solver_.get(), configuration_.get());
  world_->setGravity(btVector3(0, 0, -9.81 * kScale));
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = 10;
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;  // deterministic constraint order
  // Penetration is corrected through the contact velocity (Baumgarte), not split impulses: with
  // split impulses, sheets that met at impact often stayed 2 mm inside each other; without, and
  // at 3 substeps, none did in 24 measured piles of 50 hat parts.
  info.m_splitImpulse = 0;
  info.m_restitutionVelocityThreshold = 0.05 * kScale;

  for (const auto& box : binBoxes(bin_)) {
    auto shape = std::make_unique<btBoxShape>(toBullet(box.size / 2));
    makeStatic(shape.get(), box.pose);
    staticShapes_.push_back(std::move(shape));
  }

  const Pose bodyFromModel = part_.modelFromBody.inverse();
  if (part_.kind == CollisionShapeKind::VoxelBoxes) {
    auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(part_.boxes.size()));
    for (const auto& box : part_.boxes) {
      Pose childPose = bodyFromModel;
      childPose.translate(box.center);
      auto child = std::make_unique<btBoxShape>(toBullet(box.size / 2));
      compound->addChildShape(toBullet(childPose), child.get());
      partChildren_.push_back(std::move(child));
    }
    partShape_ = std::move(compound);
  } else {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const auto& p : part_.hullPoints) hull->addPoint(toBullet(bodyFromModel * p), false);
    hull->recalcLocalAabb();
    hull->setMargin(kScale * kHullMargin);
    partShape_ = std::move(hull);
  }
}

BinPhysics::~BinPhysics() {
  for (auto& [id, body] : bodies_) world_->removeRigidBody(body.get());
  for (auto& body : staticBodies_) world_->removeRigidBody(body.get());
}

btRigidBody* BinPhysics::makeStatic(btCollisionShape* shape, const Pose& pose) {
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape);
  info.m_friction = settings_.friction;
  info.m_restitution = settings_.restitution;
  info.m_startWorldTransform = toBullet(pose);
  auto body = std::make_unique<btRigidBody>(info);
  world_->addRigidBody(body.get());
  staticBodies_.push_back(std::move(body));
  return staticBodies_.back().get();
}

void BinPhysics::addStaticMesh(const TriangleMesh& worldMesh) {
  if (worldMesh.empty()) return;
  auto mesh = std::make_unique<btTriangleMesh>(true, false);
  auto vertex = [&](std::uint32_t i) { return toBullet(worldMesh.vertices[i].cast<double>()); };
  for (const auto& t : worldMesh.triangles)
    mesh->addTriangle(vertex(t[0]), vertex(t[1]), vertex(t[2]), false);
  auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
  shape->setMargin(kScale * kStaticMeshMargin);
  makeStatic(shape.get(), Pose::Identity());
  staticMeshes_.push_back(std::move(mesh));
  staticShapes_.push_back(std::move(shape));
}

void BinPhysics::addPart(std::int64_t id, const Pose& worldFromModel) {
  removePart(id);
  const Eigen::Vector3d inertia = kScale * kScale * part_.principalInertia;
  btRigidBody::btRigidBodyConstructionInfo info(part_.massKg, nullptr, partShape_.get(),
                                                btVector3(inertia.x(), inertia.y(), inertia.z()));
  info.m_friction = settings_.friction;
  info.m_restitution = settings_.restitution;
  info.m_linearDamping = 0.05;
  info.m_angularDamping = 0.1;
  info.m_startWorldTransform = toBullet(worldFromModel * part_.modelFromBody);
  auto body = std::make_unique<btRigidBody>(info);
  // Rest is judged by settle(); Bullet's own sleeping would make results depend on its timers.
  body->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(body.get());
  bodies_[id] = std::move(body);
}

void BinPhysics::removePart(std::int64_t id) {
  const auto it = bodies_.find(id);
  if (it == bodies_.end()) return;
  world_->removeRigidBody(it->second.get());
  bodies_.erase(it);
}

bool BinPhysics::hasPart(std::int64_t id) const { return bodies_.contains(id); }

void BinPhysics::resetPart(std::int64_t id, const Pose& worldFromModel) {
  const auto it = bodies_.find(id);
  if (it == bodies_.end()) return addPart(id, worldFromModel);
  btRigidBody& body = *it->second;
  body.setWorldTransform(toBullet(worldFromModel * part_.modelFromBody));
  body.setInterpolationWorldTransform(body.getWorldTransform());
  body.setLinearVelocity(btVector3(0, 0, 0));
  body.setAngularVelocity(btVector3(0, 0, 0));
  body.clearForces();
  world_->updateSingleAabb(&body);
}

void BinPhysics::kickPart(std::int64_t id, const Eigen::Vector3d& linear,
                          const Eigen::Vector3d& angular) {
  const auto it = bodies_.find(id);
  if (it == bodies_.end()) return;
  btRigidBody& body = *it->second;
  const Eigen::Vector3d v = kScale * linear;  // Bullet works in scaled units
  body.setLinearVelocity(btVector3(v.x(), v.y(), v.z()));
  body.setAngularVelocity(btVector3(angular.x(), angular.y(), angular.z()));
  body.activate(true);
}

std::optional<Pose> BinPhysics::partPose(std::int64_t id) const {
  const auto it = bodies_.find(id);
  if (it == bodies_.end()) return std::nullopt;
  return fromBullet(it->second->getWorldTransform()) * part_.modelFromBody.inverse();
}

std::vector<std::int64_t> BinPhysics::partIds() const {
  std::vector<std::int64_t> ids;
  for (const auto& [id, body] : bodies_) ids.push_back(id);
  return ids;
}

void BinPhysics::step(int count) {
  const int substeps = std::max(1, settings_.substeps);
  const double dt = 1.0 / (settings_.rateHz * substeps);
  // maxSubSteps 0: exactly one step of dt per call, no interpolation or accumulated remainder.
  for (int i = 0; i < count * substeps; ++i) world_->stepSimulation(dt, 0, dt);
}

Result<SettleReport> BinPhysics::settle(std::stop_token stop, double tolerance, int windows) {
  SettleReport report;
  const int maxSteps = std::max(1, static_cast<int>(settings_.maxSettleSeconds * settings_.rateHz));
  const int window = std::max(1, settings_.restSteps);
  const double windowSeconds = window / settings_.rateHz;
  const double maxShift = tolerance * settings_.restLinearVelocity * windowSeconds;
  const double maxTurn = tolerance * settings_.restAngularVelocity * windowSeconds;
  const int quietNeeded = windows > 0 ? windows : std::max(1, settings_.restWindows);
  int quiet = 0;
  std::vector<Pose> start;
  while (report.steps < maxSteps) {
    if (stop.stop_requested())
      return fail(ErrorCode::Aborted, "virtual camera: settling the pile was cancelled");
    if (bodies_.empty()) {
      report.atRest = true;
      break;
    }
    start.clear();
    for (const auto& [id, body] : bodies_) start.push_back(fromBullet(body->getWorldTransform()));
    const int steps = std::min(window, maxSteps - report.steps);
    step(steps);
    report.steps += steps;
    bool still = steps == window;
    std::size_t k = 0;
    for (const auto& [id, body] : bodies_) {
      const Pose now = fromBullet(body->getWorldTransform());
      still = still && (now.translation() - start[k].translation()).norm() < maxShift &&
              rotationAngleBetween(now, start[k]) < maxTurn;
      ++k;
    }
    quiet = still ? quiet + 1 : 0;
    if (quiet >= quietNeeded) {
      report.atRest = true;
      break;
    }
  }
  report.simulatedSeconds = report.steps / settings_.rateHz;
  std::tie(report.maxLinearVelocity, report.maxAngularVelocity) = maxVelocities();
  return report;
}

double BinPhysics::pileTop() const {
  return pileTopNear(Eigen::Vector2d::Zero(), std::numeric_limits<double>::infinity());
}

double BinPhysics::pileTopNear(const Eigen::Vector2d& xy, double radius) const {
  double top = bin_.pose.translation().z();
  for (const auto& [id, body] : bodies_) {
    const Pose worldFromModel =
        fromBullet(body->getWorldTransform()) * part_.modelFromBody.inverse();
    for (const auto& p : part_.hullPoints) {
      const Eigen::Vector3d w = worldFromModel * p;
      if ((w.head<2>() - xy).norm() <= radius) top = std::max(top, w.z());
    }
  }
  return top;
}

std::pair<double, double> BinPhysics::maxVelocities() const {
  double linear = 0, angular = 0;
  for (const auto& [id, body] : bodies_) {
    linear = std::max<double>(linear, body->getLinearVelocity().length() / kScale);
    angular = std::max<double>(angular, body->getAngularVelocity().length());
  }
  return {linear, angular};
}

double BinPhysics::deepestPenetration() const {
  double deepest = 0;
  const int manifolds = dispatcher_->getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher_->getManifoldByIndexInternal(m);
    for (int c = 0; c < manifold->getNumContacts(); ++c)
      deepest = std::max<double>(deepest, -manifold->getContactPoint(c).getDistance() / kScale);
  }
  return deepest;
}

}  // namespace pdk::capture_virtual
