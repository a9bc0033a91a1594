#pragma once
// FCL checks of a gripper against the bin and the scene cloud. A tool is a few convex shapes in
// the TCP frame; because the tool moves along its own approach axis (TCP +Z) from pre-pick to
// pick, each shape's swept volume is the same shape stretched back along -Z, which is checked
// exactly instead of at sampled positions.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

namespace pdk::plugins::gripper {

/// One convex piece of a tool, in the TCP frame.
struct ToolShape {
  enum class Kind { Box, Cylinder } kind = Kind::Box;
  std::string name;                      ///< for messages, e.g. "left finger"
  Pose tcpFromShape = Pose::Identity();  ///< shape centre; a cylinder's axis is its z
  Eigen::Vector3d size{0, 0, 0};         ///< box edge lengths
  double radius = 0;                     ///< cylinder
  double length = 0;                     ///< cylinder, along z, centred
  /// Whether the padding also grows the shape's front (its +z end). A suction cup's or magnet's
  /// face is meant to touch the part, so padding in front of it would keep the face off thin
  /// parts lying on the floor; a finger's tip is padded.
  bool padFront = true;
};

/// The shape swept by moving it `distance` m along the TCP's -Z axis and grown by `padding` m
/// (not at the front where `padFront` is false).
/// Its z extent must be along TCP z (boxes and cylinders aligned with the approach).
ToolShape sweptAlongApproach(const ToolShape& shape, double distance, double padding);

/// The bin (walls and floor as FCL boxes) and, once set, an occupancy octree of the scene.
class ToolCollision {
 public:
  explicit ToolCollision(const cell::Bin& bin);
  ~ToolCollision();
  ToolCollision(const ToolCollision&) = delete;
  ToolCollision& operator=(const ToolCollision&) = delete;

  /// The first bin wall or floor that `shape` at world pose `worldFromTcp` overlaps, if any.
  std::optional<std::string> hitsBin(const ToolShape& shape, const Pose& worldFromTcp) const;

  /// Sets the part's mesh (part frame, metres) for `partNearBin`.
  void setPartMesh(const std::vector<Eigen::Vector3d>& vertices,
                   const std::vector<std::array<std::uint32_t, 3>>& triangles);
  /// The bin walls and floor whose boxes, grown by `padding` m on every side (as the planner
  /// pads its obstacles), the part's mesh at `worldFromPart` overlaps, by name; empty without a
  /// part mesh.
  std::vector<std::string> partNearBin(const Pose& worldFromPart, double padding) const;

  /// Replaces the scene octree by the world-frame cloud at `resolution` m (empty cloud: none).
  void setScene(const PointCloud& worldCloud, double resolution);
  /// Whether a scene octree is set.
  bool hasScene() const;
  /// Number of occupied scene voxels that `shape` overlaps, not counting voxels whose contact
  /// point lies inside `ignore` (a box in the world frame: the part being picked).
  std::size_t sceneContacts(const ToolShape& shape, const Pose& worldFromTcp,
                            const Pose& worldFromIgnoreBox, const Eigen::Vector3d& ignoreSize,
                            std::size_t maxContacts = 200) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pdk::plugins::gripper
