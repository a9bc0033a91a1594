// SHOT + geometric consistency + ICP (after PCL's correspondence-grouping tutorial).
#include <algorithm>

#include <pcl/correspondence.h>
#include <pcl/features/shot_omp.h>
#include <pcl/filters/uniform_sampling.h>
#include <pcl/recognition/cg/geometric_consistency.h>

#include "bench/pcl_baselines/pcl_common.hpp"

namespace pdk::bench {

namespace {

constexpr double kKeypointSpacing = 0.005, kDescriptorRadius = 0.02, kFrameRadius = 0.015;
constexpr double kGroupSize = 0.005;
constexpr int kGroupVotes = 5;

using Descriptors = pcl::PointCloud<pcl::SHOT352>;

Cloud::Ptr keypoints(const Cloud::Ptr& cloud) {
  pcl::UniformSampling<pcl::PointNormal> sampling;
  sampling.setInputCloud(cloud);
  sampling.setRadiusSearch(kKeypointSpacing);
  Cloud::Ptr out(new Cloud);
  sampling.filter(*out);
  return out;
}

Descriptors::Ptr describe(const Cloud::Ptr& keys, const Cloud::Ptr& surface, int threads) {
  pcl::SHOTEstimationOMP<pcl::PointNormal, pcl::PointNormal, pcl::SHOT352> shot(threads);
  shot.setRadiusSearch(kDescriptorRadius);
  shot.setLRFRadius(kFrameRadius);
  shot.setInputCloud(keys);
  shot.setInputNormals(surface);
  shot.setSearchSurface(surface);
  Descriptors::Ptr out(new Descriptors);
  shot.compute(*out);
  return out;
}

class ShotGc : public Localization {
 public:
  explicit ShotGc(const BaselineSettings& s) : s_(s) {}
  Status configure(const nlohmann::json&, const ServiceContext& context) override {
    auto model = modelCloud(context, 0.001, &diameter_);
    if (!model) return std::unexpected(model.error());
    model_ = voxelised(*model, s_.sceneLeaf, 2.5 * s_.sceneLeaf, s_.threads);
    modelKeys_ = keypoints(model_);
    modelDescriptors_ = describe(modelKeys_, model_, s_.threads);
    match_.setInputCloud(modelDescriptors_);
    bin_ = context.cell->bin;
    return {};
  }

  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token) override {
    const auto scene = sceneCloud(frame, bin_, diameter_, s_.sceneLeaf, s_.threads);
    std::vector<ObjectPose> out;
    if (scene->size() < 10) return out;
    const auto keys = keypoints(scene);
    const auto descriptors = describe(keys, scene, s_.threads);
    pcl::CorrespondencesPtr matches(new pcl::Correspondences);
    std::vector<int> index(1);
    std::vector<float> sq(1);
    for (std::size_t i = 0; i < descriptors->size(); ++i) {
      if (!std::isfinite(descriptors->at(i).descriptor[0])) continue;
      if (match_.nearestKSearch(descriptors->at(i), 1, index, sq) == 1 && sq[0] < 0.25f)
        matches->emplace_back(index[0], static_cast<int>(i), sq[0]);
    }
    pcl::GeometricConsistencyGrouping<pcl::PointNormal, pcl::PointNormal> grouping;
    grouping.setGCSize(kGroupSize);
    grouping.setGCThreshold(kGroupVotes);
    grouping.setInputCloud(modelKeys_);
    grouping.setSceneCloud(keys);
    grouping.setModelSceneCorrespondences(matches);
    std::vector<Eigen::Matrix4f, Eigen::aligned_allocator<Eigen::Matrix4f>> poses;
    std::vector<pcl::Correspondences> groups;
    grouping.recognize(poses, groups);
    pcl::KdTreeFLANN<pcl::PointNormal> tree;
    tree.setInputCloud(scene);
    struct Found {
      Eigen::Matrix4f pose;
      double score;
    };
    std::vector<Found> found;
    for (const auto& guess : poses) {
      const Eigen::Matrix4f pose = refineIcp(model_, scene, guess, 2.5 * s_.sceneLeaf);
      const double score = inlierShare(model_, tree, pose, s_.inlierDistance);
      if (score >= s_.minInliers) found.push_back({pose, score});
    }
    std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.score > b.score; });
    std::vector<Found> kept;
    for (const auto& f : found)
      if (std::none_of(kept.begin(), kept.end(), [&](const Found& k) {
            return (k.pose.block<3, 1>(0, 3) - f.pose.block<3, 1>(0, 3)).norm() < 0.2 * diameter_;
          }))
        kept.push_back(f);
    for (std::size_t i = 0; i < kept.size(); ++i) {
      ObjectPose o;
      o.id = static_cast<std::int64_t>(i);
      o.pose = frame.worldFromCamera * Pose(kept[i].pose.cast<double>());
      o.score = kept[i].score;
      out.push_back(o);
    }
    return out;
  }

 private:
  BaselineSettings s_;
  double diameter_ = 0;
  Cloud::Ptr model_, modelKeys_;
  Descriptors::Ptr modelDescriptors_;
  pcl::KdTreeFLANN<pcl::SHOT352> match_;
  cell::Bin bin_;
};

}  // namespace

std::unique_ptr<Localization> makeShotGc(const BaselineSettings& settings) {
  return std::make_unique<ShotGc>(settings);
}

}  // namespace pdk::bench
