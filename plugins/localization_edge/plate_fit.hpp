#pragma once
// 3D stage of edge matching: the pixels inside a 2D box are back-projected through the organized
// cloud, a plane is fitted by PCA (normal = smallest eigenvector), the contour is intersected
// with that plane and boxed again in metric plane coordinates, giving the plate's 6-DOF pose.

#include <optional>

#include "engine/core/frame.hpp"
#include "engine/core/pose.hpp"
#include "plugins/localization_edge/edge_candidates.hpp"
#include "plugins/localization_edge/plate_footprint.hpp"

namespace pdk::plugins::localization_edge {

/// A plate hypothesis in the world frame.
struct PlateFit {
  Pose worldFromModel = Pose::Identity();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< top face normal, towards the camera
  Eigen::Vector3d topCentre = Eigen::Vector3d::Zero();
  Eigen::Vector3d lengthAxis = Eigen::Vector3d::UnitX();  ///< in-plane long direction
  double length = 0, width = 0;  ///< measured rectangle, m
  double planeFraction = 0;      ///< share of the box's measured pixels on the plane
  double planeRms = 0;           ///< RMS distance of those pixels' points to the plane, m
  std::size_t planePoints = 0;
};

/// The plate pose of `candidate`, or nothing when too few of its pixels hold measurements.
std::optional<PlateFit> fitPlate(const EdgeCandidate& candidate, const Frame& frame,
                                 const PlateFootprint& footprint, double planeTolerance);

}  // namespace pdk::plugins::localization_edge
