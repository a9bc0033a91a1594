#include "engine/io/bop_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include "engine/io/cloud_io.hpp"
#include "engine/io/image_io.hpp"
#include "engine/io/mesh_export.hpp"

namespace pdk::io {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

Result<Json> readJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in)
    return fail(ErrorCode::NotFound, "'" + path.string() +
                                         "' does not exist: is this a BOP dataset folder written "
                                         "by `pdk dataset`?");
  try {
    return Json::parse(in);
  } catch (const std::exception& e) {
    return fail(ErrorCode::FormatError, "'" + path.string() + "' is not valid JSON: " + e.what());
  }
}

std::string imageName(int id) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%06d", id);
  return buffer;
}

/// Rotation (row-major 9) and translation (mm) as a pose in metres.
Result<Pose> poseFrom(const Json& r, const Json& t, const std::string& where) {
  if (!r.is_array() || r.size() != 9 || !t.is_array() || t.size() != 3)
    return fail(ErrorCode::FormatError, where + ": a rotation needs 9 and a translation 3 numbers");
  Pose p = Pose::Identity();
  for (int i = 0; i < 9; ++i) p.linear()(i / 3, i % 3) = r[static_cast<std::size_t>(i)].get<double>();
  for (int i = 0; i < 3; ++i)
    p.translation()[i] = t[static_cast<std::size_t>(i)].get<double>() * 1e-3;
  // Re-orthonormalise (JSON rounding).
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(p.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  p.linear() = svd.matrixU() * svd.matrixV().transpose();
  return p;
}

}  // namespace

Result<BopDataset> openBopDataset(const fs::path& dir, const std::string& split) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return fail(ErrorCode::NotFound, "the dataset folder '" + dir.string() + "' does not exist");
  BopDataset d;
  d.dir = dir;
  d.split = split;
  auto info = readJson(dir / "models" / "models_info.json");
  if (!info) return std::unexpected(info.error());
  if (!info->is_object() || info->empty())
    return fail(ErrorCode::FormatError, "models/models_info.json lists no model");
  const auto first = info->begin();
  try {
    d.model.objId = std::stoi(first.key());
  } catch (...) {
    return fail(ErrorCode::FormatError, "models/models_info.json: key '" + first.key() +
                                            "' is not an object id");
  }
  const Json& m = first.value();
  if (!m.contains("diameter") || !m["diameter"].is_number())
    return fail(ErrorCode::FormatError,
                "models/models_info.json: " + first.key() + ".diameter is missing");
  d.model.diameter = m["diameter"].get<double>() * 1e-3;
  d.model.symmetries.push_back(Pose::Identity());
  if (m.contains("symmetries_discrete"))
    for (const auto& s : m["symmetries_discrete"]) {
      if (!s.is_array() || s.size() != 16)
        return fail(ErrorCode::FormatError,
                    "models/models_info.json: a symmetries_discrete entry needs 16 numbers");
      Pose p = Pose::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) p.linear()(r, c) = s[static_cast<std::size_t>(r * 4 + c)];
        p.translation()[r] = s[static_cast<std::size_t>(r * 4 + 3)].get<double>() * 1e-3;
      }
      d.model.symmetries.push_back(p);
    }
  if (m.contains("symmetries_continuous"))
    for (const auto& s : m["symmetries_continuous"]) {
      const Json axis = s.value("axis", Json::array({0, 0, 1}));
      const Json offset = s.value("offset", Json::array({0, 0, 0}));
      if (!axis.is_array() || axis.size() != 3 || !offset.is_array() || offset.size() != 3)
        return fail(ErrorCode::FormatError,
                    "models/models_info.json: a symmetries_continuous entry needs axis and offset");
      const Eigen::Vector3d a(axis[0], axis[1], axis[2]);
      const Eigen::Vector3d o =
          Eigen::Vector3d(offset[0], offset[1], offset[2]) * 1e-3;
      d.model.continuousSymmetry = true;
      // BOP discretises continuous symmetries; 1 degree steps here.
      for (int k = 1; k < 360; ++k) {
        Pose p = Pose::Identity();
        p.linear() = Eigen::AngleAxisd(k * std::numbers::pi / 180.0, a.normalized()).toRotationMatrix();
        p.translation() = o - p.linear() * o;
        d.model.symmetries.push_back(p);
      }
    }
  char modelName[32];
  std::snprintf(modelName, sizeof modelName, "obj_%06d.ply", d.model.objId);
  d.model.meshFile = dir / "models" / modelName;
  auto mesh = io::loadIndexedMesh(d.model.meshFile, 1e-3);
  if (!mesh) return std::unexpected(mesh.error());
  for (const auto& v : mesh->vertices) d.model.vertices.push_back(v.cast<double>());
  if (d.model.vertices.size() > 2000) {  // MSSD over an even subset keeps evaluation fast
    std::vector<Eigen::Vector3d> subset;
    const double step = d.model.vertices.size() / 2000.0;
    for (double i = 0; i < d.model.vertices.size(); i += step)
      subset.push_back(d.model.vertices[static_cast<std::size_t>(i)]);
    d.model.vertices = std::move(subset);
  }

  const fs::path splitDir = dir / split;
  if (!fs::is_directory(splitDir, ec))
    return fail(ErrorCode::NotFound, "the dataset has no '" + split + "' folder");
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(splitDir, ec))
    if (e.is_directory() && fs::exists(e.path() / "scene_gt.json")) scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  for (const auto& scene : scenes) {
    auto gt = readJson(scene / "scene_gt.json");
    if (!gt) return std::unexpected(gt.error());
    std::vector<int> ids;
    for (const auto& [key, value] : gt->items()) {
      try {
        ids.push_back(std::stoi(key));
      } catch (...) {
        return fail(ErrorCode::FormatError,
                    (scene / "scene_gt.json").string() + ": key '" + key + "' is not an image id");
      }
    }
    std::sort(ids.begin(), ids.end());
    for (int id : ids) d.images.push_back({scene, id});
  }
  if (d.images.empty())
    return fail(ErrorCode::NotFound, "the dataset's '" + split + "' folder holds no image");
  return d;
}

