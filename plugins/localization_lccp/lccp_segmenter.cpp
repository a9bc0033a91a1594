#include "plugins/localization_lccp/lccp_segmenter.hpp"

#include <algorithm>
#include <map>

#include <pcl/point_types.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

namespace pdk::plugins::localization_lccp {

std::vector<std::vector<std::uint32_t>> segmentScene(
    const localization_common::OrientedPoints& scene, const LccpSettings& s) {
  using Point = pcl::PointXYZ;
  std::vector<std::vector<std::uint32_t>> segments;
  if (scene.points.size() < 10) return segments;
  auto cloud = pcl::make_shared<pcl::PointCloud<Point>>();
  auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  cloud->reserve(scene.points.size());
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    const auto& p = scene.points[i];
    const auto& n = scene.normals[i];
    cloud->push_back(Point(p.x(), p.y(), p.z()));
    normals->push_back(pcl::Normal(n.x(), n.y(), n.z()));
  }

  pcl::SupervoxelClustering<Point> supervoxels(static_cast<float>(s.voxelResolution),
                                               static_cast<float>(s.seedResolution));
  supervoxels.setUseSingleCameraTransform(false);  // even voxels: the bin is seen at one depth
  supervoxels.setInputCloud(cloud);
  supervoxels.setNormalCloud(normals);
  supervoxels.setColorImportance(static_cast<float>(s.colorImportance));
  supervoxels.setSpatialImportance(static_cast<float>(s.spatialImportance));
  supervoxels.setNormalImportance(static_cast<float>(s.normalImportance));
  std::map<std::uint32_t, pcl::Supervoxel<Point>::Ptr> clusters;
  supervoxels.extract(clusters);
  if (clusters.empty()) return segments;
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  supervoxels.getSupervoxelAdjacency(adjacency);

  pcl::LCCPSegmentation<Point> lccp;
  lccp.setConcavityToleranceThreshold(static_cast<float>(s.concavityTolerance));
  lccp.setSanityCheck(true);
  lccp.setSmoothnessCheck(s.smoothnessCheck, static_cast<float>(s.voxelResolution),
                          static_cast<float>(s.seedResolution), 0.1f);
  lccp.setKFactor(0);
  lccp.setMinSegmentSize(static_cast<std::uint32_t>(s.minSegmentSupervoxels));
  lccp.setInputSupervoxels(clusters, adjacency);
  lccp.segment();

  // The labelled cloud holds the input points in order, each with its supervoxel (0: none).
  pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = supervoxels.getLabeledCloud();
  lccp.relabelCloud(*labelled);
  std::map<std::uint32_t, std::vector<std::uint32_t>> bySegment;
  for (std::size_t i = 0; i < labelled->size() && i < scene.points.size(); ++i) {
    const std::uint32_t label = (*labelled)[i].label;
    if (label != 0) bySegment[label].push_back(static_cast<std::uint32_t>(i));
  }
  for (auto& [label, indices] : bySegment) segments.push_back(std::move(indices));
  std::sort(segments.begin(), segments.end(),
            [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return segments;
}

}  // namespace pdk::plugins::localization_lccp
