#pragma once
// Voting of Drost et al.: each scene reference point pairs with its neighbours, looks the pairs
// up in the model's hash table and votes for (model point, alpha); the peaks become poses, which
// are clustered (over the part's symmetries) into hypotheses ranked by their votes.

#include <stop_token>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/pose.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/scene_cloud.hpp"
#include "plugins/localization_ppf/ppf_model.hpp"

namespace pdk::plugins::localization_ppf {

/// Voting and clustering settings (SI units).
struct VotingOptions {
  double referenceFraction = 0.2;  ///< share of scene points used as references
  int peaksPerReference = 2;
  double clusterDistance = 0.015;  ///< m, between the poses' model centroids
  double clusterAngle = 0.52;      ///< rad, over the symmetries
  int maxClusters = 200;
  int threads = 2;
};

/// A pose hypothesis: camera from model, with the votes of its cluster.
struct Hypothesis {
  Pose cameraFromModel = Pose::Identity();
  int votes = 0;
};

/// Hypotheses, most votes first. Aborted when `stop` is requested.
Result<std::vector<Hypothesis>> voteAndCluster(const PpfModel& ppf,
                                               const localization_common::ModelCloud& model,
                                               const localization_common::OrientedPoints& scene,
                                               const VotingOptions& options, std::stop_token stop);

}  // namespace pdk::plugins::localization_ppf
