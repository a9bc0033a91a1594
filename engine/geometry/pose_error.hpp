#pragma once
// How far apart two poses of one part are, the way the BOP benchmark measures it: MSSD, the
// maximum distance between the part's surface points under the two poses, minimised over the
// part's symmetries. `pdk eval` judges detections with it and the runner judges picks.

#include <vector>

#include <Eigen/Core>

#include "engine/core/pose.hpp"

namespace pdk::geometry {

/// MSSD (BOP 2019) between `estimate` and `truth` of a part with the given model vertices (m)
/// and symmetry transforms (model frame, as part_geometry's symmetryTransforms gives them;
/// identity included or not, it is always tried).
double mssd(const Pose& estimate, const Pose& truth, const std::vector<Eigen::Vector3d>& vertices,
            const std::vector<Pose>& symmetries);

}  // namespace pdk::geometry
