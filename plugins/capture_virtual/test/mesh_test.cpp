// The demo part mesh, the mesh loader and the collision model built from a mesh.

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "plugins/capture_virtual/box_decomposition.hpp"
#include "plugins/capture_virtual/mesh_loader.hpp"
#include "plugins/capture_virtual/part_collision_model.hpp"
#include "plugins/capture_virtual/test/test_cell.hpp"

namespace pdk::capture_virtual {
namespace {

TriangleMesh loadHat() {
  auto mesh = loadMesh(test::demoDir() / "models/part/hat_part.stl", 0.001, "hat");
  EXPECT_TRUE(mesh.has_value()) << (mesh ? "" : mesh.error().describe());
  return mesh.value_or(TriangleMesh{});
}

/// Distance along a ray to the nearest triangle (brute force, Moller-Trumbore).
std::optional<double> castRay(const TriangleMesh& mesh, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& direction) {
  std::optional<double> best;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d e1 = mesh.vertices[t[1]].cast<double>() - a;
    const Eigen::Vector3d e2 = mesh.vertices[t[2]].cast<double>() - a;
    const Eigen::Vector3d p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = direction.dot(q) / det;
    const double distance = e2.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1 || distance <= 0) continue;
    if (!best || distance < *best) best = distance;
  }
  return best;
}

TEST(HatMesh, HasTheDesignedSizeAndIsClosedWithOutwardNormals) {
  const TriangleMesh hat = loadHat();
  ASSERT_FALSE(hat.empty());
  const auto bounds = hat.bounds();
  EXPECT_NEAR(bounds.min().x(), -0.060, 1e-6);
  EXPECT_NEAR(bounds.max().x(), 0.060, 1e-6);
  EXPECT_NEAR(bounds.min().y(), -0.040, 1e-6);
  EXPECT_NEAR(bounds.max().y(), 0.040, 1e-6);
  EXPECT_NEAR(bounds.min().z(), 0.0, 1e-6);    // origin on the flange bottom plane
  EXPECT_NEAR(bounds.max().z(), 0.025, 1e-6);  // crown top

  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : hat.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "open edge " << edge.first;
  }
  // Profile: 2 flanges 20x2, 2 walls 2x25, crown 36x2 (mm^2), extruded 120 mm.
  const double expected = (2 * 20 * 2 + 2 * 2 * 25 + 36 * 2) * 120 * 1e-9;
  EXPECT_NEAR(massProperties(hat).volume, expected, 1e-3 * expected);
}

TEST(HatMesh, GraspPointsOfTheDemoCellLieOnItsCrown) {
  const TriangleMesh hat = loadHat();
  const cell::Cell cell = test::demoCell();
  ASSERT_EQ(cell.part.graspPoints.size(), 2u);
  const auto& top = cell.part.graspPoints[0];
  const auto& inside = cell.part.graspPoints[1];

  // (a) crown top, TCP +Z down into the part: a ray from above along +Z meets it at the point.
  const Eigen::Vector3d topZ = top.pose.linear().col(2);
  EXPECT_NEAR(topZ.z(), -1.0, 1e-9);
  const auto fromAbove = castRay(hat, top.pose.translation() - 0.05 * topZ, topZ);
  ASSERT_TRUE(fromAbove);
  EXPECT_NEAR(*fromAbove, 0.05, 1e-6);
  EXPECT_NEAR(top.pose.translation().z(), 0.025, 1e-9);

  // (b) inside the crown (crown height minus sheet thickness), TCP +Z along the part's +z.
  const Eigen::Vector3d insideZ = inside.pose.linear().col(2);
  EXPECT_NEAR(insideZ.z(), 1.0, 1e-9);
  const auto fromBelow = castRay(hat, inside.pose.translation() - 0.015 * insideZ, insideZ);
  ASSERT_TRUE(fromBelow);
  EXPECT_NEAR(*fromBelow, 0.015, 1e-6);
  EXPECT_NEAR(inside.pose.translation().z(), 0.025 - 0.002, 1e-9);
  for (const auto* g : {&top, &inside}) {
    EXPECT_DOUBLE_EQ(g->approachDistance, 0.08);
    // Inside the vacuum cup's 30 deg seal (VirtualGripper's default): a grasp tilted further
    // from the surface would be planned and then fail to build up vacuum.
    EXPECT_DOUBLE_EQ(g->tiltTolerance, 0.5);
    EXPECT_LT(g->tiltTolerance, 30 * std::numbers::pi / 180);
    EXPECT_DOUBLE_EQ(g->rotationTolerance, std::numbers::pi);  // 3.1416 in cell.json, clamped to pi
  }
  EXPECT_GT(top.priority, inside.priority);
}

TEST(MeshLoader, MissingFileIsNotFoundAndNamesThePath) {
  auto mesh = loadMesh("/nonexistent/part.stl", 0.001, "cell.part.mesh");
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().code, ErrorCode::NotFound);
  EXPECT_NE(mesh.error().message.find("/nonexistent/part.stl"), std::string::npos);
  EXPECT_NE(mesh.error().message.find("cell.part.mesh"), std::string::npos);
}

