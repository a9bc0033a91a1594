#pragma once
// Rigid-body physics of parts in a bin (Bullet): a static bin and environment, dynamic parts that
// fall, collide and come to rest. Deterministic: the same calls in the same order give the same
// poses (fixed time step, no sleeping, bodies kept in id order).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/pose.hpp"
#include "plugins/capture_virtual/bin_geometry.hpp"
#include "plugins/capture_virtual/part_collision_model.hpp"

class btBroadphaseInterface;
class btCollisionDispatcher;
class btCollisionShape;
class btDefaultCollisionConfiguration;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btSequentialImpulseConstraintSolver;
class btTriangleMesh;

namespace pdk::capture_virtual {

/// Tuning of the simulation.
struct PhysicsSettings {
  double rateHz = 240;  ///< fixed step rate; rest is judged per step
  int substeps = 3;     ///< solver steps per step (3: 720 Hz, which 2 mm sheet needs)
  double friction = 0.5;
  double restitution = 0.05;
  double restLinearVelocity = 0.01;  ///< m/s: a part moving slower counts as at rest
  double restAngularVelocity = 0.1;  ///< rad/s
  int restSteps = 24;                ///< window (steps) over which speeds are averaged
  int restWindows = 2;               ///< consecutive quiet windows that make the pile at rest
  double maxSettleSeconds = 4;       ///< simulated time after which settle() gives up waiting
};

/// What one settle() did.
struct SettleReport {
  int steps = 0;
  double simulatedSeconds = 0;
  bool atRest = false;            ///< false when maxSettleSeconds ran out first
  double maxLinearVelocity = 0;   ///< m/s over all parts at the end
  double maxAngularVelocity = 0;  ///< rad/s
};

/// A Bullet world holding one bin and any number of parts of one type, keyed by id.
class BinPhysics {
 public:
  BinPhysics(const cell::Bin& bin, const PartCollisionModel& part, PhysicsSettings settings);
  ~BinPhysics();
  BinPhysics(const BinPhysics&) = delete;
  BinPhysics& operator=(const BinPhysics&) = delete;

  /// Adds a static triangle mesh (world frame), e.g. a fixture of the cell.
  void addStaticMesh(const TriangleMesh& worldMesh);

  /// Adds a part at rest at `worldFromModel`; replaces a part with the same id.
  void addPart(std::int64_t id, const Pose& worldFromModel);
  /// Takes a part out of the world (picked, or carried by the gripper).
  void removePart(std::int64_t id);
  bool hasPart(std::int64_t id) const;
  /// Moves a part to `worldFromModel` and stops it.
  void resetPart(std::int64_t id, const Pose& worldFromModel);
  /// Sets a part moving: linear (m/s) and angular (rad/s) velocity in the world frame, as a
  /// shaking bin floor gives it.
  void kickPart(std::int64_t id, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);
  /// Model pose of a part in the world.
  std::optional<Pose> partPose(std::int64_t id) const;
  /// Ids of the parts in the world, ascending.
  std::vector<std::int64_t> partIds() const;
  std::size_t partCount() const { return bodies_.size(); }

  /// Steps at the fixed rate until, over `windows` consecutive windows of restSteps steps (0:
  /// restWindows), every part's mean linear and angular speed (displacement and rotation over
  /// the window, divided by its duration) stay below the rest thresholds times `tolerance`, or
  /// maxSettleSeconds of simulated time ran out. Mean speeds ignore the sub-millimetre contact
  /// jitter of a resting pile that instantaneous speeds show; two windows catch a part rocking
  /// through a turning point. Aborted when `stop` is requested.
  Result<SettleReport> settle(std::stop_token stop, double tolerance = 1.0, int windows = 0);
  /// Steps `count` times regardless of rest (for callers that drop in stages).
  void step(int count);

  /// Highest world z over the parts' hull points, or the bin's inner floor with no parts.
  double pileTop() const;
  /// Highest world z over the hull points within `radius` (horizontally) of world (x, y), or the
  /// bin's inner floor when none is there.
  double pileTopNear(const Eigen::Vector2d& xy, double radius) const;
  /// Largest linear (m/s) and angular (rad/s) speed over all parts.
  std::pair<double, double> maxVelocities() const;
  /// Deepest penetration between any two bodies (m, >= 0) from the last step's contacts.
  double deepestPenetration() const;

  const cell::Bin& bin() const { return bin_; }
  const PartCollisionModel& partModel() const { return part_; }
  const PhysicsSettings& settings() const { return settings_; }

 private:
  btRigidBody* makeStatic(btCollisionShape* shape, const Pose& pose);

  cell::Bin bin_;
  PartCollisionModel part_;
  PhysicsSettings settings_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> staticShapes_;
  std::vector<std::unique_ptr<btTriangleMesh>> staticMeshes_;
  std::vector<std::unique_ptr<btRigidBody>> staticBodies_;
  std::unique_ptr<btCollisionShape> partShape_;
  std::vector<std::unique_ptr<btCollisionShape>> partChildren_;
  std::map<std::int64_t, std::unique_ptr<btRigidBody>> bodies_;
};

}  // namespace pdk::capture_virtual
