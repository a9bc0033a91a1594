// `pdk localize` end to end: the same scene (camera-facing samples of the hat at a known pose)
// written as PCD ascii, binary and binary_compressed and PLY ascii and binary, in metres and in
// millimetres, must give the same pose back.

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "engine/core/pose.hpp"
#include "engine/io/cloud_io.hpp"
#include "engine/io/mesh_export.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kHat = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo/models/part/hat_part.stl";

pdk::Pose truthPose() {
  pdk::Pose p = pdk::Pose::Identity();
  p.translation() = Eigen::Vector3d(0.02, -0.01, 1.2);
  p.linear() = (Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return p;
}

/// Dense camera-facing samples of the hat's faces at truthPose (camera at the origin).
pdk::PointCloud scene() {
  auto mesh = pdk::io::loadIndexedMesh(kHat, 0.001);
  EXPECT_TRUE(mesh.has_value());
  const pdk::Pose pose = truthPose();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  pdk::PointCloud cloud;
  for (const auto& f : mesh->faces) {
    const Eigen::Vector3d a = pose * mesh->vertices[f[0]].cast<double>();
    const Eigen::Vector3d b = pose * mesh->vertices[f[1]].cast<double>();
    const Eigen::Vector3d c = pose * mesh->vertices[f[2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.dot(a) >= 0) continue;  // faces away from the camera
    const int count = static_cast<int>(0.5 * n.norm() / 1e-6);  // one per mm^2
    for (int i = 0; i < count; ++i) {
      double s = std::sqrt(u(rng)), t = u(rng);
      const Eigen::Vector3d p = (1 - s) * a + s * (1 - t) * b + s * t * c;
      cloud.points.push_back(p.cast<float>());
    }
  }
  cloud.width = cloud.points.size();
  cloud.height = 1;
  return cloud;
}

nlohmann::json run(const std::string& args) {
  const std::string command = std::string(PDK_CLI) + " -q --plugin-dir " + PDK_PLUGIN_DIR +
                              " localize --model " + kHat.string() + " --symmetry 2 " + args;
  std::unique_ptr<FILE, decltype(&pclose)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return nlohmann::json::parse(out, nullptr, false);
}

TEST(LocalizeCli, ReadsEveryCloudEncodingInMetresAndMillimetres) {
  const fs::path dir = fs::temp_directory_path() / ("pdk_localize_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const pdk::PointCloud cloud = scene();
  struct Case {
    std::string file;
    pdk::io::CloudWriteOptions options;
    std::string unit;
  };
  std::vector<Case> cases;
  using pdk::io::PcdEncoding, pdk::io::PlyEncoding, pdk::io::LengthUnit;
  cases.push_back({"ascii.pcd", {LengthUnit::Metres, PcdEncoding::Ascii, PlyEncoding::Binary}, "m"});
  cases.push_back({"binary.pcd", {LengthUnit::Metres, PcdEncoding::Binary, PlyEncoding::Binary}, "m"});
  cases.push_back({"compressed_mm.pcd",
                   {LengthUnit::Millimetres, PcdEncoding::BinaryCompressed, PlyEncoding::Binary},
                   "mm"});
  cases.push_back({"ascii_mm.ply", {LengthUnit::Millimetres, PcdEncoding::Ascii, PlyEncoding::Ascii},
                   "mm"});
  cases.push_back({"binary.ply", {LengthUnit::Metres, PcdEncoding::Ascii, PlyEncoding::Binary}, "m"});
  std::optional<Eigen::Vector3d> first;  // every encoding must give the same pose
  for (const auto& c : cases) {
    ASSERT_TRUE(pdk::io::writeCloud(dir / c.file, cloud, c.options)) << c.file;
    const auto json = run("--scene " + (dir / c.file).string() + " --unit " + c.unit);
    ASSERT_TRUE(json.is_object()) << c.file;
    ASSERT_FALSE(json["poses"].empty()) << c.file;
    const auto& m = json["poses"][0]["pose"];
    const double scale = c.unit == "mm" ? 1e-3 : 1.0;
    const Eigen::Vector3d t(m[0][3].get<double>() * scale, m[1][3].get<double>() * scale,
                            m[2][3].get<double>() * scale);
    // The scene sees the part's inner faces through it (no occlusion), which the refinement
    // cannot fully explain: within 5 mm of the truth (3 % of the part's size), and the same
    // pose, within 0.1 mm (float files, mm rounding), from every encoding.
    EXPECT_LT((t - truthPose().translation()).norm(), 0.005) << c.file;
    if (!first) first = t;
    EXPECT_LT((t - *first).norm(), 1e-4) << c.file;
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = m[i][j].get<double>();
    // z axes agree (the 2-fold symmetry may turn x and y).
    EXPECT_GT(r.col(2).dot(truthPose().linear().col(2)), std::cos(0.05)) << c.file;
    EXPECT_EQ(json["unit"], c.unit) << c.file;
  }
  fs::remove_all(dir);
}

}  // namespace
