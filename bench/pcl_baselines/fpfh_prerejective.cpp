// FPFH + SampleConsensusPrerejective + ICP (after PCL's robust pose estimation tutorial).
#include <pcl/features/fpfh_omp.h>
#include <pcl/registration/sample_consensus_prerejective.h>

#include "bench/pcl_baselines/pcl_common.hpp"

namespace pdk::bench {

namespace {

constexpr double kLeaf = 0.005, kFeatureRadius = 0.025;

using Features = pcl::PointCloud<pcl::FPFHSignature33>;

Features::Ptr describe(const Cloud::Ptr& cloud, int threads) {
  pcl::FPFHEstimationOMP<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> fpfh(threads);
  fpfh.setRadiusSearch(kFeatureRadius);
  fpfh.setInputCloud(cloud);
  fpfh.setInputNormals(cloud);
  Features::Ptr out(new Features);
  fpfh.compute(*out);
  return out;
}

class FpfhPrerejective : public Localization {
 public:
  explicit FpfhPrerejective(const BaselineSettings& s) : s_(s) {}
  Status configure(const nlohmann::json&, const ServiceContext& context) override {
    auto model = modelCloud(context, 0.001, &diameter_);
    if (!model) return std::unexpected(model.error());
    fine_ = voxelised(*model, s_.sceneLeaf, 2.5 * s_.sceneLeaf, s_.threads);
    coarse_ = voxelised(*model, kLeaf, 2 * kLeaf, s_.threads);
    features_ = describe(coarse_, s_.threads);
    bin_ = context.cell->bin;
    return {};
  }

  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token) override {
    const auto scene = sceneCloud(frame, bin_, diameter_, s_.sceneLeaf, s_.threads);
    std::vector<ObjectPose> out;
    if (scene->size() < 10) return out;
    const auto coarse = voxelised(scene, kLeaf, 2 * kLeaf, s_.threads);
    const auto features = describe(coarse, s_.threads);
    pcl::SampleConsensusPrerejective<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> align;
    align.setInputSource(coarse_);
    align.setSourceFeatures(features_);
    align.setInputTarget(coarse);
    align.setTargetFeatures(features);
    align.setMaximumIterations(50000);
    align.setNumberOfSamples(3);
    align.setCorrespondenceRandomness(5);
    align.setSimilarityThreshold(0.9f);
    align.setMaxCorrespondenceDistance(2.5 * kLeaf);
    align.setInlierFraction(0.25f);
    Cloud aligned;
    align.align(aligned);
    if (!align.hasConverged()) return out;
    const Eigen::Matrix4f pose =
        refineIcp(fine_, scene, align.getFinalTransformation(), 2.5 * s_.sceneLeaf);
    pcl::KdTreeFLANN<pcl::PointNormal> tree;
    tree.setInputCloud(scene);
    const double score = inlierShare(fine_, tree, pose, s_.inlierDistance);
    if (score < s_.minInliers) return out;
    ObjectPose o;
    o.pose = frame.worldFromCamera * Pose(pose.cast<double>());
    o.score = score;
    out.push_back(o);
    return out;
  }

 private:
  BaselineSettings s_;
  double diameter_ = 0;
  Cloud::Ptr fine_, coarse_;
  Features::Ptr features_;
  cell::Bin bin_;
};

}  // namespace

std::unique_ptr<Localization> makeFpfhPrerejective(const BaselineSettings& settings) {
  return std::make_unique<FpfhPrerejective>(settings);
}

}  // namespace pdk::bench
