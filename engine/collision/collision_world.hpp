#pragma once
// The collision model of a cell (FCL, kept inside the .cpp): fixed obstacles (the bin's walls and
// floor, the cell floor, environment meshes), the robot's links with their collision geometry and
// a self-collision matrix computed from the model, the tool, a carried part, and the scene point
// cloud as an octree so the tool does not plunge into neighbouring parts.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Geometry>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"
#include "engine/robot/robot_model.hpp"

namespace pdk::collision {

/// What a moving body touches.
enum class PairKind {
  Environment,  ///< a fixed obstacle: bin, floor, environment mesh
  Self,         ///< another body of the robot (link, tool, carried part)
  SceneCloud    ///< the scene point cloud (octree)
};

/// Which moving body touches what.
struct CollisionPair {
  std::string body;      ///< "link_4", "tool", "attached part"
  std::string obstacle;  ///< "bin wall +x", "floor", "link_2", "scene cloud", a mesh's name
  std::size_t bodyIndex = 0;
  std::size_t obstacleIndex = 0;  ///< an obstacle, or a body for PairKind::Self
  PairKind kind = PairKind::Environment;
  bool operator<(const CollisionPair& o) const {
    return std::tie(kind, bodyIndex, obstacleIndex) < std::tie(o.kind, o.bodyIndex, o.obstacleIndex);
  }
  bool operator==(const CollisionPair& o) const { return !(*this < o) && !(o < *this); }
  /// "link_6 with bin wall +x"
  std::string describe() const { return body + " with " + obstacle; }
};

/// What the collision world is built from.
struct WorldOptions {
  bool checkRobotLinks = true;  ///< robot links against the obstacles and each other
  bool checkFloor = true;       ///< the cell floor (world z = 0) as an obstacle
  bool selfCollision = true;    ///< links, tool and carried part against each other
  double padding = 0;           ///< m added around the bin's and floor's boxes and the scene voxels
  bool toolAsCylinder = false;  ///< a cylinder of the cup radius instead of the tool mesh
  /// Random states used to find body pairs that never collide (their checks are skipped).
  int selfCollisionSamples = 2000;
  std::uint64_t seed = 1;           ///< of those samples
  double octreeResolution = 0.005;  ///< m, voxel edge of the scene cloud's octree
  /// The scene cloud is checked against the tool and the carried part; true adds the robot's
  /// links (slower: the links above the bin rarely come near the parts).
  bool cloudChecksLinks = false;
};

/// The result of a state check.
struct StateValidity {
  bool valid = true;
  std::optional<CollisionPair> reason;  ///< the first colliding pair when not valid
  explicit operator bool() const { return valid; }
};

/// Why a body pair is not checked for self-collision.
enum class AllowedReason { Adjacent, Never, Always, AtHome };

/// One entry of the allowed self-collision matrix.
struct AllowedPair {
  std::size_t a = 0, b = 0;  ///< body indices, a < b
  AllowedReason reason = AllowedReason::Adjacent;
};

/// Collision queries for one robot in one cell. Building it loads meshes and samples the
/// self-collision matrix; queries pose the FCL objects, so one world serves one thread at a time.
class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  /// Builds obstacles and bodies; NotFound / FormatError name the mesh that could not be read.
  static Result<CollisionWorld> build(const cell::Cell& cell, const std::filesystem::path& dataDir,
                                      std::shared_ptr<const robot::RobotModel> robot,
                                      const WorldOptions& options = {});

  /// Makes `cloud` (world frame) an obstacle for the robot, the tool and a carried part, leaving
  /// out points within `excludeRadius` of `excludeCentre` (the part being picked). The voxels of a
  /// cloud are kept while the same cloud comes back; nullptr removes the cloud.
  void setSceneCloud(const PointCloud* cloud, const Eigen::Vector3d& excludeCentre = {},
                     double excludeRadius = 0);
  /// The same, leaving out the points inside the box of `excludeBoxSize` (m) at `excludeBox`.
  void setSceneCloud(const PointCloud* cloud, const Pose& excludeBox,
                     const Eigen::Vector3d& excludeBoxSize);
  /// Number of occupied voxels of the scene octree in use (0 without a cloud).
  std::size_t sceneVoxelCount() const;

  /// Whether the robot at `q` (carrying a part at `tcpFromPart` when set) is free, skipping the
  /// `allowed` pairs; the reason names the first colliding pair. Joints out of range or of the
  /// wrong count are invalid without a reason.
  StateValidity isStateValid(const std::vector<double>& q, const std::optional<Pose>& tcpFromPart,
                             const std::set<CollisionPair>& allowed = {}) const;
  /// The first collision at `q`, skipping `allowed` pairs; nullopt when free.
  std::optional<CollisionPair> firstCollision(const std::vector<double>& q,
                                              const std::optional<Pose>& tcpFromPart,
                                              const std::set<CollisionPair>& allowed = {}) const;
  /// Every colliding pair at `q`.
  std::vector<CollisionPair> allCollisions(const std::vector<double>& q,
                                           const std::optional<Pose>& tcpFromPart) const;
  /// Smallest distance (m) between the moving bodies and the fixed obstacles at `q` (the scene
  /// cloud and self pairs are left out: the cheap part); 0 in collision.
  double clearance(const std::vector<double>& q, const std::optional<Pose>& tcpFromPart) const;

  /// Index of the attached-part body (its pairs may be allowed while it leaves its rest).
  std::size_t attachedPartBody() const;
  /// The part mesh's bounding box in the part frame (m); nullopt when the cell has no part mesh.
  const std::optional<Eigen::AlignedBox3d>& partBox() const;
  /// Number of bodies (robot links, tool, carried part) and of fixed obstacles.
  std::size_t bodyCount() const;
  std::size_t obstacleCount() const;
  /// Name of a body.
  const std::string& bodyName(std::size_t index) const;
  /// The self-collision pairs that are not checked, and why.
  const std::vector<AllowedPair>& allowedPairs() const;
  /// Number of body pairs checked for self-collision.
  std::size_t checkedSelfPairCount() const;

 private:
  struct Data;
  void setSceneCloud(const PointCloud* cloud,
                     const std::function<bool(const Eigen::Vector3d&)>& isExcluded);
  std::vector<CollisionPair> query(const std::vector<double>& q,
                                   const std::optional<Pose>& tcpFromPart,
                                   const std::set<CollisionPair>* allowed, bool firstOnly) const;
  std::unique_ptr<Data> data_;
};

std::string_view toString(AllowedReason reason);

}  // namespace pdk::collision
