#pragma once
// The plate as edge matching sees it: a rectangle of known length and width, a thickness, and
// the model axes they lie along.

#include <filesystem>

#include <Eigen/Core>

#include "engine/core/error.hpp"

namespace pdk::plugins::localization_edge {

/// Footprint of a thin part, from its model's axis-aligned bounds.
struct PlateFootprint {
  double length = 0, width = 0, thickness = 0;  ///< m, length >= width >= thickness
  int lengthAxis = 0, widthAxis = 1, normalAxis = 2;  ///< model axes (0 x, 1 y, 2 z)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< bounds centre, model frame
};

/// Reads the mesh and measures it. InvalidInput when the part is not thin: its thickness is
/// more than `maxThicknessRatio` of its width (edge matching needs a plate).
Result<PlateFootprint> plateFootprint(const std::filesystem::path& mesh, double scale,
                                      double maxThicknessRatio = 0.25);

}  // namespace pdk::plugins::localization_edge
