#pragma once
// Reading a robot from a URDF file (urdfdom) and resolving its mesh file names.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/robot/robot_model.hpp"

namespace pdk::cell {
struct Cell;
}

namespace pdk::robot {

/// Where `package://NAME/...` mesh names are looked up.
struct PackagePaths {
  /// Explicit package folders: NAME -> folder that is the package.
  std::map<std::string, std::filesystem::path> packages;
  /// Folders that contain packages as sub-folders NAME/ (like ROS_PACKAGE_PATH entries).
  std::vector<std::filesystem::path> searchDirs;
};

/// How a URDF is turned into a RobotDescription.
struct UrdfOptions {
  PackagePaths packages;
  /// Acceleration limit per joint name (URDF has none).
  std::map<std::string, double> accelerationLimits;
  /// Joints without an entry get acceleration = factor * velocity limit (1/s): full speed is
  /// reached in 1/factor seconds.
  double defaultAccelerationFactor = 2.0;
  /// Velocity limit of joints whose URDF gives none (or 0), rad/s or m/s.
  double defaultVelocity = 1.0;
  /// When false a mesh that cannot be found is kept with an empty meshFile instead of failing.
  bool requireMeshes = true;
  /// Reads every resolved mesh (engine/geometry/mesh_loader) into Geometry::mesh. A mesh that
  /// cannot be read is a FormatError (or left null when requireMeshes is false).
  bool loadMeshes = true;
};

/// Resolves a URDF mesh file name: `package://NAME/rest` through `packages` (explicit folders,
/// then searchDirs/NAME, then a folder named NAME above `urdfDir`), `file:///abs` or
/// `file://rel`, absolute paths and paths relative to `urdfDir`. NotFound lists what was tried.
Result<std::filesystem::path> resolveMeshUri(const std::string& uri,
                                             const std::filesystem::path& urdfDir,
                                             const PackagePaths& packages);

/// Parses URDF text; mesh names are resolved relative to `urdfDir`. FormatError carries the
/// parser's message.
Result<RobotDescription> parseUrdf(const std::string& xml, const std::filesystem::path& urdfDir,
                                   const UrdfOptions& options = {});

/// Reads and parses a URDF file.
Result<RobotDescription> readUrdf(const std::filesystem::path& file,
                                  const UrdfOptions& options = {});

/// Reads a URDF file and builds the model of its base -> tip chain.
Result<std::shared_ptr<RobotModel>> loadUrdf(const std::filesystem::path& file,
                                             const ModelOptions& model,
                                             const UrdfOptions& options = {});

/// Package folders named by $PDK_PACKAGE_PATH and $ROS_PACKAGE_PATH (':'-separated).
std::vector<std::filesystem::path> packageSearchDirsFromEnvironment();

/// The robot of a cell: its URDF (cell.robot.urdf, relative to `dataDir`), chain
/// cell.robot.baseLink -> tipLink, placed at cell.robot.basePose, with the tool's TCP
/// (cell.tool.flangeFromTcp). Packages are searched in `packages`, then in the cell's
/// cell.robot.packagePaths (relative to `dataDir` unless absolute), `dataDir`, `dataDir`/models
/// and the environment's package paths. NotFound when the cell has no URDF.
Result<std::shared_ptr<RobotModel>> loadRobotModel(const cell::Cell& cell,
                                                   const std::filesystem::path& dataDir,
                                                   const PackagePaths& packages = {});

}  // namespace pdk::robot
