// The structured-light renderer against analytic scenes: planes, boxes, shadows, dropouts,
// noise, masks and visible fractions, determinism.

#include <cmath>
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>

#include "plugins/capture_virtual/bin_geometry.hpp"
#include "plugins/capture_virtual/structured_light_renderer.hpp"
#include "plugins/capture_virtual/test/test_cell.hpp"

namespace pdk::capture_virtual {
namespace {

std::unique_ptr<StructuredLightRenderer> makeRenderer(const TriangleMesh& part,
                                                      const std::vector<TriangleMesh>& statics) {
  auto renderer = StructuredLightRenderer::create(part, statics);
  EXPECT_TRUE(renderer) << renderer.error().describe();
  return std::move(*renderer);
}

RenderSettings exact() {
  RenderSettings s;
  s.noiseCoefficient = 0;
  s.grayNoise = 0;
  return s;
}

RenderOutput renderOk(const StructuredLightRenderer& renderer, const CameraIntrinsics& intrinsics,
                      const Pose& camera, const std::vector<RenderedPart>& parts,
                      const RenderSettings& settings) {
  auto out = renderer.render(intrinsics, camera, parts, settings, {});
  EXPECT_TRUE(out) << out.error().describe();
  return std::move(*out);
}

/// Camera-frame depth at which the ray of pixel (x, y) meets the world plane z = height.
double planeDepth(const CameraIntrinsics& k, const Pose& camera, std::size_t x, std::size_t y,
                  double height) {
  const Eigen::Vector3d d = camera.linear() * k.ray(static_cast<double>(x), static_cast<double>(y));
  return (height - camera.translation().z()) / d.z();
}

Eigen::Vector3d planePoint(const CameraIntrinsics& k, const Pose& camera, std::size_t x,
                           std::size_t y, double height) {
  return camera * (planeDepth(k, camera, x, y, height) *
                   k.ray(static_cast<double>(x), static_cast<double>(y)));
}

struct Demo {
  cell::Cell cell = test::demoCell();
  CameraIntrinsics intrinsics = scaleIntrinsics(cell.camera.intrinsics, 0.25);
  Pose camera = cell.camera.worldFromCamera;
  double floorZ = cell.bin.pose.translation().z();
};

TEST(Renderer, TiltedPlaneDepthIsAnalytic) {
  const TriangleMesh plane = makeBox({4, 4, 0.01}, Pose(Eigen::Translation3d(0, 0, -0.005)));
  const auto renderer = makeRenderer({}, {plane});
  CameraIntrinsics k = scaleIntrinsics(test::demoCell().camera.intrinsics, 0.25);
  Pose camera = Pose::Identity();
  camera.translation() = Eigen::Vector3d(0.1, -0.05, 1.2);
  camera.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(std::numbers::pi + 0.3, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  const RenderOutput out = renderOk(*renderer, k, camera, {}, exact());
  std::size_t valid = 0;
  double worst = 0;
  for (std::size_t y = 0; y < k.height; ++y) {
    for (std::size_t x = 0; x < k.width; ++x) {
      const float depth = out.depth.at<float>(x, y);
      if (depth == 0) continue;
      ++valid;
      worst = std::max(worst, std::abs(depth - planeDepth(k, camera, x, y, 0.0)));
      const auto& p = out.cloud.points[y * k.width + x];
      EXPECT_FLOAT_EQ(p.z(), depth);
    }
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_EQ(valid, k.width * k.height);  // a plane casts no shadow and is seen at < 40 deg
  EXPECT_TRUE(out.cloud.isConsistent());
  EXPECT_EQ(out.cloud.validCount(), valid);
}

TEST(Renderer, BinFloorDepthIsAnalytic) {
  const Demo demo;
  const auto renderer = makeRenderer({}, {binMesh(demo.cell.bin)});
  const RenderOutput out = renderOk(*renderer, demo.intrinsics, demo.camera, {}, exact());
  std::size_t checked = 0;
  for (std::size_t y = 0; y < demo.intrinsics.height; ++y) {
    for (std::size_t x = 0; x < demo.intrinsics.width; ++x) {
      const Eigen::Vector3d p = planePoint(demo.intrinsics, demo.camera, x, y, demo.floorZ);
      const Eigen::Vector3d local = demo.cell.bin.pose.inverse() * p;
      // Away from the walls: no wall shadow or occlusion reaches here.
      if (std::abs(local.x()) > 0.3 - 0.08 || std::abs(local.y()) > 0.2 - 0.08) continue;
      ++checked;
      const float depth = out.depth.at<float>(x, y);
      ASSERT_GT(depth, 0) << "hole at " << x << "," << y;
      EXPECT_NEAR(depth, planeDepth(demo.intrinsics, demo.camera, x, y, demo.floorZ), 1e-4);
      EXPECT_EQ(out.mask.at<std::uint16_t>(x, y), 0);
    }
  }
  EXPECT_GT(checked, 15000u);
  // Straight down from 1.35 m above the floor.
  EXPECT_NEAR(out.depth.at<float>(demo.intrinsics.width / 2, demo.intrinsics.height / 2), 1.35,
              1e-4);
}

TEST(Renderer, BoxTopFaceDepthIsAnalytic) {
  const Demo demo;
  const Eigen::Vector3d size(0.1, 0.08, 0.05);
  const TriangleMesh box = makeBox(size, Pose(Eigen::Translation3d(0, 0, size.z() / 2)));
  const auto renderer = makeRenderer(box, {binMesh(demo.cell.bin)});
  Pose pose = demo.cell.bin.pose;
  pose.translate(Eigen::Vector3d(0.05, -0.03, 0));
  pose.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  const RenderOutput out = renderOk(*renderer, demo.intrinsics, demo.camera, {{7, pose}}, exact());
  const double top = demo.floorZ + size.z();
  std::size_t checked = 0;
  for (std::size_t y = 0; y < demo.intrinsics.height; ++y) {
    for (std::size_t x = 0; x < demo.intrinsics.width; ++x) {
      const Eigen::Vector3d local =
          pose.inverse() * planePoint(demo.intrinsics, demo.camera, x, y, top);
      if (std::abs(local.x()) > size.x() / 2 - 0.003 || std::abs(local.y()) > size.y() / 2 - 0.003)
        continue;
      ++checked;
      EXPECT_NEAR(out.depth.at<float>(x, y), planeDepth(demo.intrinsics, demo.camera, x, y, top),
                  1e-4);
      EXPECT_EQ(out.mask.at<std::uint16_t>(x, y), 8);  // id + 1
      const Eigen::Vector3f n = out.cloud.normals[y * demo.intrinsics.width + x];
      EXPECT_NEAR(n.z(), -1.0f, 1e-4);  // the top face looks back at the camera
    }
  }
  EXPECT_GT(checked, 1000u);
  // Straight down onto the top face: 1.35 m to the floor less the box height.
  const Eigen::Vector2d centre =
      demo.intrinsics.project(demo.camera.inverse() * (pose * Eigen::Vector3d(0, 0, size.z())));
  EXPECT_NEAR(out.depth.at<float>(std::lround(centre.x()), std::lround(centre.y())), 1.30, 1e-4);
}

/// Floor pixels on the image row through the bin centre, by world x offset from the centre.
struct RowProbe {
  std::size_t holes = 0, valid = 0;
};

RowProbe probeRow(const RenderOutput& out, const Demo& demo, double fromX, double toX) {
  RowProbe probe;
  const std::size_t y = demo.intrinsics.height / 2;
  for (std::size_t x = 0; x < demo.intrinsics.width; ++x) {
    const double dx = planePoint(demo.intrinsics, demo.camera, x, y, demo.floorZ).x() -
                      demo.cell.bin.pose.translation().x();
    if (dx < fromX || dx > toX) continue;
    (out.depth.at<float>(x, y) > 0 ? probe.valid : probe.holes)++;
  }
  return probe;
}

TEST(Renderer, ProjectorShadowFallsBesideATallBoxAwayFromTheProjector) {
  Demo demo;
  demo.intrinsics = scaleIntrinsics(demo.cell.camera.intrinsics, 0.5);
  const TriangleMesh tall = makeBox({0.05, 0.05, 0.2}, Pose(Eigen::Translation3d(0, 0, 0.1)));
  const auto renderer = makeRenderer(tall, {binMesh(demo.cell.bin)});
  const std::vector<RenderedPart> parts{{0, demo.cell.bin.pose}};
  // The camera's +X is the world's +X here. With the projector 0.1 m along it, the box's top
  // edge at x = -25 mm shadows the floor out to x = -46.7 mm; the camera sees the floor from
  // |x| = 29.3 mm. On the projector's side the floor is lit and seen.
  RenderSettings settings = exact();
  settings.projectorBaseline = 0.1;
  RenderOutput out = renderOk(*renderer, demo.intrinsics, demo.camera, parts, settings);
  const RowProbe away = probeRow(out, demo, -0.044, -0.032);
  const RowProbe toward = probeRow(out, demo, 0.032, 0.044);
  EXPECT_GT(away.holes, 5u);
  EXPECT_EQ(away.valid, 0u);
  EXPECT_EQ(toward.holes, 0u);
  EXPECT_GT(toward.valid, 5u);
  // The shadow is dark in the grey image: only ambient light reaches it.
  const std::size_t y = demo.intrinsics.height / 2;
  std::size_t shadowX = 0, litX = 0;
  for (std::size_t x = 0; x < demo.intrinsics.width; ++x) {
    const double dx = planePoint(demo.intrinsics, demo.camera, x, y, demo.floorZ).x() - 1.05;
    if (dx > -0.040 && dx < -0.036) shadowX = x;
    if (dx > 0.036 && dx < 0.040) litX = x;
  }
  EXPECT_LT(out.gray.at<std::uint8_t>(shadowX, y) * 3, out.gray.at<std::uint8_t>(litX, y));

  // A projector on the other side moves the shadow there; none without a baseline.
  settings.projectorBaseline = -0.1;
  out = renderOk(*renderer, demo.intrinsics, demo.camera, parts, settings);
  EXPECT_EQ(probeRow(out, demo, -0.044, -0.032).holes, 0u);
  EXPECT_GT(probeRow(out, demo, 0.032, 0.044).holes, 5u);
  settings.projectorBaseline = 0;
  out = renderOk(*renderer, demo.intrinsics, demo.camera, parts, settings);
  EXPECT_EQ(probeRow(out, demo, -0.044, -0.032).holes, 0u);
  EXPECT_EQ(probeRow(out, demo, 0.032, 0.044).holes, 0u);
}

TEST(Renderer, GrazingSurfacesDropOut) {
  const TriangleMesh plane = makeBox({4, 4, 0.01}, Pose(Eigen::Translation3d(0, 0, -0.005)));
  const auto renderer = makeRenderer({}, {plane});
  CameraIntrinsics k = scaleIntrinsics(test::demoCell().camera.intrinsics, 0.25);
  Pose camera(Eigen::Translation3d(0, 0, 1.0));
  camera.rotate(Eigen::AngleAxisd(std::numbers::pi + 0.3, Eigen::Vector3d::UnitX()));
  RenderSettings settings = exact();
  settings.grazingAngleLimit = 0.3;
  const RenderOutput out = renderOk(*renderer, k, camera, {}, settings);
  std::size_t valid = 0, holes = 0;
  for (std::size_t y = 0; y < k.height; ++y) {
    for (std::size_t x = 0; x < k.width; ++x) {
      const Eigen::Vector3d view = (camera.linear() * k.ray(double(x), double(y))).normalized();
      const double angle = std::acos(std::abs(view.z()));
      if (std::abs(angle - settings.grazingAngleLimit) < 1e-4) continue;
      const bool measured = out.depth.at<float>(x, y) > 0;
      EXPECT_EQ(measured, angle < settings.grazingAngleLimit) << x << "," << y;
      (measured ? valid : holes)++;
    }
  }
  EXPECT_GT(valid, 1000u);
  EXPECT_GT(holes, 1000u);
}

TEST(Renderer, DepthNoiseGrowsWithTheSquareOfDepth) {
  const TriangleMesh plane = makeBox({4, 4, 0.01}, Pose(Eigen::Translation3d(0, 0, -0.005)));
  const auto renderer = makeRenderer({}, {plane});
  CameraIntrinsics k = scaleIntrinsics(test::demoCell().camera.intrinsics, 0.25);
  for (const double height : {1.35, 0.7}) {
    Pose camera(Eigen::Translation3d(0, 0, height));
    camera.rotate(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
    RenderSettings settings = exact();
    settings.noiseCoefficient = 1e-3;
    settings.noiseSeed = 99;
    const RenderOutput out = renderOk(*renderer, k, camera, {}, settings);
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (std::size_t y = 0; y < k.height; ++y)
      for (std::size_t x = 0; x < k.width; ++x) {
        const double e = out.depth.at<float>(x, y) - height;
        sum += e;
        sum2 += e * e;
        ++n;
      }
    const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(sigma, 1e-3 * height * height, 0.03 * 1e-3 * height * height) << height;
    EXPECT_NEAR(mean, 0, 3 * sigma / std::sqrt(double(n)));
  }
}

std::size_t maskCount(const Image& mask, std::uint16_t value) {
  std::size_t n = 0;
  for (std::size_t y = 0; y < mask.height; ++y)
    for (std::size_t x = 0; x < mask.width; ++x) n += mask.at<std::uint16_t>(x, y) == value;
  return n;
}

TEST(Renderer, MaskAndVisibleFractionsAgree) {
  const Demo demo;
  const TriangleMesh plate = makeBox({0.1, 0.1, 0.02});
  const auto renderer = makeRenderer(plate, {binMesh(demo.cell.bin)});
  auto at = [&](double x, double y, double z) {
    Pose p = demo.cell.bin.pose;
    p.translate(Eigen::Vector3d(x, y, z));
    return p;
  };
  const std::vector<RenderedPart> parts{
      {10, at(0.15, 0.0, 0.01)},                               // alone
      {11, at(0.0, 0.0, 0.01)},                                // right under 12: hidden
      {12, at(0.0, 0.0, 0.06)},   {13, at(-0.15, 0.0, 0.01)},  // half under 14
      {14, at(-0.10, 0.0, 0.06)},
  };
  const RenderOutput out = renderOk(*renderer, demo.intrinsics, demo.camera, parts, exact());
  ASSERT_EQ(out.visiblePixels.size(), parts.size());
  ASSERT_EQ(out.alonePixels.size(), parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    EXPECT_EQ(maskCount(out.mask, static_cast<std::uint16_t>(parts[k].id + 1)),
              out.visiblePixels[k]);
    EXPECT_LE(out.visiblePixels[k], out.alonePixels[k]);
    // The alone count is what the part covers in a frame of its own.
    const RenderOutput alone =
        renderOk(*renderer, demo.intrinsics, demo.camera, {parts[k]}, exact());
    const double own =
        static_cast<double>(maskCount(alone.mask, static_cast<std::uint16_t>(parts[k].id + 1)));
    EXPECT_NEAR(static_cast<double>(out.alonePixels[k]), own, 2 + 0.005 * own) << parts[k].id;
  }
  auto fraction = [&](std::size_t k) {
    return static_cast<double>(out.visiblePixels[k]) / static_cast<double>(out.alonePixels[k]);
  };
  EXPECT_NEAR(fraction(0), 1.0, 0.01);
  EXPECT_EQ(out.visiblePixels[1], 0u);
  EXPECT_GT(out.alonePixels[1], 500u);
  EXPECT_NEAR(fraction(2), 1.0, 0.01);
  EXPECT_GT(fraction(3), 0.3);
  EXPECT_LT(fraction(3), 0.7);
}

TEST(Renderer, FramesAreBitwiseRepeatableAndSeedDependent) {
  const Demo demo;
  const TriangleMesh plate = makeBox({0.1, 0.06, 0.02});
  const auto renderer = makeRenderer(plate, {binMesh(demo.cell.bin)});
  std::vector<RenderedPart> parts;
  for (int i = 0; i < 6; ++i) {
    Pose p = demo.cell.bin.pose;
    p.translate(Eigen::Vector3d(-0.2 + 0.08 * i, 0.03 * (i % 3), 0.02 + 0.01 * i));
    p.rotate(Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 1, 0).normalized()));
    parts.push_back({i, p});
  }
  RenderSettings settings;  // with noise
  settings.noiseCoefficient = 2e-4;
  settings.noiseSeed = 5;
  settings.threads = 2;
  const RenderOutput a = renderOk(*renderer, demo.intrinsics, demo.camera, parts, settings);
  const RenderOutput b = renderOk(*renderer, demo.intrinsics, demo.camera, parts, settings);
  settings.threads = 1;
  const RenderOutput single = renderOk(*renderer, demo.intrinsics, demo.camera, parts, settings);
  settings.noiseSeed = 6;
  const RenderOutput other = renderOk(*renderer, demo.intrinsics, demo.camera, parts, settings);
  auto same = [](const RenderOutput& x, const RenderOutput& y) {
    const auto bytes = x.cloud.points.size() * sizeof(Eigen::Vector3f);
    return x.depth.data == y.depth.data && x.gray.data == y.gray.data &&
           x.mask.data == y.mask.data &&
           std::memcmp(x.cloud.points.data(), y.cloud.points.data(), bytes) == 0 &&
           std::memcmp(x.cloud.normals.data(), y.cloud.normals.data(), bytes) == 0;
  };
  EXPECT_TRUE(same(a, b));
  EXPECT_TRUE(same(a, single));
  EXPECT_FALSE(same(a, other));
  EXPECT_EQ(a.mask.data, other.mask.data);  // noise moves depth, not what is seen
}

TEST(Renderer, CloudHasUnitNormalsFacingTheCameraAndIntensity) {
  const Demo demo;
  const TriangleMesh plate = makeBox({0.1, 0.06, 0.02});
  const auto renderer = makeRenderer(plate, {binMesh(demo.cell.bin)});
  Pose p = demo.cell.bin.pose;
  p.translate(Eigen::Vector3d(0, 0, 0.05));
  p.rotate(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()));
  const RenderOutput out =
      renderOk(*renderer, demo.intrinsics, demo.camera, {{0, p}}, RenderSettings{});
  ASSERT_TRUE(out.cloud.isOrganized());
  ASSERT_TRUE(out.cloud.hasNormals());
  ASSERT_TRUE(out.cloud.hasIntensity());
  std::size_t valid = 0;
  for (std::size_t i = 0; i < out.cloud.size(); ++i) {
    if (!out.cloud.isValid(i)) continue;
    ++valid;
    EXPECT_NEAR(out.cloud.normals[i].norm(), 1.0f, 1e-4);
    EXPECT_LT(out.cloud.normals[i].dot(out.cloud.points[i]), 0);
    EXPECT_GE(out.cloud.intensity[i], 0);
    EXPECT_LE(out.cloud.intensity[i], 1);
  }
  EXPECT_GT(valid, out.cloud.size() / 2);
}

TEST(Renderer, HonoursTheStopToken) {
  const Demo demo;
  const auto renderer = makeRenderer({}, {binMesh(demo.cell.bin)});
  std::stop_source stop;
  stop.request_stop();
  auto out = renderer->render(demo.intrinsics, demo.camera, {}, RenderSettings{}, stop.get_token());
  ASSERT_FALSE(out);
  EXPECT_EQ(out.error().code, ErrorCode::Aborted);
}

TEST(Renderer, ScaledIntrinsicsKeepTheFieldOfView) {
  CameraIntrinsics k = test::demoCell().camera.intrinsics;
  const CameraIntrinsics half = scaleIntrinsics(k, 0.5);
  EXPECT_EQ(half.width, 640u);
  EXPECT_EQ(half.height, 512u);
  EXPECT_DOUBLE_EQ(half.fx, 1100);
  // The image centre stays the image centre.
  EXPECT_DOUBLE_EQ(half.cx, 319.5);
  EXPECT_DOUBLE_EQ(half.cy, 255.5);
}

}  // namespace
}  // namespace pdk::capture_virtual
