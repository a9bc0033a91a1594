#pragma once
// The planner's collision model (FCL): fixed obstacles (the bin's walls and floor, the cell floor,
// environment meshes) and the moving bodies (the robot's link collision geometry, the tool and an
// attached part) posed by forward kinematics.

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/robot/robot_model.hpp"

namespace pdk::plugins {

/// Which moving body touches which obstacle.
struct CollisionPair {
  std::string body;      ///< "link_4", "tool", "attached part"
  std::string obstacle;  ///< "bin wall +x", "bin floor", "floor", an environment mesh's name
  std::size_t bodyIndex = 0;
  std::size_t obstacleIndex = 0;
  bool operator<(const CollisionPair& o) const {
    return std::tie(bodyIndex, obstacleIndex) < std::tie(o.bodyIndex, o.obstacleIndex);
  }
  /// "link_6 with bin wall +x"
  std::string describe() const { return body + " with " + obstacle; }
};

/// What the collision world is built from.
struct CollisionWorldOptions {
  bool checkRobotLinks = true;  ///< robot links against the obstacles
  bool checkFloor = true;       ///< the cell floor (world z = 0) as an obstacle
  double margin = 0;            ///< m added around the bin's and floor's boxes
  bool toolAsCylinder = false;  ///< a cylinder of the cup radius instead of the tool mesh
};

/// Collision queries for one robot in one cell. Building it loads meshes (engine/geometry); a query is
/// thread-compatible: one world per planner instance.
class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  /// Builds obstacles and bodies; NotFound / FormatError name the mesh that could not be read.
  static Result<CollisionWorld> build(const cell::Cell& cell, const std::filesystem::path& dataDir,
                                      std::shared_ptr<const robot::RobotModel> robot,
                                      const CollisionWorldOptions& options);

  /// The first collision of the robot at `q` (carrying a part at `tcpFromPart` when set), skipping
  /// `allowed` pairs; nullopt when free.
  std::optional<CollisionPair> firstCollision(const std::vector<double>& q,
                                              const std::optional<Pose>& tcpFromPart,
                                              const std::set<CollisionPair>& allowed = {}) const;
  /// Every colliding pair at `q`.
  std::vector<CollisionPair> allCollisions(const std::vector<double>& q,
                                           const std::optional<Pose>& tcpFromPart) const;
  /// Index of the attached-part body (its pairs may be allowed while it leaves its rest).
  std::size_t attachedPartBody() const;
  /// Number of moving bodies and obstacles (for tests and logs).
  std::size_t bodyCount() const;
  std::size_t obstacleCount() const;

 private:
  struct Data;
  std::vector<CollisionPair> query(const std::vector<double>& q,
                                   const std::optional<Pose>& tcpFromPart,
                                   const std::set<CollisionPair>* allowed, bool firstOnly) const;
  std::unique_ptr<Data> data_;
};

}  // namespace pdk::plugins
