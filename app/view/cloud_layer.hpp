#pragma once
// Private to app/view: a point cloud as one VTK actor, refilled in place for fast updates.

#include <map>
#include <optional>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Core>

#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

class vtkRenderer;

namespace pdk::gui {

enum class CloudColoring;

/// The cloud's actor; set() copies the valid points into world coordinates and colours them.
class CloudLayer {
 public:
  CloudLayer();
  vtkActor* actor() const { return actor_; }
  /// Replaces the points; NaN points are skipped, and every n-th valid point is kept when there
  /// are more than `maxPoints` (0: no limit). Returns the number of points shown.
  std::size_t set(const PointCloud& cloud, const Pose& worldFromCloud, CloudColoring coloring,
                  std::size_t maxPoints = 0);
  void clear();
  void setPointSize(float size);
  /// Height colouring spans the heights of the points inside this box (the bin's inner volume:
  /// origin at the centre of the floor, z up, `size` = inner length, width, height), so the parts
  /// get the whole colour ramp and walls and rim do not stretch it (1st..99th percentile of the
  /// heights inside). Without a box, or with too few points in it, the middle of the cloud's
  /// footprint (15% off every side) stands in for the bin's inside; then all points.
  void setHeightVolume(const Pose& worldFromVolume, const Eigen::Vector3d& size);
  void clearHeightVolume() { volume_.reset(); }
  /// World heights (z, metres) that the last Height colouring mapped to the two ends of the ramp.
  std::pair<float, float> heightRange() const { return heightRange_; }

  /// Screen-space level of detail (on by default): a cloud with many more points than pixels
  /// under it is drawn with an even random subset that still puts kPointsPerCell points on every
  /// point-sized cell of its screen footprint, so the picture stays the same; zoomed in, every
  /// point is drawn. Off: every point, every frame.
  void setLevelOfDetail(bool on);
  /// Points drawn in the last frame (all of them without level of detail).
  std::size_t pointsDrawn() const { return pointsDrawn_; }
  /// Called by the cloud's actor before it draws: picks the level for this view.
  void chooseLevel(vtkRenderer* renderer);

  /// Points per point-sized screen cell the level of detail keeps at least.
  static constexpr double kPointsPerCell = 4.0;

 private:
  struct Volume {
    Pose volumeFromWorld;
    Eigen::Vector3d size;
  };
  std::pair<float, float> robustHeightRange(const float* xyz, std::size_t n) const;
  /// The vertex cells of `level` for the current point count (cached).
  vtkSmartPointer<vtkCellArray> levelVerts(int level);

  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkFloatArray> coords_;         ///< reused while the point count stays
  vtkSmartPointer<vtkUnsignedCharArray> colors_;  ///< reused while the point count stays
  vtkIdType vertexCount_ = -1;
  bool lod_ = true;
  int level_ = 0;  ///< drawn: points with hash % 2^level == 0
  std::map<int, vtkSmartPointer<vtkCellArray>> levelVerts_;  ///< vertex cells per level (this n)
  std::size_t pointsDrawn_ = 0;
  double bounds_[6] = {0, -1, 0, -1, 0, -1};
  std::optional<Volume> volume_;
  std::pair<float, float> heightRange_{0.0f, 1.0f};
};

}  // namespace pdk::gui
