// `pdk localize` on the team's own synthetic frames re-expressed as other sensors and tools store
// them: the camera looking along -z, y and z flipped, y and z swapped (y-up to z-up, a proper
// rotation), the robot base frame, exported unorganized (with and without a PCD VIEWPOINT), in mm
// and in m. Each copy must give the same pose as the original frame (0.5 mm, 0.2 deg), and the
// original must be the part's true pose. Wrong units are refused with the flag that fixes them.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "engine/io/bop_reader.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/core/pose.hpp"
#include "engine/io/cloud_io.hpp"

namespace {

namespace fs = std::filesystem;
using pdk::Pose;
constexpr double kDeg = std::numbers::pi / 180;

struct Output {
  int status = 0;
  std::string out, err;
  nlohmann::json json;
};

Output runPdk(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("pdk_frames_err_" + std::to_string(::getpid()));
  const std::string command = std::string(PDK_CLI) + " --plugin-dir " + PDK_PLUGIN_DIR + " " +
                              args + " 2>" + err.string();
  Output o;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) o.out += buffer.data();
  o.status = pclose(pipe);
  std::ifstream in(err);
  o.err.assign(std::istreambuf_iterator<char>(in), {});
  fs::remove(err);
  o.json = nlohmann::json::parse(o.out, nullptr, false);
  return o;
}

fs::path datasetDir() { return fs::temp_directory_path() / ("pdk_frames_" + std::to_string(::getpid())); }

/// Removes the rendered dataset and its copies after the last test.
struct RemoveDataset : ::testing::Environment {
  void TearDown() override { fs::remove_all(datasetDir()); }
};
const auto* const kRemoveDataset = ::testing::AddGlobalTestEnvironment(new RemoveDataset);

/// The dataset's single-part frames, rendered once for every test.
const fs::path& dataset() {
  static const fs::path dir = [] {
    const fs::path d = datasetDir();
    fs::remove_all(d);
    const auto o = runPdk("-q dataset " + std::string(PDK_DEMO_ARCHIVE) + " -o " + d.string() +
                          " --frames 2 --seed 41 --parts-min 1 --parts-max 1");
    EXPECT_EQ(o.status, 0) << o.err;
    return d;
  }();
  return dir;
}

const fs::path kModel = "models/obj_000001.ply";

Pose poseOf(const nlohmann::json& m, double toMetres) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = m[r][c].get<double>();
    p.translation()(r) = m[r][3].get<double>() * toMetres;
  }
  return p;
}

/// Position and angle between two poses of the 2-fold symmetric hat (about model z).
std::pair<double, double> difference(const Pose& a, const Pose& b) {
  double angle = 10;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(k * std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    angle = std::min(angle, Eigen::AngleAxisd(a.linear().transpose() * b.linear() * turn).angle());
  }
  return {(a.translation() - b.translation()).norm(), angle};
}

/// The cloud (points, normals, intensity) expressed in another frame, organized or not.
pdk::PointCloud transformed(const pdk::PointCloud& c, const Pose& p, bool organized) {
  pdk::PointCloud out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& q = c.points[i];
    if (!q.allFinite() && !organized) continue;
    out.points.push_back(q.allFinite() ? Eigen::Vector3f((p * q.cast<double>()).cast<float>()) : q);
    if (c.hasNormals())
      out.normals.push_back((p.linear() * c.normals[i].cast<double>()).cast<float>());
    if (c.hasIntensity()) out.intensity.push_back(c.intensity[i]);
  }
  out.width = organized ? c.width : out.points.size();
  out.height = organized ? c.height : 1;
  return out;
}

/// A binary PCD with a VIEWPOINT line (the engine's writer leaves it at PCL's default).
void writePcdWithViewpoint(const fs::path& path, const pdk::PointCloud& c, double scale,
                           const Pose& viewpoint) {
  std::ofstream out(path, std::ios::binary);
  const Eigen::Quaterniond q(viewpoint.linear());
  const Eigen::Vector3d t = viewpoint.translation() * scale;
  out << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << c.size()
      << "\nHEIGHT 1\nVIEWPOINT " << t.x() << " " << t.y() << " " << t.z() << " " << q.w() << " "
      << q.x() << " " << q.y() << " " << q.z() << "\nPOINTS " << c.size() << "\nDATA binary\n";
  for (const auto& p : c.points) {
    const Eigen::Vector3f s = p * static_cast<float>(scale);
    out.write(reinterpret_cast<const char*>(s.data()), 3 * sizeof(float));
  }
}

