// `pdk dataset` end to end: the BOP files it writes hold what VirtualCapture renders for the
// same parameters and seed, and the same command writes the same bytes.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/archive/archive.hpp"
#include "engine/io/cloud_io.hpp"
#include "engine/io/image_io.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/services/capture.hpp"
#include "engine/sim/simulated_cell.hpp"

namespace fs = std::filesystem;
using namespace pdk;
using Json = nlohmann::json;

namespace {

fs::path workDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("pdk_dataset_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

/// Runs `pdk dataset` with two small frames; returns the exit code, stderr goes to `log`.
int runDataset(const fs::path& out, int seed, const fs::path& log) {
  const std::string command = std::string("\"") + PDK_CLI + "\" --plugin-dir \"" + PDK_PLUGIN_DIR +
                              "\" dataset \"" + PDK_DEMO_ARCHIVE + "\" -o \"" + out.string() +
                              "\" --frames 2 --seed " + std::to_string(seed) +
                              " --parts-min 3 --parts-max 6 --resolution-scale 0.25 > \"" +
                              log.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Json readJson(const fs::path& path) { return Json::parse(slurp(path)); }

/// Every regular file under `dir`, relative.
std::vector<fs::path> filesUnder(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir));
  std::sort(files.begin(), files.end());
  return files;
}

class DatasetCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    first_ = workDir("a");
    ASSERT_EQ(runDataset(first_, 11, first_.string() + ".log"), 0)
        << slurp(first_.string() + ".log");
  }
  static void TearDownTestSuite() { fs::remove_all(first_.parent_path()); }
  static fs::path first_;
};
fs::path DatasetCli::first_;

}  // namespace

TEST_F(DatasetCli, WritesTheBopLayout) {
  for (const char* f : {"camera.json", "pdk_dataset.json", "models/obj_000001.ply",
                        "models/models_info.json", "test/000001/scene_camera.json",
                        "test/000001/scene_gt.json", "test/000001/scene_gt_info.json"})
    EXPECT_TRUE(fs::exists(first_ / f)) << f;
  const auto scene = first_ / "test" / "000001";
  const auto gt = readJson(scene / "scene_gt.json");
  const auto info = readJson(scene / "scene_gt_info.json");
  const auto camera = readJson(scene / "scene_camera.json");
  ASSERT_EQ(gt.size(), 2u);
  ASSERT_EQ(camera.size(), 2u);
  for (const char* im : {"0", "1"}) {
    const std::string name = std::string("00000") + im;
    for (const char* sub : {"depth", "gray"})
      EXPECT_TRUE(fs::exists(scene / sub / (name + ".png"))) << sub;
    EXPECT_TRUE(fs::exists(scene / "cloud" / (name + ".pcd")));
    ASSERT_EQ(info[im].size(), gt[im].size());
    EXPECT_GE(gt[im].size(), 1u);
    EXPECT_LE(gt[im].size(), 6u);
    for (std::size_t k = 0; k < gt[im].size(); ++k) {
      char mask[64];
      std::snprintf(mask, sizeof mask, "%s_%06zu.png", name.c_str(), k);
      EXPECT_TRUE(fs::exists(scene / "mask_visib" / mask)) << mask;
      EXPECT_EQ(gt[im][k]["obj_id"], 1);
      EXPECT_EQ(gt[im][k]["cam_R_m2c"].size(), 9u);
    }
    EXPECT_EQ(camera[im]["depth_scale"], 0.1);
  }
  const auto models = readJson(first_ / "models" / "models_info.json");
  EXPECT_GT(models["1"]["diameter"].get<double>(), 10.0) << "the part is in mm";
  EXPECT_EQ(models["1"]["symmetries_discrete"].size(), 1u) << "the demo part is 2-fold symmetric";
}

