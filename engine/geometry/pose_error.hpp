#pragma once
// How far apart two poses of one part are, the way the BOP benchmark measures it: MSSD, the
// maximum distance between the part's surface points under the two poses, minimised over the
// part's symmetries. `pdk eval` judges detections with it and the runner judges picks.

#include <vector>

#include <Eigen/Core>

#include "engine/cell/cell.hpp"
#include "engine/core/pose.hpp"

namespace pdk::geometry {

/// MSSD (BOP 2019) between `estimate` and `truth` of a part with the given model vertices (m)
/// and symmetry transforms (model frame; identity included or not, it is always tried).
double mssd(const Pose& estimate, const Pose& truth, const std::vector<Eigen::Vector3d>& vertices,
            const std::vector<Pose>& symmetries);

/// The model-frame transforms that map the part onto itself: identity, the n-fold rotations
/// about z, or 1-degree steps about z for a body of revolution.
std::vector<Pose> symmetryTransforms(const cell::Symmetry& symmetry);

/// Largest distance between two of the vertices (m), exact for up to a few thousand vertices.
double diameter(const std::vector<Eigen::Vector3d>& vertices);

}  // namespace pdk::geometry
