#pragma once
// CellScene: turns a cell (engine/cell/cell.hpp) and what happens in it into the actors of a
// SceneView: environment, bin, robot posed by forward kinematics, tool, camera frustum, part,
// named frames, grasp points, point clouds, localized poses, the chosen grasp, the planned path
// and the collision objects. No VTK type appears here.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/core/grasp.hpp"
#include "engine/core/joint.hpp"
#include "engine/core/object_pose.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

namespace pdk::robot {
class RobotModel;
}

namespace pdk::gui {

class SceneView;

/// How a point cloud is coloured.
enum class CloudColoring { Height, Intensity, Uniform };

/// Groups of actors that can be shown or hidden together.
enum class Layer {
  Environment,
  Bin,
  Robot,
  Tool,
  Camera,
  Frames,       ///< world frame and the cell's named frames
  GraspPoints,  ///< grasp point markers on the part preview
  Cloud,
  Parts,  ///< simulated parts (the twin's pile) and the part preview
  Poses,  ///< localized poses: frames, score labels, ghost parts
  Grasp,
  Path,
  Collision,  ///< the planner's obstacles: bin walls and floor, cell floor
  Reach       ///< a reach map over the bin: reachable and unreachable pick positions
};

/// A point of a reach map (engine/checks/bin_reach.hpp), drawn green or red.
struct ReachMarker {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool reachable = false;
};

/// A simulated or known part to draw at a world pose.
struct PartMarker {
  std::int64_t id = -1;
  Pose pose = Pose::Identity();
  bool attached = false;  ///< carried by the tool (drawn highlighted)
};

/// A tool drawn at a grasp (ghost), read back from its actor.
struct ShownTool {
  Pose worldFromFlange = Pose::Identity();  ///< the actor's transform (tool mesh frame = flange)
  double opacity = 1.0;
  bool pickable = true;
};

/// The scene of one cell in one SceneView. Create after the view; all calls on the GUI thread.
/// Every setter replaces what it shows and schedules a repaint.
class CellScene {
 public:
  explicit CellScene(SceneView& view);
  ~CellScene();
  CellScene(const CellScene&) = delete;
  CellScene& operator=(const CellScene&) = delete;

  /// Builds the static scene and the robot of `cell`, loading meshes and the URDF from `dataDir`.
  /// Whatever cannot be loaded is left out and reported (one message per problem) in the result's
  /// error; everything else is shown. `robot`, when given, is the cell's robot model already
  /// loaded by the caller, and the URDF is not read again. Mesh files are read once and kept
  /// while their size and time stamp stay the same, so a changed bin or pose rebuilds the scene
  /// without reading any mesh.
  Status setCell(const cell::Cell& cell, const std::filesystem::path& dataDir,
                 std::shared_ptr<const robot::RobotModel> robot = nullptr);
  /// How many mesh files the scene has read so far (the cache's misses).
  std::size_t meshFileReads() const;
  /// Uses `model` for the robot instead of loading the cell's URDF (call after setCell).
  void setRobotModel(std::shared_ptr<const robot::RobotModel> model);
  /// The robot model in use (null without a robot).
  std::shared_ptr<const robot::RobotModel> robotModel() const;
  /// Poses every robot link and the tool by forward kinematics. Ignored when the size is wrong.
  void setJointPositions(const std::vector<double>& q);
  /// The joints last shown.
  const std::vector<double>& jointPositions() const;

  /// Shows a cloud given in frame `worldFromCloud` (a capture: the camera pose), thinned by an
  /// even stride to at most `maxPoints` valid points (0: all). Returns the number shown.
  std::size_t setCloud(const PointCloud& cloud, const Pose& worldFromCloud,
                       CloudColoring coloring = CloudColoring::Height, std::size_t maxPoints = 0);
  void clearCloud();
  /// Point size of the cloud in pixels.
  void setCloudPointSize(float pixels);

  /// Localized poses: a frame, a translucent part and a label "id  score" for each.
  void setPoses(const std::vector<ObjectPose>& poses);
  /// The chosen grasp: TCP frame, approach line and the tool's outline there; nullopt clears it.
  void setGrasp(const std::optional<Grasp>& grasp);
  /// Planned path preview: a TCP polyline through world points.
  void setPath(const std::vector<Eigen::Vector3d>& tcpPoints);
  /// Adds the TCP path of a trajectory (forward kinematics of its points) to the preview.
  void addTrajectoryPath(const JointTrajectory& trajectory);
  void clearPath();
  /// Small spheres at the reach map's points (Layer::Reach), replacing the ones shown.
  void setReachMarkers(const std::vector<ReachMarker>& markers, double radius = 0.01);
  /// How many reach markers are shown, and how many of them reachable (for the tests).
  std::pair<std::size_t, std::size_t> reachMarkerCounts() const;
  /// The parts of the twin (simulated pile, carried part).
  void setParts(const std::vector<PartMarker>& parts);

  /// Shows the part alone at `partPose` (the wizard's grasp point editor).
  void showPartPreview(const Pose& partPose);
  void hidePartPreview();
  /// Markers for grasp points in the part frame, drawn on the part at `partPose`: a frame, the
  /// approach line (approachDistance along -Z) and the tool outline. Replaces earlier markers.
  void setGraspPointMarkers(const std::vector<cell::GraspPoint>& points,
                            const Pose& partPose = Pose::Identity());
  /// Adds one grasp point marker (highlighted when `selected`).
  void addGraspPointMarker(const cell::GraspPoint& point, const Pose& partPose,
                           bool selected = false);
  void clearGraspPointMarkers();
  /// The tool ghosts shown in `layer` (GraspPoints: one per grasp point marker, in the order
  /// they were added; Grasp: the chosen grasp's), read back from the actors' transforms.
  std::vector<ShownTool> toolGhosts(Layer layer) const;
  /// Camera on the part preview (at `partPose`): the part fills about half the view, so the
  /// tool ghosts near it are seen too.
  void framePartPreview(const Pose& partPose = Pose::Identity());
  /// Adds (or replaces) a labelled coordinate frame.
  void setFrame(const std::string& name, const Pose& pose, double size = 0.1);
  void removeFrame(const std::string& name);

  void setLayerVisible(Layer layer, bool visible);
  bool layerVisible(Layer layer) const;
  /// Camera looking at the bin from the front, robot in view.
  void frameCell();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pdk::gui