TEST_F(DatasetCli, AnnotationsMatchWhatVirtualCaptureRenders) {
  plugin::Registry registry;
  registry.loadDirectory(PDK_PLUGIN_DIR);
  const auto* impl = registry.find(ServiceType::Capture3D, "VirtualCapture");
  ASSERT_NE(impl, nullptr) << "VirtualCapture is not built in " << PDK_PLUGIN_DIR;
  auto loaded = archive::openArchive(PDK_DEMO_ARCHIVE);
  ASSERT_TRUE(loaded) << loaded.error().describe();
  const auto made = readJson(first_ / "pdk_dataset.json");
  const auto scene = first_ / "test" / "000001";
  const auto gt = readJson(scene / "scene_gt.json");
  const auto info = readJson(scene / "scene_gt_info.json");

  for (const auto& image : made["images"]) {
    const int im = image["im_id"];
    const std::string key = std::to_string(im);
    const int parts = image["part_count"];
    EXPECT_GE(parts, 3);
    EXPECT_LE(parts, 6);
    Json params = made["capture_params"];
    params["part_count"] = parts;
    params["seed"] = image["seed"];
    auto camera = plugin::createAs<Capture3D>(registry, "VirtualCapture");
    ASSERT_TRUE(camera);
    ServiceContext context;
    context.cell = &loaded->cell;
    context.dataDir = loaded->dataDir;
    context.simulation = std::make_shared<sim::SimulatedCell>();
    context.seed = image["seed"].get<std::uint64_t>();
    ASSERT_TRUE((*camera)->configure(params::withDefaults(impl->schema, params), context));
    ASSERT_TRUE((*camera)->connect({}));
    auto frame = (*camera)->capture3D({});
    ASSERT_TRUE(frame) << frame.error().describe();

    // As many annotated objects as the frame has ground truth, at the same poses.
    ASSERT_EQ(gt[key].size(), frame->groundTruth->objects.size());
    const Pose cameraFromWorld = frame->worldFromCamera.inverse();
    for (std::size_t k = 0; k < gt[key].size(); ++k) {
      const auto& object = frame->groundTruth->objects[k];
      const Pose m2c = cameraFromWorld * object.pose;
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(gt[key][k]["cam_t_m2c"][a].get<double>(), 1000 * m2c.translation()[a], 1e-6);
      EXPECT_NEAR(info[key][k]["visib_fract"].get<double>(), object.visibleFraction, 1e-12);
      long visible = 0;
      const auto& mask = frame->groundTruth->instanceMask;
      for (std::size_t y = 0; y < mask.height; ++y)
        for (std::size_t x = 0; x < mask.width; ++x)
          visible += mask.at<std::uint16_t>(x, y) == object.id + 1;
      EXPECT_EQ(info[key][k]["px_count_visib"], visible);
    }
    // The cloud is the frame's, bit for bit; the depth is within the 0.1 mm steps.
    auto cloud = io::readCloud(scene / "cloud" / ("00000" + key + ".pcd"));
    ASSERT_TRUE(cloud) << cloud.error().describe();
    ASSERT_EQ(cloud->size(), frame->cloud.size());
    EXPECT_EQ(cloud->width, frame->cloud.width);
    EXPECT_EQ(std::memcmp(cloud->points.data(), frame->cloud.points.data(),
                          cloud->points.size() * sizeof(Eigen::Vector3f)),
              0);
    auto depth = io::readDepthPng(scene / "depth" / ("00000" + key + ".png"));
    ASSERT_TRUE(depth);
    ASSERT_EQ(depth->width, frame->depth.width);
    for (std::size_t y = 0; y < depth->height; y += 7)
      for (std::size_t x = 0; x < depth->width; x += 7)
        EXPECT_NEAR(depth->at<float>(x, y), frame->depth.at<float>(x, y), 0.51e-4f);
    (*camera)->disconnect();
  }
}

TEST_F(DatasetCli, SameSeedSameFilesOtherSeedOtherPiles) {
  const auto second = workDir("b");
  ASSERT_EQ(runDataset(second, 11, second.string() + ".log"), 0) << slurp(second.string() + ".log");
  const auto files = filesUnder(first_);
  ASSERT_EQ(files, filesUnder(second));
  for (const auto& f : files)
    EXPECT_TRUE(slurp(first_ / f) == slurp(second / f)) << f << " differs";

  const auto other = workDir("c");
  ASSERT_EQ(runDataset(other, 12, other.string() + ".log"), 0) << slurp(other.string() + ".log");
  EXPECT_NE(slurp(first_ / "test/000001/scene_gt.json"),
            slurp(other / "test/000001/scene_gt.json"));
}

TEST_F(DatasetCli, RefusesANonEmptyOutputFolder) {
  const auto log = first_.string() + ".again.log";
  EXPECT_EQ(runDataset(first_, 11, log), 1);
  EXPECT_NE(slurp(log).find("not empty"), std::string::npos) << slurp(log);
}