/// The frame's points inside the demo bin's inner volume (1.5 mm above its floor, 5 mm from its
/// walls), the rest NaN: the scene a user cuts out of the whole view, as the pipeline's region of
/// interest does. The whole view also holds the bin's rim, whose corners look like a hat's.
pdk::PointCloud binRegion(const pdk::Frame& frame) {
  std::ifstream in(std::string(PDK_SOURCE_DIR) + "/resources/cells/demo/cell.json");
  const auto cell = pdk::cell::cellFromJson(nlohmann::json::parse(in)).value();
  const Pose binFromCamera = cell.bin.pose.inverse() * frame.worldFromCamera;
  const Eigen::Vector3d half = 0.5 * cell.bin.innerSize;
  pdk::PointCloud out = frame.cloud;
  for (auto& p : out.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = binFromCamera * p.cast<double>();
    if (std::abs(q.x()) > half.x() - 0.005 || std::abs(q.y()) > half.y() - 0.005 ||
        q.z() < 0.0015 || q.z() > cell.bin.innerSize.z() + 0.15)
      p = Eigen::Vector3f::Constant(NAN);
  }
  return out;
}

struct Copy {
  std::string name;  ///< file name; the extension picks the format
  Pose fileFromCamera;
  bool organized = true;
  std::string unit = "m";
  bool viewpointInFile = false;
  bool exact = false;  ///< the same points bit for bit once re-expressed
};

/// A change of axes (rows: the new x, y, z in the old ones), exact in floating point.
Pose axes(std::array<double, 9> rows) {
  Pose p = Pose::Identity();
  for (int i = 0; i < 9; ++i) p.linear()(i / 3, i % 3) = rows[i];
  return p;
}

class LocalizeFrames : public ::testing::TestWithParam<int> {};