Result<Frame> loadBopFrame(const BopDataset& dataset, std::size_t index) {
  if (index >= dataset.images.size())
    return fail(ErrorCode::NotFound, "the dataset has no image " + std::to_string(index));
  const BopImage& image = dataset.images[index];
  const std::string key = std::to_string(image.imageId);
  const std::string where = image.sceneDir.filename().string() + "/" + key;
  auto cameras = readJson(image.sceneDir / "scene_camera.json");
  if (!cameras) return std::unexpected(cameras.error());
  auto gts = readJson(image.sceneDir / "scene_gt.json");
  if (!gts) return std::unexpected(gts.error());
  auto infos = readJson(image.sceneDir / "scene_gt_info.json");
  if (!infos) return std::unexpected(infos.error());
  if (!cameras->contains(key) || !gts->contains(key))
    return fail(ErrorCode::FormatError, "image " + where + " is missing in scene_camera.json or "
                                        "scene_gt.json");
  const Json& cam = (*cameras)[key];
  Frame frame;
  frame.sequence = static_cast<std::uint64_t>(image.imageId);
  frame.source = "bop:" + where;
  try {
    const auto& k = cam.at("cam_K");
    frame.intrinsics.fx = k.at(0);
    frame.intrinsics.cx = k.at(2);
    frame.intrinsics.fy = k.at(4);
    frame.intrinsics.cy = k.at(5);
    if (cam.contains("cam_R_w2c") && cam.contains("cam_t_w2c")) {
      auto cameraFromWorld = poseFrom(cam["cam_R_w2c"], cam["cam_t_w2c"], where);
      if (!cameraFromWorld) return std::unexpected(cameraFromWorld.error());
      frame.worldFromCamera = cameraFromWorld->inverse();
    }
  } catch (const std::exception& e) {
    return fail(ErrorCode::FormatError,
                "scene_camera.json of image " + where + ": " + e.what());
  }
  const std::string name = imageName(image.imageId);
  const fs::path cloudFile = image.sceneDir / "cloud" / (name + ".pcd");
  const fs::path depthFile = image.sceneDir / "depth" / (name + ".png");
  std::error_code ec;
  if (fs::exists(cloudFile, ec)) {
    auto cloud = io::readCloud(cloudFile);
    if (!cloud) return std::unexpected(cloud.error());
    frame.cloud = std::move(*cloud);
    frame.intrinsics.width = frame.cloud.width;
    frame.intrinsics.height = frame.cloud.height;
  } else {
    auto depth = io::readDepthPng(depthFile);
    if (!depth) return std::unexpected(depth.error());
    frame.intrinsics.width = depth->width;
    frame.intrinsics.height = depth->height;
    frame.cloud.width = depth->width;
    frame.cloud.height = depth->height;
    frame.cloud.points.resize(depth->width * depth->height);
    for (std::size_t y = 0; y < depth->height; ++y)
      for (std::size_t x = 0; x < depth->width; ++x) {
        const float z = depth->at<float>(x, y);
        frame.cloud.points[y * depth->width + x] =
            z > 0 ? Eigen::Vector3f((frame.intrinsics.ray(double(x), double(y)) * z).cast<float>())
                  : Eigen::Vector3f::Constant(NAN);
      }
    frame.depth = std::move(*depth);
  }
  GroundTruth truth;
  const Json& list = (*gts)[key];
  const Json infoList = infos->contains(key) ? (*infos)[key] : Json::array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Json& g = list[i];
    if (g.value("obj_id", dataset.model.objId) != dataset.model.objId) continue;
    auto cameraFromModel =
        poseFrom(g.value("cam_R_m2c", Json()), g.value("cam_t_m2c", Json()),
                 "scene_gt.json of image " + where);
    if (!cameraFromModel) return std::unexpected(cameraFromModel.error());
    ObjectPose o;
    o.id = static_cast<std::int64_t>(i);
    o.pose = frame.worldFromCamera * *cameraFromModel;
    o.visibleFraction =
        i < infoList.size() ? infoList[i].value("visib_fract", -1.0) : -1.0;
    truth.objects.push_back(o);
  }
  frame.groundTruth = std::move(truth);
  return frame;
}

}  // namespace pdk::io
