#pragma once
// PCL's two classic model-based pipelines as Localization services, for the peer comparison of
// bench/README.md (bench_pcl_baselines): SHOT descriptors with geometric-consistency grouping
// (the PCL correspondence-grouping tutorial) and FPFH features with SampleConsensusPrerejective
// (the PCL alignment tutorial), each refined by PCL's ICP. PCL stays inside the .cpp files.

#include <memory>

#include "engine/services/localization.hpp"

namespace pdk::bench {

/// What both pipelines share: the part model and the scene crop (the same bin ROI and measured
/// floor cut PPFLocalization uses by default), in metres.
struct BaselineSettings {
  double sceneLeaf = 0.002;      ///< m: voxel grid of the scene ICP and scoring use
  double minInliers = 0.25;      ///< share of the model's points within inlierDistance after ICP
  double inlierDistance = 0.002; ///< m
  int threads = 2;
};

/// SHOT (radius 20 mm, local frame 15 mm) on 5 mm uniform keypoints of model and scene, nearest
/// descriptor matches (squared distance < 0.25), GeometricConsistencyGrouping (5 mm, 5 votes),
/// ICP per instance; instances closer than a fifth of the diameter to a better one are dropped.
std::unique_ptr<Localization> makeShotGc(const BaselineSettings& settings);

/// FPFH (radius 25 mm) on 5 mm voxel grids, SampleConsensusPrerejective (50000 iterations, 3
/// samples, 5 nearest features, 0.9 edge similarity, 12.5 mm inlier distance, 25 % inliers),
/// then ICP: one pose per frame, as the method gives.
std::unique_ptr<Localization> makeFpfhPrerejective(const BaselineSettings& settings);

}  // namespace pdk::bench
