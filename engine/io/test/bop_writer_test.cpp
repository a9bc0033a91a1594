#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/io/bop_writer.hpp"
#include "engine/io/cloud_io.hpp"
#include "engine/io/image_io.hpp"
#include "engine/io/test/test_data.hpp"

using namespace pdk;
using namespace pdk::io;
using namespace pdk::io::test;
namespace fs = std::filesystem;

namespace {

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// An ASCII STL of an axis-aligned box of the given size (mesh units), centred on the origin.
void writeBoxStl(const fs::path& path, Eigen::Vector3d size) {
  const Eigen::Vector3d h = size / 2;
  std::ofstream out(path);
  out << "solid box\n";
  auto tri = [&](Eigen::Vector3d a, Eigen::Vector3d b, Eigen::Vector3d c) {
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    out << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\nouter loop\n";
    for (const auto& v : {a, b, c})
      out << "vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    out << "endloop\nendfacet\n";
  };
  auto corner = [&](int i) {
    return Eigen::Vector3d(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  };
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    tri(corner(f[0]), corner(f[1]), corner(f[2]));
    tri(corner(f[0]), corner(f[2]), corner(f[3]));
  }
  out << "endsolid box\n";
}

}  // namespace

TEST(BopWriter, ModelIsWrittenInMillimetresWithDiameterAndSymmetries) {
  TempDir dir("bop_model");
  writeBoxStl(dir / "box.stl", {40, 30, 12});  // mm
  auto mesh = writeBopModel(dir / "ds", dir / "box.stl", 0.001, {2, false});
  ASSERT_TRUE(mesh) << mesh.error().describe();
  EXPECT_EQ(mesh->faces.size(), 12u);
  EXPECT_EQ(mesh->vertices.size(), 24u) << "faceted: 4 vertices per side";
  EXPECT_TRUE(fs::exists(dir / "ds" / "models" / "obj_000001.ply"));
  auto cloud = readCloud(dir / "ds" / "models" / "obj_000001.ply");
  ASSERT_TRUE(cloud) << cloud.error().describe();
  EXPECT_EQ(cloud->size(), 24u);
  EXPECT_NEAR(cloud->points[0].cwiseAbs().maxCoeff(), 20.0f, 1e-4f) << "the model is in mm";

  const auto info = readJson(dir / "ds" / "models" / "models_info.json");
  ASSERT_TRUE(info.contains("1"));
  EXPECT_NEAR(info["1"]["diameter"].get<double>(), std::sqrt(40.0 * 40 + 30 * 30 + 12 * 12), 1e-3);
  EXPECT_NEAR(info["1"]["min_x"].get<double>(), -20.0, 1e-4);
  EXPECT_NEAR(info["1"]["size_z"].get<double>(), 12.0, 1e-4);
  ASSERT_EQ(info["1"]["symmetries_discrete"].size(), 1u);
  const auto& m = info["1"]["symmetries_discrete"][0];
  ASSERT_EQ(m.size(), 16u);
  EXPECT_NEAR(m[0].get<double>(), -1.0, 1e-12);  // rotation by pi about z
  EXPECT_NEAR(m[5].get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(m[10].get<double>(), 1.0, 1e-12);

  const auto round = bopModelInfo(*mesh, {1, true});
  EXPECT_TRUE(round.contains("symmetries_continuous"));
  EXPECT_FALSE(round.contains("symmetries_discrete"));
  EXPECT_FALSE(bopModelInfo(*mesh, {1, false}).contains("symmetries_discrete"));
}

TEST(BopWriter, SceneFilesDescribeEachFrame) {
  TempDir dir("bop_scene");
  auto writer = BopSceneWriter::open(dir.path());
  ASSERT_TRUE(writer) << writer.error().describe();
  const auto a = syntheticFrame(1);
  const auto b = syntheticFrame(2);
  ASSERT_TRUE(writer->addFrame(a));
  ASSERT_TRUE(writer->addFrame(b));
  EXPECT_EQ(writer->imageCount(), 2);

  const auto scene = dir / "test" / "000001";
  for (const char* f :
       {"depth/000000.png", "depth/000001.png", "gray/000001.png", "cloud/000001.pcd",
        "mask_visib/000001_000002.png", "scene_camera.json", "scene_gt.json", "scene_gt_info.json"})
    EXPECT_TRUE(fs::exists(scene / f)) << f;
  EXPECT_TRUE(fs::exists(dir / "camera.json"));

  const auto cam = readJson(scene / "scene_camera.json");
  ASSERT_EQ(cam.size(), 2u);
  EXPECT_EQ(cam["0"]["depth_scale"], 0.1);
  EXPECT_EQ(cam["0"]["cam_K"][0], a.intrinsics.fx);
  EXPECT_EQ(cam["0"]["cam_K"][5], a.intrinsics.cy);
  const Pose c2w = a.worldFromCamera.inverse();
  EXPECT_NEAR(cam["0"]["cam_t_w2c"][2].get<double>(), c2w.translation().z() * 1000, 1e-9);

  const auto gt = readJson(scene / "scene_gt.json");
  ASSERT_EQ(gt["1"].size(), b.groundTruth->objects.size());
  const auto& obj = b.groundTruth->objects[1];
  const Pose m2c = b.worldFromCamera.inverse() * obj.pose;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(gt["1"][1]["cam_t_m2c"][i].get<double>(), m2c.translation()[i] * 1000, 1e-9);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(gt["1"][1]["cam_R_m2c"][i * 3 + j].get<double>(), m2c.linear()(i, j), 1e-12);
  }
  EXPECT_EQ(gt["1"][1]["obj_id"], 1);

  // Object 0 covers the top-left quarter of the mask, object 3 the bottom-left, object 7 nothing.
  const auto info = readJson(scene / "scene_gt_info.json");
  const auto& i0 = info["0"][0];
  const long quarter = 8 * 6;
  EXPECT_EQ(i0["px_count_visib"], quarter);
  EXPECT_EQ(i0["bbox_visib"], nlohmann::json::array({0, 0, 8, 6}));
  EXPECT_EQ(i0["visib_fract"], a.groundTruth->objects[0].visibleFraction);
  EXPECT_EQ(i0["px_count_all"], std::lround(quarter / a.groundTruth->objects[0].visibleFraction));
  long valid = 0;
  for (std::size_t y = 0; y < 6; ++y)
    for (std::size_t x = 0; x < 8; ++x) valid += a.depth.at<float>(x, y) > 0;
  EXPECT_EQ(i0["px_count_valid"], valid);
  EXPECT_EQ(info["0"][1]["bbox_visib"], nlohmann::json::array({0, 6, 8, 6}));
  EXPECT_EQ(info["0"][2]["px_count_visib"], 0);
  EXPECT_EQ(info["0"][2]["bbox_visib"], nlohmann::json::array({-1, -1, -1, -1}));

  auto mask = readPng(scene / "mask_visib" / "000000_000001.png");
  ASSERT_TRUE(mask);
  EXPECT_EQ(mask->format, PixelFormat::Gray8);
  EXPECT_EQ(mask->at<std::uint8_t>(0, 11), 255);
  EXPECT_EQ(mask->at<std::uint8_t>(0, 0), 0);
  auto depth = readDepthPng(scene / "depth" / "000000.png");
  ASSERT_TRUE(depth);
  EXPECT_NEAR(depth->at<float>(1, 0), a.depth.at<float>(1, 0), 0.5e-4f);
  auto cloud = readCloud(scene / "cloud" / "000000.pcd");
  ASSERT_TRUE(cloud);
  expectSameCloud(a.cloud, *cloud);
}

TEST(BopWriter, RefusesFramesWithoutGroundTruthAndExistingScenes) {
  TempDir dir("bop_err");
  auto writer = BopSceneWriter::open(dir.path());
  ASSERT_TRUE(writer);
  Frame real = syntheticFrame();
  real.groundTruth.reset();
  auto s = writer->addFrame(real);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("ground truth"), std::string::npos);
  ASSERT_TRUE(writer->addFrame(syntheticFrame()));
  auto again = BopSceneWriter::open(dir.path());
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().message.find("new folder"), std::string::npos);
}