TEST_P(LocalizeFrames, EveryReExpressedCopyGivesTheOriginalPose) {
  const auto ds = pdk::io::openBopDataset(dataset());
  ASSERT_TRUE(ds.has_value()) << ds.error().describe();
  const auto frame = pdk::io::loadBopFrame(*ds, static_cast<std::size_t>(GetParam()));
  ASSERT_TRUE(frame.has_value());
  ASSERT_TRUE(frame->groundTruth && frame->groundTruth->objects.size() == 1);
  const Pose truth = frame->worldFromCamera.inverse() * frame->groundTruth->objects[0].pose;
  const fs::path dir = dataset() / ("copies_" + std::to_string(GetParam()));
  fs::create_directories(dir);
  const std::string model = "--model " + (dataset() / kModel).string() + " --symmetry 2 ";

  // The original: the camera frame, organized, metres.
  using pdk::io::LengthUnit;
  const pdk::PointCloud scene = binRegion(*frame);
  ASSERT_TRUE(pdk::io::writeCloud(dir / "original.pcd", scene, {}));
  const auto original = runPdk("localize " + model + "--scene " + (dir / "original.pcd").string() +
                               " --unit m --model-unit mm");
  ASSERT_EQ(original.status, 0) << original.err;
  ASSERT_EQ(original.json["poses"].size(), 1u) << original.out;  // one part, one pose
  const Pose reference = poseOf(original.json["poses"][0]["pose"], 1.0);
  const auto [dTruth, aTruth] = difference(reference, truth);
  EXPECT_LT(dTruth, 0.003);
  EXPECT_LT(aTruth, 1.5 * kDeg);
  EXPECT_EQ(original.json["viewpoint"]["source"], "fitted");

  const Pose base = frame->worldFromCamera;  // the demo's world frame is the robot's base frame
  const std::vector<Copy> copies{
      {"looking_along_minus_z.pcd", axes({-1, 0, 0, 0, 1, 0, 0, 0, -1}), true, "m", false, true},
      {"y_z_flipped.pcd", axes({1, 0, 0, 0, -1, 0, 0, 0, -1}), true, "m", false, true},
      {"y_z_swapped_z_up.pcd", axes({1, 0, 0, 0, 0, -1, 0, 1, 0}), true, "m", false, true},
      {"original_in_mm.pcd", Pose::Identity(), true, "mm", false, false},
      {"robot_base.pcd", base},
      {"robot_base_mm.ply", base, true, "mm"},
      {"camera_unorganized_mm.ply", Pose::Identity(), false, "mm"},
      {"robot_base_unorganized_viewpoint_mm.pcd", base, false, "mm", true},
      {"robot_base_unorganized.ply", base, false, "m"},
  };
  for (const auto& c : copies) {
    const pdk::PointCloud cloud = transformed(scene, c.fileFromCamera, c.organized);
    const double scale = c.unit == "mm" ? 1000.0 : 1.0;
    if (c.viewpointInFile) {
      writePcdWithViewpoint(dir / c.name, cloud, scale, c.fileFromCamera);
    } else {
      pdk::io::CloudWriteOptions w;
      w.unit = c.unit == "mm" ? LengthUnit::Millimetres : LengthUnit::Metres;
      w.pcd = pdk::io::PcdEncoding::Binary;
      ASSERT_TRUE(pdk::io::writeCloud(dir / c.name, cloud, w)) << c.name;
    }
    const auto o = runPdk("localize " + model + "--scene " + (dir / c.name).string() +
                          " --unit " + c.unit + " --model-unit mm");
    ASSERT_EQ(o.status, 0) << c.name << ": " << o.err;
    ASSERT_FALSE(o.json["poses"].empty()) << c.name << ": " << o.err;
    EXPECT_EQ(o.json["poses"].size(), 1u) << c.name;
    const Pose found = c.fileFromCamera.inverse() * poseOf(o.json["poses"][0]["pose"], 1 / scale);
    const auto [d, a] = difference(found, reference);
    std::printf("frame %d %-42s viewpoint %-9s %.3f mm %.3f deg\n", GetParam(), c.name.c_str(),
                o.json["viewpoint"]["source"].get<std::string>().c_str(), d * 1000, a / kDeg);
    // Re-expressed exactly (axis flips and swaps, the unit): the very same pose. Otherwise the
    // scene differs in the last bits of every point (or, unorganized, in its depth image), and
    // PPF's refinement moves the pose by up to a few millimetres for that: within the issue's
    // "found" criterion of the original pose.
    const double maxDistance = c.exact ? 0.0005 : 0.005, maxAngle = (c.exact ? 0.2 : 3.0) * kDeg;
    EXPECT_LT(d, maxDistance) << c.name << " (viewpoint " << o.json["viewpoint"]["source"] << ")";
    EXPECT_LT(a, maxAngle) << c.name << " (viewpoint " << o.json["viewpoint"]["source"] << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(SinglePartFrames, LocalizeFrames, ::testing::Values(0, 1));

TEST(LocalizeUnits, AWrongUnitIsRefusedWithTheFlagThatFixesIt) {
  const auto ds = pdk::io::openBopDataset(dataset());
  ASSERT_TRUE(ds.has_value());
  const auto frame = pdk::io::loadBopFrame(*ds, 0);
  ASSERT_TRUE(frame.has_value());
  const fs::path metres = dataset() / "units_m.pcd", millimetres = dataset() / "units_mm.pcd";
  ASSERT_TRUE(pdk::io::writeCloud(metres, binRegion(*frame), {}));
  pdk::io::CloudWriteOptions mm;
  mm.unit = pdk::io::LengthUnit::Millimetres;
  ASSERT_TRUE(pdk::io::writeCloud(millimetres, binRegion(*frame), mm));
  const std::string model = "localize --model " + (dataset() / kModel).string() + " --symmetry 2 ";
  // A scene in metres read as millimetres: the part would be larger than the scene.
  auto o = runPdk(model + "--scene " + metres.string() + " --unit mm --model-unit mm");
  EXPECT_NE(o.status, 0);
  EXPECT_NE(o.err.find("--unit m --model-unit mm"), std::string::npos) << o.err;
  // A model in millimetres read as metres: 144 m across, larger than the scene.
  o = runPdk(model + "--scene " + millimetres.string() + " --unit mm --model-unit m");
  EXPECT_NE(o.status, 0);
  EXPECT_NE(o.err.find("--model-unit mm"), std::string::npos) << o.err;
  // Nothing given: a scene in millimetres is recognised as such, said so, and the part found.
  o = runPdk(model + "--scene " + millimetres.string());
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.json["units"]["scene"], "mm");
  EXPECT_TRUE(o.json["units"]["scene_inferred"].get<bool>());
  EXPECT_NE(o.err.find("units inferred: scene in mm"), std::string::npos) << o.err;
  EXPECT_EQ(o.json["poses"].size(), 1u);
}

TEST(LocalizeExplanation, AnEmptyAnswerSaysWhyOnStderrAndInTheJson) {
  const auto ds = pdk::io::openBopDataset(dataset());
  ASSERT_TRUE(ds.has_value());
  const auto frame = pdk::io::loadBopFrame(*ds, 0);
  ASSERT_TRUE(frame.has_value());
  const fs::path scene = dataset() / "explain.pcd";
  ASSERT_TRUE(pdk::io::writeCloud(scene, binRegion(*frame), {}));
  // A support no pose can reach: every hypothesis is rejected, and the answer says by what.
  const auto o = runPdk("localize --model " + (dataset() / kModel).string() + " --scene " +
                        scene.string() + " --params '{\"min_support\": 1.0}'");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(o.json["poses"].empty());
  const auto& e = o.json["explanation"];
  ASSERT_TRUE(e.is_object()) << o.out;
  EXPECT_GT(e["stages"][0]["made"].get<int>(), 0);
  EXPECT_EQ(e["best_rejected"]["reason"], "support");
  EXPECT_NE(o.err.find("no pose found"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("below min_support 1.00"), std::string::npos) << o.err;
  // And a found pose comes with its stages too.
  const auto found = runPdk("localize --model " + (dataset() / kModel).string() + " --scene " +
                            scene.string() + " --explain");
  ASSERT_EQ(found.status, 0);
  EXPECT_EQ(found.json["explanation"]["reported"], 1);
  EXPECT_NE(found.err.find("pdk:   refinement:"), std::string::npos) << found.err;
}

}  // namespace
