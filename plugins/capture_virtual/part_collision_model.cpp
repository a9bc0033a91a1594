#include "plugins/capture_virtual/part_collision_model.hpp"

#include <cmath>

#include <LinearMath/btConvexHullComputer.h>
#include <Eigen/Eigenvalues>

namespace pdk::capture_virtual {
namespace {

/// The convex hull of the mesh's vertices as a closed triangle mesh.
TriangleMesh convexHull(const TriangleMesh& mesh) {
  std::vector<double> coords;
  coords.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices) {
    coords.push_back(v.x());
    coords.push_back(v.y());
    coords.push_back(v.z());
  }
  btConvexHullComputer computer;
  computer.compute(coords.data(), 3 * sizeof(double), static_cast<int>(mesh.vertices.size()), 0, 0);
  TriangleMesh hull;
  for (int i = 0; i < computer.vertices.size(); ++i) {
    const btVector3& p = computer.vertices[i];
    hull.vertices.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                               static_cast<float>(p.z()));
  }
  for (int f = 0; f < computer.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const auto a = static_cast<std::uint32_t>(first->getSourceVertex());
    const btConvexHullComputer::Edge* edge = first->getNextEdgeOfFace();
    while (edge->getTargetVertex() != first->getSourceVertex()) {
      hull.triangles.push_back({a, static_cast<std::uint32_t>(edge->getSourceVertex()),
                                static_cast<std::uint32_t>(edge->getTargetVertex())});
      edge = edge->getNextEdgeOfFace();
    }
  }
  return hull;
}

}  // namespace

Result<PartCollisionModel> buildCollisionModel(const TriangleMesh& mesh, double massKg,
                                               const std::string& shape, double voxelSize) {
  if (mesh.empty()) return fail(ErrorCode::InvalidInput, "the part mesh has no triangles");
  if (!(massKg > 0)) return fail(ErrorCode::InvalidParameter, "the part mass must be > 0 kg");
  if (shape != "auto" && shape != "convex_hull" && shape != "voxel_boxes")
    return fail(ErrorCode::InvalidParameter,
                "collision shape '" + shape + "' is not one of: auto, convex_hull, voxel_boxes");

  PartCollisionModel model;
  model.massKg = massKg;
  const Eigen::AlignedBox3d bounds = mesh.bounds();
  model.boundsCenter = bounds.center();
  for (const auto& v : mesh.vertices)
    model.boundingRadius =
        std::max(model.boundingRadius, (v.cast<double>() - model.boundsCenter).norm());

  TriangleMesh hull = convexHull(mesh);
  MassProperties hullMass = massProperties(hull);
  if (hullMass.volume < 0) {  // the hull computer's face winding is not documented: normalise it
    for (auto& t : hull.triangles) std::swap(t[1], t[2]);
    hullMass = massProperties(hull);
  }
  if (!(hullMass.volume > 0))
    return fail(ErrorCode::InvalidInput,
                "the part mesh is flat or degenerate (its convex hull has no volume)");
  model.hullVolume = hullMass.volume;
  for (const auto& v : hull.vertices) model.hullPoints.push_back(v.cast<double>());

  MassProperties props = massProperties(mesh);
  // An open or inside-out mesh has no meaningful volume: collide and weigh its hull instead.
  const bool closed = props.volume > 1e-3 * hullMass.volume;
  if (!closed) props = hullMass;
  model.volume = props.volume;

  const bool boxes = closed && (shape == "voxel_boxes" ||
                                (shape == "auto" && props.volume < 0.7 * hullMass.volume));
  if (boxes) {
    model.boxes = decomposeIntoBoxes(mesh, voxelSize);
    if (!model.boxes.empty()) model.kind = CollisionShapeKind::VoxelBoxes;
  }

  const double density = massKg / props.volume;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(props.inertiaPerDensity);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  model.principalInertia = solver.eigenvalues() * density;
  model.modelFromBody.linear() = axes;
  model.modelFromBody.translation() = props.centroid;
  return model;
}

}  // namespace pdk::capture_virtual
