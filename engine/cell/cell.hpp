#pragma once
// The cell model: everything physical about a picking cell, as stored in cell.json.

#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/core/camera.hpp"
#include "engine/core/pose.hpp"

namespace pdk::cell {

/// A mesh file placed in the world. Paths are relative to the archive's data folder.
struct MeshPlacement {
  std::string name;
  std::string mesh;                  ///< e.g. "models/environment/table.stl"
  Pose pose = Pose::Identity();      ///< world pose of the mesh's origin
  double scale = 1.0;                ///< mesh units to metres (0.001 for a mesh in mm)
};

/// An open box with walls: the container the parts lie in.
struct Bin {
  Pose pose = Pose::Identity();          ///< world pose of the centre of the inner floor
  Eigen::Vector3d innerSize{0.6, 0.4, 0.25};  ///< inner length (x), width (y), height (z) in m
  double wallThickness = 0.01;
  double floorThickness = 0.01;
};

/// How the robot base is mounted. Anything but Custom is checked against the base pose.
enum class Mounting {
  Custom,   ///< any base pose
  Floor,    ///< base +Z up
  Ceiling,  ///< base +Z down (hanging)
  Wall      ///< base +Z horizontal
};

/// The robot arm and where it stands.
struct Robot {
  std::string urdf;                  ///< URDF path relative to the data folder
  std::string baseLink;              ///< first link of the planning chain (empty: URDF root)
  std::string tipLink;               ///< flange link the tool is mounted on
  Pose basePose = Pose::Identity();  ///< world pose of the base link (floor, wall, ceiling)
  Mounting mounting = Mounting::Custom;
  /// Folders that hold URDF packages (`package://NAME/...` is looked up in DIR/NAME), relative to
  /// the data folder unless absolute; searched before $PDK_PACKAGE_PATH.
  std::vector<std::string> packagePaths;
};

/// A base pose for a mounting at `position`: floor (turned `yaw` about world Z), ceiling (the
/// same turned upside down about the base X axis) or wall (base +Z horizontal, pointing along
/// world direction `yaw`). Custom and Floor give the same pose.
inline Pose mountedBasePose(Mounting mounting, const Eigen::Vector3d& position, double yaw) {
  Pose pose = Pose::Identity();
  pose.translation() = position;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (mounting == Mounting::Ceiling)
    pose.linear() = turn * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  else if (mounting == Mounting::Wall)
    pose.linear() = turn * Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  else
    pose.linear() = turn;
  return pose;
}

/// Kinds of end-effector.
enum class ToolKind { Vacuum, Magnet, ParallelJaw };

/// The end-effector on the flange.
struct Tool {
  std::string name;
  ToolKind kind = ToolKind::Vacuum;
  std::string mesh;                    ///< visual and collision mesh, flange frame
  double meshScale = 1.0;
  Pose flangeFromTcp = Pose::Identity();  ///< TCP in the flange frame; +Z points out of the tool
  double contactRadius = 0.02;         ///< vacuum cup or magnet face radius, m
  double maxOpening = 0.08;            ///< parallel jaw: stroke, m
  double fingerThickness = 0.01;       ///< parallel jaw: finger width along the closing axis, m
};

/// The 3D sensor.
struct Camera {
  std::string model;                     ///< free text, e.g. "structured light 1280x1024"
  CameraIntrinsics intrinsics;
  Pose worldFromCamera = Pose::Identity();  ///< camera frame: +Z viewing direction
  double projectorBaseline = 0.1;        ///< m, projector offset along camera +X
};

/// A place on the part where the tool may grip.
struct GraspPoint {
  std::string name;  ///< for the user and logs; may be empty
  /// Pose in the part frame; the TCP goes here with its +Z axis along `pose`'s +Z (into the part).
  /// In cell.json either "pose", or "position" and "approach" (the +Z direction, part frame).
  Pose pose = Pose::Identity();
  double approachDistance = 0.08;  ///< pre-pick offset along -Z, m
  double tiltTolerance = 0.0;      ///< rad the approach may tilt away from the part normal, [0, pi/2]
  double rotationTolerance = 0.0;  ///< rad of free rotation about the approach axis, [0, pi]
  int priority = 0;                ///< higher first

  /// Position of the grasp point in the part frame.
  Eigen::Vector3d position() const { return pose.translation(); }
  /// Unit approach direction (the TCP's +Z, into the part) in the part frame.
  Eigen::Vector3d approach() const { return pose.linear().col(2); }
};

/// Rotational symmetry of a part about its model z axis.
struct Symmetry {
  int discreteOrder = 1;    ///< n-fold symmetry about z (1 = none)
  bool continuous = false;  ///< a body of revolution about z
};

/// The part to pick.
struct Part {
  std::string name;
  std::string mesh;            ///< CAD model (STL/OBJ/PLY) relative to the data folder
  double meshScale = 0.001;    ///< mesh units to metres
  double massKg = 0.2;
  Symmetry symmetry;
  std::vector<GraspPoint> graspPoints;
};

/// A whole cell.
struct Cell {
  std::string name;
  std::vector<MeshPlacement> environment;
  Bin bin;
  Robot robot;
  Tool tool;
  Camera camera;
  Part part;
  std::vector<double> homeJoints;  ///< joint positions of the home pose
  std::vector<double> dropJoints;  ///< joint positions over the drop place
  std::map<std::string, Pose> frames;  ///< named frames for the user (e.g. "conveyor")
};

std::string_view toString(ToolKind kind);
std::string_view toString(Mounting mounting);

}  // namespace pdk::cell
