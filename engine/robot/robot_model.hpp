#pragma once
// The kinematic model of a robot arm: links with their geometry, joints with their limits, the
// planning chain from the base link to the flange, the robot's place in the world and the tool's
// TCP. Forward kinematics of every link and of the TCP, numerical inverse kinematics.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.hpp"
#include "engine/core/pose.hpp"
#include "engine/geometry/mesh_loader.hpp"

namespace pdk::robot {

/// Kinds of URDF joint. Floating and planar joints are kept for display but never move.
enum class JointType { Fixed, Revolute, Continuous, Prismatic, Floating, Planar };

/// Stable lower-case name of a joint type, as in URDF ("revolute", ...).
std::string_view toString(JointType type);

/// Limits of one joint, SI units (rad, rad/s, rad/s^2; m, m/s, m/s^2 for prismatic joints).
struct JointLimits {
  bool hasPositionLimits = true;  ///< false for continuous joints
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = 0;      ///< maximum speed
  double acceleration = 0;  ///< maximum acceleration (URDF has none: from options or a default)
  double effort = 0;        ///< maximum torque (N m) or force (N)
};

/// Kinds of link geometry.
enum class GeometryType { Mesh, Box, Cylinder, Sphere };

/// One visual or collision element of a link.
struct Geometry {
  GeometryType type = GeometryType::Box;
  Pose origin = Pose::Identity();       ///< geometry frame in the link frame
  std::string meshUri;                  ///< the mesh's file name as written in the URDF
  std::filesystem::path meshFile;       ///< that mesh resolved to a file that exists
  Eigen::Vector3d scale{1, 1, 1};       ///< mesh units to metres, per axis
  Eigen::Vector3d size{0, 0, 0};        ///< box edge lengths
  double radius = 0;                    ///< cylinder and sphere
  double length = 0;                    ///< cylinder, along its z axis, centred on its origin
  std::optional<Eigen::Vector4d> rgba;  ///< visual colour from the URDF material, if any
  /// The mesh's triangles in metres (`scale` already applied), in the geometry frame: place them
  /// with link pose * origin. Null for primitives and when meshes were not loaded
  /// (UrdfOptions::loadMeshes). Geometries naming the same file and scale share one soup.
  std::shared_ptr<const geometry::TriangleSoup> mesh;
};

/// A rigid body of the robot.
struct Link {
  std::string name;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
};

/// A joint between two links.
struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parent;              ///< parent link name
  std::string child;               ///< child link name
  Pose origin = Pose::Identity();  ///< joint frame in the parent link frame (at q = 0)
  Eigen::Vector3d axis{1, 0, 0};   ///< unit axis in the joint frame
  JointLimits limits;
};

/// A robot as described by its URDF: a tree of links and joints.
struct RobotDescription {
  std::string name;
  std::vector<Link> links;
  std::vector<Joint> joints;
};

/// Where the model sits and which part of it is planned for.
struct ModelOptions {
  std::string baseLink;                   ///< first link of the chain; empty: the tree's root
  std::string tipLink;                    ///< flange link; empty: the tree's only leaf
  Pose worldFromBase = Pose::Identity();  ///< world pose of the base link
  Pose flangeFromTcp = Pose::Identity();  ///< the tool's TCP in the tip link frame
};

/// How inverse kinematics searches.
struct IkOptions {
  double positionTolerance = 1e-7;     ///< m, residual accepted as a solution
  double orientationTolerance = 1e-6;  ///< rad
  int randomRestarts = 24;             ///< deterministic random seeds tried after the given seed
  /// Also try the random restarts when the given seed converges, and return the solution closest
  /// to the seed among all found. Without it the seed's own solution is returned when it exists.
  bool exhaustive = false;
  std::uint64_t restartSeed = 0x5eed;  ///< seed of the restart generator (repeatable results)
  int maxIterations = 500;             ///< per solve
};

