#pragma once
// Shared by the PCL pipelines (bench-internal, PCL types): the cropped scene and the sampled
// model as PCL clouds with normals, ICP, and the inlier score.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/kdtree/kdtree_flann.h>

#include "bench/pcl_baselines/pcl_pipelines.hpp"
#include "engine/cell/cell.hpp"
#include "engine/core/frame.hpp"

namespace pdk::bench {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

/// The part model sampled on its surface at `spacing` with outward normals (camera frame of none).
Result<Cloud::Ptr> modelCloud(const ServiceContext& context, double spacing, double* diameter);

/// The frame's points inside the bin (PPFLocalization's default crop: 5 mm wall margin, the
/// measured floor cut), voxelised at `leaf` with normals (radius 2.5 leaves) facing the camera.
Cloud::Ptr sceneCloud(const Frame& frame, const cell::Bin& bin, double diameter, double leaf,
                      int threads);

/// `cloud` on a voxel grid of `leaf` (normals re-estimated within `normalRadius`, facing the
/// origin).
Cloud::Ptr voxelised(const Cloud::Ptr& cloud, double leaf, double normalRadius, int threads);

/// ICP of `model` onto `scene` from `guess` (camera from model); the refined pose.
Eigen::Matrix4f refineIcp(const Cloud::Ptr& model, const Cloud::Ptr& scene,
                          const Eigen::Matrix4f& guess, double maxDistance);

/// Share of `model`'s points within `distance` of a scene point at `pose`.
double inlierShare(const Cloud::Ptr& model, const pcl::KdTreeFLANN<pcl::PointNormal>& sceneTree,
                   const Eigen::Matrix4f& pose, double distance);

}  // namespace pdk::bench
