#pragma once
// Private to app/view: a point cloud as one VTK actor, refilled in place for fast updates.

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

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

 private:
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkActor> actor_;
  vtkIdType vertexCount_ = -1;
};

}  // namespace pdk::gui