TEST(MeshLoader, UnreadableFileIsFormatError) {
  const auto path = std::filesystem::temp_directory_path() / ("pdk_capture_virtual_broken_" + std::to_string(::getpid()) + ".stl");
  std::ofstream(path) << "this is not a mesh";
  auto mesh = loadMesh(path, 0.001, "cell.part.mesh");
  ASSERT_FALSE(mesh);
  EXPECT_EQ(mesh.error().code, ErrorCode::FormatError);
  EXPECT_NE(mesh.error().message.find(path.string()), std::string::npos);
  std::filesystem::remove(path);
}

TEST(MeshLoader, ScalesToMetres) {
  auto mm = loadMesh(test::demoDir() / "models/part/hat_part.stl", 0.001, "hat");
  auto m = loadMesh(test::demoDir() / "models/part/hat_part.stl", 1.0, "hat");
  ASSERT_TRUE(mm && m);
  EXPECT_NEAR(m->bounds().sizes().x(), 1000 * mm->bounds().sizes().x(), 1e-3);
}

/// A 20 x 10 x 5 (mesh units) box centred at the origin, as OBJ or ASCII PLY text.
std::string boxText(const std::string& format) {
  const TriangleMesh box = makeBox({20, 10, 5});
  std::ostringstream out;
  if (format == "ply") {
    out << "ply\nformat ascii 1.0\nelement vertex " << box.vertices.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
        << box.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : box.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& t : box.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  } else {
    for (const auto& v : box.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& t : box.triangles)
      out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  return out.str();
}

TEST(MeshLoader, ReadsObjAndPly) {
  for (const std::string format : {"obj", "ply"}) {
    const auto path = std::filesystem::temp_directory_path() / ("pdk_capture_virtual_box_" + std::to_string(::getpid()) + "." + format);
    std::ofstream(path) << boxText(format);
    auto mesh = loadMesh(path, 0.001, "test");
    ASSERT_TRUE(mesh) << format << ": " << mesh.error().describe();
    EXPECT_EQ(mesh->triangles.size(), 12u) << format;
    EXPECT_NEAR(mesh->bounds().sizes().x(), 0.020, 1e-7) << format;
    EXPECT_NEAR(massProperties(*mesh).volume, 0.020 * 0.010 * 0.005, 1e-12) << format;
    std::filesystem::remove(path);
  }
}

TEST(BoxDecomposition, HatIsFiveBoxesFillingItsVolume) {
  const TriangleMesh hat = loadHat();
  const auto boxes = decomposeIntoBoxes(hat, 0.001);
  EXPECT_EQ(boxes.size(), 5u);
  double volume = 0;
  for (const auto& b : boxes) volume += b.size.prod();
  EXPECT_NEAR(volume, massProperties(hat).volume, 1e-9);
}

TEST(BoxDecomposition, BoxIsOneBox) {
  const auto boxes = decomposeIntoBoxes(makeBox({0.1, 0.05, 0.02}), 0.002);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_NEAR(boxes[0].size.x(), 0.1, 1e-6);
  EXPECT_NEAR(boxes[0].size.z(), 0.02, 1e-6);
}

TEST(CollisionModel, AutoUsesBoxesForTheHatAndTheHullForABox) {
  auto hat = buildCollisionModel(loadHat(), 0.15, "auto", 0.001);
  ASSERT_TRUE(hat) << hat.error().describe();
  EXPECT_EQ(hat->kind, CollisionShapeKind::VoxelBoxes);
  EXPECT_EQ(hat->boxes.size(), 5u);
  EXPECT_LT(hat->volume, 0.7 * hat->hullVolume);
  // Symmetric about x and y: the centre of mass is on the z axis, inside the crown.
  EXPECT_NEAR(hat->modelFromBody.translation().x(), 0, 1e-6);
  EXPECT_NEAR(hat->modelFromBody.translation().y(), 0, 1e-6);
  EXPECT_GT(hat->modelFromBody.translation().z(), 0.002);
  EXPECT_LT(hat->modelFromBody.translation().z(), 0.023);
  EXPECT_TRUE((hat->principalInertia.array() > 0).all());

  auto box = buildCollisionModel(makeBox({0.1, 0.05, 0.02}), 1.0, "auto", 0.001);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->kind, CollisionShapeKind::ConvexHull);
  EXPECT_NEAR(box->volume, 1e-4, 1e-9);
  // Solid box inertia about z: m (a^2 + b^2) / 12.
  const auto inertia = box->principalInertia;
  const double izz = (0.1 * 0.1 + 0.05 * 0.05) / 12;
  EXPECT_NEAR(inertia.maxCoeff(), izz, 1e-9);
}

TEST(CollisionModel, RejectsUnknownShapeAndZeroMass) {
  EXPECT_EQ(buildCollisionModel(makeBox({0.1, 0.1, 0.1}), 1.0, "spheres", 0.001).error().code,
            ErrorCode::InvalidParameter);
  EXPECT_EQ(buildCollisionModel(makeBox({0.1, 0.1, 0.1}), 0.0, "auto", 0.001).error().code,
            ErrorCode::InvalidParameter);
}

}  // namespace
}  // namespace pdk::capture_virtual
