#include "bench/pcl_baselines/pcl_common.hpp"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/icp.h>

#include "engine/perception/floor_estimate.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/roi.hpp"

namespace pdk::bench {

namespace lc = plugins::localization_common;

Result<Cloud::Ptr> modelCloud(const ServiceContext& context, double spacing, double* diameter) {
  if (!context.cell || context.cell->part.mesh.empty())
    return fail(ErrorCode::InvalidInput, "the baseline needs the cell's part model");
  const auto& part = context.cell->part;
  auto surface = lc::loadModelSurface(context.resolve(part.mesh), part.meshScale);
  if (!surface) return std::unexpected(surface.error());
  auto model = lc::sampleModel(*surface, spacing, part.symmetry);
  if (!model) return std::unexpected(model.error());
  Cloud::Ptr out(new Cloud);
  for (std::size_t i = 0; i < model->points.size(); ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() = model->points[i];
    p.getNormalVector3fMap() = model->normals[i];
    out->push_back(p);
  }
  if (diameter) *diameter = model->diameter;
  return out;
}

Cloud::Ptr voxelised(const Cloud::Ptr& cloud, double leaf, double normalRadius, int threads) {
  pcl::VoxelGrid<pcl::PointNormal> grid;
  grid.setInputCloud(cloud);
  grid.setLeafSize(float(leaf), float(leaf), float(leaf));
  Cloud::Ptr out(new Cloud);
  grid.filter(*out);
  pcl::NormalEstimationOMP<pcl::PointNormal, pcl::PointNormal> normals(threads);
  normals.setInputCloud(out);
  normals.setRadiusSearch(normalRadius);
  normals.setViewPoint(0, 0, 0);
  normals.compute(*out);
  Cloud::Ptr valid(new Cloud);
  for (const auto& p : *out)
    if (std::isfinite(p.normal_x)) valid->push_back(p);
  return valid;
}

Cloud::Ptr sceneCloud(const Frame& frame, const cell::Bin& bin, double diameter, double leaf,
                      int threads) {
  const auto floor = perception::estimateFloor(frame.cloud, bin, frame.worldFromCamera);
  const double cut = perception::floorCutHeight(floor, {4.0, 0.001, 0.005});
  const auto roi = lc::binRoi(bin, frame.worldFromCamera, 0.005, cut, diameter);
  Cloud::Ptr raw(new Cloud);
  for (const auto& q : frame.cloud.points) {
    if (!q.allFinite() || (roi && !roi->contains(q))) continue;
    pcl::PointNormal p;
    p.getVector3fMap() = q;
    raw->push_back(p);
  }
  return voxelised(raw, leaf, 2.5 * leaf, threads);
}

Eigen::Matrix4f refineIcp(const Cloud::Ptr& model, const Cloud::Ptr& scene,
                          const Eigen::Matrix4f& guess, double maxDistance) {
  pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal> icp;
  icp.setInputSource(model);
  icp.setInputTarget(scene);
  icp.setMaxCorrespondenceDistance(maxDistance);
  icp.setMaximumIterations(30);
  icp.setTransformationEpsilon(1e-8);
  Cloud aligned;
  icp.align(aligned, guess);
  return icp.hasConverged() ? icp.getFinalTransformation() : guess;
}

double inlierShare(const Cloud::Ptr& model, const pcl::KdTreeFLANN<pcl::PointNormal>& sceneTree,
                   const Eigen::Matrix4f& pose, double distance) {
  if (model->empty()) return 0;
  std::vector<int> index(1);
  std::vector<float> sq(1);
  std::size_t in = 0;
  const float limit = float(distance * distance);
  for (const auto& m : *model) {
    pcl::PointNormal p;
    p.getVector3fMap() = (pose * m.getVector4fMap()).head<3>();
    if (sceneTree.nearestKSearch(p, 1, index, sq) > 0 && sq[0] <= limit) ++in;
  }
  return double(in) / double(model->size());
}

}  // namespace pdk::bench
