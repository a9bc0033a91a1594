// The part-surface geometry the grippers are fitted with: ray casts, cup support, jaw span.
#include <numbers>

#include <gtest/gtest.h>

#include "engine/grasping/contact_geometry.hpp"

using namespace pdk;
using namespace pdk::grasping;

namespace {

/// An axis-aligned box from lo to hi, 12 outward-facing triangles.
geometry::TriangleSoup box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  geometry::TriangleSoup s;
  for (int i = 0; i < 8; ++i)
    s.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                            i & 4 ? hi.z() : lo.z());
  const std::uint32_t f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

/// TCP on the top face centre of a box lying on z = 0, pointing down into it.
Pose topDown(double topZ, double x = 0, double y = 0) {
  return poseFromXyzRpy({x, y, topZ}, {std::numbers::pi, 0, 0});
}

}  // namespace

TEST(PartSurface, RayCastFindsTheNearestFace) {
  const auto b = box({-0.05, -0.05, 0}, {0.05, 0.05, 0.04});
  auto hit = castRay(b, {0, 0, 0.1}, {0, 0, -1});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 0.06, 1e-12);
  EXPECT_FALSE(castRay(b, {0.2, 0, 0.1}, {0, 0, -1}));
  EXPECT_FALSE(castRay(b, {0, 0, 0.1}, {0, 0, 1}));  // facing away
}

TEST(PartSurface, CupOnAFaceIsSupportedAndOverAnEdgeIsNot) {
  const auto b = box({-0.05, -0.05, 0}, {0.05, 0.05, 0.04});
  auto centre = contactSupport(b, topDown(0.04).inverse(), 0.015, 0.002);
  EXPECT_DOUBLE_EQ(centre.fraction, 1.0);
  EXPECT_TRUE(centre.rimClosed);
  EXPECT_NEAR(centre.area, std::numbers::pi * 0.015 * 0.015, 1e-12);
  // Centred on the edge at x = 0.05: the +x half of the cup hangs in the air.
  auto edge = contactSupport(b, topDown(0.04, 0.05).inverse(), 0.015, 0.002);
  EXPECT_FALSE(edge.rimClosed);
  EXPECT_GT(edge.fraction, 0.3);
  EXPECT_LT(edge.fraction, 0.7);
  // 5 mm above the surface with 2 mm tolerance: nothing touches.
  auto above = contactSupport(b, topDown(0.045).inverse(), 0.015, 0.002);
  EXPECT_DOUBLE_EQ(above.fraction, 0.0);
  // Tilted 30 degrees on the flat face: the rim lifts off beyond the tolerance.
  Pose tilted = topDown(0.04);
  tilted.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
  auto lifted = contactSupport(b, tilted.inverse(), 0.015, 0.002);
  EXPECT_FALSE(lifted.rimClosed);
}

TEST(PartSurface, JawSpanMeasuresThePartBetweenTheFingers) {
  // A 30 x 60 x 40 mm block; the TCP 10 mm below its top, pointing down, closing along x.
  const auto b = box({-0.015, -0.03, 0}, {0.015, 0.03, 0.04});
  const Pose tcp = topDown(0.03);
  auto span = jawSpan(b, tcp.inverse(), 0.01, -0.05, 0.0);
  EXPECT_NEAR(span.plusX, 0.015, 1e-12);
  EXPECT_NEAR(span.minusX, 0.015, 1e-12);
  // Turned 90 degrees about the approach: the fingers close across the 60 mm side.
  Pose turned = tcp;
  turned.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  span = jawSpan(b, turned.inverse(), 0.01, -0.05, 0.0);
  EXPECT_NEAR(span.plusX + span.minusX, 0.06, 1e-12);
  // Beside the block: nothing between the fingers on one side.
  span = jawSpan(b, topDown(0.03, 0.05).inverse(), 0.01, -0.05, 0.0);
  EXPECT_LT(span.plusX, 0);
  // The palm box behind 50 mm fingers does not reach a 40 mm block; behind 5 mm ones it does.
  EXPECT_FALSE(surfaceInBox(b, tcp.inverse(), {0.04, 0.04}, -0.2, -0.05));
  EXPECT_TRUE(surfaceInBox(b, tcp.inverse(), {0.04, 0.04}, -0.2, -0.005));
}