/// The kinematic model. Immutable after creation and safe to share between threads.
class RobotModel {
 public:
  /// Checks the tree (unique names, one root, no loops) and the chain base -> tip (a path down
  /// the tree, every moving joint revolute, continuous or prismatic) and builds the model.
  static Result<std::shared_ptr<RobotModel>> create(RobotDescription description,
                                                    const ModelOptions& options);

  const std::string& name() const { return description_.name; }
  /// All links and joints of the tree, parents before children (the order of the description).
  const std::vector<Link>& links() const { return description_.links; }
  const std::vector<Joint>& joints() const { return description_.joints; }
  /// Index of a link in links(), or -1.
  int linkIndex(const std::string& name) const;
  /// Index of a joint in joints(), or -1.
  int jointIndex(const std::string& name) const;

  const std::string& baseLink() const { return baseLink_; }
  const std::string& tipLink() const { return tipLink_; }
  const Pose& worldFromBase() const { return worldFromBase_; }
  const Pose& flangeFromTcp() const { return flangeFromTcp_; }
  /// The same robot with another tool.
  std::shared_ptr<RobotModel> withTool(const Pose& flangeFromTcp) const;

  /// Number of moving joints on the chain: the length of every joint vector.
  std::size_t dof() const { return chainJoints_.size(); }
  /// Names of the moving chain joints, base to tip.
  const std::vector<std::string>& jointNames() const { return jointNames_; }
  /// Limits of the moving chain joints, base to tip.
  const std::vector<JointLimits>& limits() const { return limits_; }
  /// Whether every value is within its joint's limits (plus `tolerance`).
  bool withinLimits(const std::vector<double>& q, double tolerance = 1e-9) const;
  /// InvalidInput naming the first joint that is out of its limits, of the wrong count or not
  /// finite; success otherwise.
  Status checkJoints(const std::vector<double>& q, double tolerance = 1e-9) const;
  /// True when link `index` moves with some chain joint (it is a descendant of one).
  bool linkMoves(int index) const { return linkMoves_.at(static_cast<std::size_t>(index)); }

  /// World pose of every link (indexed like links()) for chain joint values `q`; joints off the
  /// chain stay at 0 (or the nearest limit). InvalidInput when q has the wrong size.
  Result<std::vector<Pose>> linkPoses(const std::vector<double>& q) const;
  /// World pose of the tip link (the flange).
  Result<Pose> flangePose(const std::vector<double>& q) const;
  /// World pose of the TCP: flange pose * flangeFromTcp.
  Result<Pose> tcpPose(const std::vector<double>& q) const;

  /// Joint values that put the TCP at `worldFromTcp`, within the joint limits, closest to `seed`
  /// (see IkOptions::exhaustive). Unreachable when no seed converges within tolerance.
  Result<std::vector<double>> inverseKinematics(const Pose& worldFromTcp,
                                                const std::vector<double>& seed,
                                                const IkOptions& options = {}) const;

 private:
  RobotModel() = default;
  Pose jointMotion(const Joint& joint, double value) const;
  Pose baseFromTip(const std::vector<double>& q) const;

  RobotDescription description_;
  std::string baseLink_, tipLink_;
  Pose worldFromBase_ = Pose::Identity();
  Pose flangeFromTcp_ = Pose::Identity();
  std::vector<int> parentJoint_;  ///< per link: index of the joint above it, or -1
  std::vector<int> jointParent_;  ///< per joint: index of its parent link
  std::vector<int> jointChild_;   ///< per joint: index of its child link
  std::vector<int> order_;        ///< joints in parent-before-child order
  std::vector<int> chain_;        ///< all joints from base to tip, in order
  std::vector<int> chainJoints_;  ///< moving joints of chain_
  std::vector<int> dofOfJoint_;   ///< per joint: its index into q, or -1
  std::vector<bool> linkMoves_;
  std::vector<std::string> jointNames_;
  std::vector<JointLimits> limits_;
  int rootLink_ = -1;
  int baseIndex_ = -1;
};

}  // namespace pdk::robot
