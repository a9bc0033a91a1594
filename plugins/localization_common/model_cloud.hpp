#pragma once
// The part model as localizers use it: oriented points sampled evenly over the CAD surface (or
// taken from a point cloud of the part), with the part's diameter and symmetries.

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/core/pose.hpp"
#include "engine/geometry/part_geometry.hpp"

namespace pdk::plugins::localization_common {

/// The part's surface as read from a file, metres, model frame: a triangle mesh, or points only.
struct ModelSurface {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;  ///< per vertex, unit; empty for a cloud without normals
  std::vector<std::array<std::uint32_t, 3>> faces;  ///< empty for a point cloud model
  bool isMesh() const { return !faces.empty(); }
};

/// Reads a CAD mesh (STL, OBJ, PLY with faces) or a point cloud of the part (PCD, PLY without
/// faces), scaled by `scale` to metres. NotFound or FormatError naming the file.
Result<ModelSurface> loadModelSurface(const std::filesystem::path& path, double scale);

/// Oriented model points, model frame, metres.
struct ModelCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;  ///< unit, pointing out of the part
  double diameter = 0;                   ///< largest distance between two surface points, m
  double spacing = 0;                    ///< distance the points were sampled at, m
  std::vector<Pose> symmetries;          ///< rotations mapping the part onto itself (identity first)
};

/// Samples the surface at about `spacing` m: area-uniform samples on the triangles (or the cloud
/// itself), then one point per voxel of edge `spacing` and normal direction (points of the two
/// faces of a thin sheet stay apart). Normals of a cloud without them are estimated and turned
/// away from its centroid. InvalidInput for an empty surface or a non-positive spacing.
Result<ModelCloud> sampleModel(const ModelSurface& surface, double spacing,
                               const cell::Symmetry& symmetry, std::uint64_t seed = 1);

/// The rotations of a part symmetry about model z (the engine's, engine/geometry/part_geometry).
using geometry::symmetryTransforms;

/// Smallest rotation angle (rad) and translation distance (m) between two model-to-scene poses
/// over the part's symmetries: how far apart two detections of the same part really are.
std::pair<double, double> symmetricPoseDistance(const Pose& a, const Pose& b,
                                                const std::vector<Pose>& symmetries);

/// Largest distance between two points (exact below 4000 points, else over extreme points).
double cloudDiameter(const std::vector<Eigen::Vector3f>& points);

}  // namespace pdk::plugins::localization_common
