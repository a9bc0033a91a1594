#include "engine/io/bop_writer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/io/atomic_file.hpp"
#include "engine/io/cloud_io.hpp"
#include "engine/io/frame_recorder.hpp"
#include "engine/io/image_io.hpp"

namespace pdk::io {

namespace fs = std::filesystem;
using OJson = nlohmann::ordered_json;

namespace {

OJson rotationJson(const Eigen::Matrix3d& r) {
  OJson a = OJson::array();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a.push_back(r(i, j));
  return a;
}

OJson millimetresJson(const Eigen::Vector3d& t) {
  return OJson::array({t.x() * 1000.0, t.y() * 1000.0, t.z() * 1000.0});
}

/// BOP's JSON layout: one top-level key per line, its value on that line.
std::string bopJson(const OJson& object) {
  std::string text = "{";
  bool first = true;
  for (const auto& [key, value] : object.items()) {
    text += first ? "\n" : ",\n";
    text += "  " + OJson(key).dump() + ": " + value.dump();
    first = false;
  }
  return text + (first ? "}\n" : "\n}\n");
}

std::string imageName(int image) { return frameFolderName(static_cast<std::size_t>(image)); }

/// [x, y, w, h] of a pixel box, or BOP's [-1, -1, -1, -1] when it is empty.
struct Box {
  long x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  void add(long x, long y) {
    if (x1 < x0) {
      x0 = x1 = x;
      y0 = y1 = y;
      return;
    }
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  bool empty() const { return x1 < x0; }
  OJson json() const {
    if (empty()) return OJson::array({-1, -1, -1, -1});
    return OJson::array({x0, y0, x1 - x0 + 1, y1 - y0 + 1});
  }
};

/// Image box of the projected model, clipped to the image (the silhouette of the whole part).
Box projectedBox(const IndexedMesh& modelMm, const Pose& cameraFromModel,
                 const CameraIntrinsics& k) {
  Box box;
  for (const auto& v : modelMm.vertices) {
    const Eigen::Vector3d p = cameraFromModel * (v.cast<double>() / 1000.0);
    if (p.z() <= 1e-6) continue;
    const Eigen::Vector2d uv = k.project(p);
    const long x = std::clamp(std::lround(uv.x()), 0L, static_cast<long>(k.width) - 1);
    const long y = std::clamp(std::lround(uv.y()), 0L, static_cast<long>(k.height) - 1);
    box.add(x, y);
  }
  return box;
}

/// Depth for depth/xxxxxx.png: the frame's depth image, else the z of its organized cloud.
Result<Image> depthOf(const Frame& frame) {
  if (!frame.depth.empty()) return frame.depth;
  if (!frame.cloud.isOrganized())
    return fail(ErrorCode::InvalidInput, "frame " + std::to_string(frame.sequence) +
                                             " has neither a depth image nor an organized cloud");
  Image depth = Image::zeros(frame.cloud.width, frame.cloud.height, PixelFormat::Depth32F);
  for (std::size_t i = 0; i < frame.cloud.size(); ++i)
    if (frame.cloud.isValid(i))
      depth.set<float>(i % frame.cloud.width, i / frame.cloud.width, frame.cloud.points[i].z());
  return depth;
}

Status createFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    return fail(ErrorCode::InvalidInput, "cannot create '" + dir.string() + "': " + ec.message());
  return {};
}

}  // namespace

OJson bopModelInfo(const IndexedMesh& meshMm, const cell::Symmetry& symmetry) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (const auto& v : meshMm.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3d size = (hi - lo).cast<double>();
  OJson info{{"diameter", meshDiameter(meshMm.vertices)},
             {"min_x", double(lo.x())},
             {"min_y", double(lo.y())},
             {"min_z", double(lo.z())},
             {"size_x", size.x()},
             {"size_y", size.y()},
             {"size_z", size.z()}};
  if (symmetry.continuous) {
    info["symmetries_continuous"] =
        OJson::array({OJson{{"axis", {0, 0, 1}}, {"offset", {0, 0, 0}}}});
  } else if (symmetry.discreteOrder > 1) {
    OJson list = OJson::array();
    for (int k = 1; k < symmetry.discreteOrder; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / symmetry.discreteOrder;
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      m.topLeftCorner<3, 3>() =
          Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      OJson flat = OJson::array();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) flat.push_back(std::abs(m(r, c)) < 1e-15 ? 0.0 : m(r, c));
      list.push_back(flat);
    }
    info["symmetries_discrete"] = list;
  }
  return info;
}

Result<IndexedMesh> writeBopModel(const fs::path& dir, const fs::path& meshFile, double meshScale,
                                  const cell::Symmetry& symmetry, int objId) {
  auto mesh = loadIndexedMesh(meshFile, meshScale * 1000.0);
  if (!mesh) return std::unexpected(mesh.error());
  const fs::path models = dir / "models";
  if (auto s = createFolder(models); !s) return std::unexpected(s.error());
  char name[32];
  std::snprintf(name, sizeof(name), "obj_%06d.ply", objId);
  if (auto s = writePlyMesh(models / name, *mesh); !s) return std::unexpected(s.error());
  OJson info = OJson::object();
  info[std::to_string(objId)] = bopModelInfo(*mesh, symmetry);
  if (auto s = writeTextAtomic(models / "models_info.json", bopJson(info)); !s)
    return std::unexpected(s.error());
  return mesh;
}

Result<BopSceneWriter> BopSceneWriter::open(const fs::path& dir, int sceneId,
                                            const std::string& split,
                                            std::optional<IndexedMesh> modelMm) {
  BopSceneWriter w;
  w.dir_ = dir;
  w.scene_ = dir / split / frameFolderName(static_cast<std::size_t>(sceneId));
  w.model_ = std::move(modelMm);
  std::error_code ec;
  if (fs::exists(w.scene_ / "scene_gt.json", ec))
    return fail(
        ErrorCode::InvalidInput,
        "'" + w.scene_.string() + "' holds a scene already; write the dataset into a new folder");
  for (const char* sub : {"depth", "gray", "mask_visib", "cloud"})
    if (auto s = createFolder(w.scene_ / sub); !s) return std::unexpected(s.error());
  return w;
}

Status BopSceneWriter::addFrame(const Frame& frame, int objId) {
  if (!frame.groundTruth)
    return fail(
        ErrorCode::InvalidInput,
        "frame " + std::to_string(frame.sequence) +
            " has no ground truth: BOP annotations need a simulated capture (VirtualCapture)");
  if (!frame.intrinsics.isValid())
    return fail(ErrorCode::InvalidInput,
                "frame " + std::to_string(frame.sequence) + " has no valid intrinsics");
  const auto& gt = *frame.groundTruth;
  const auto& k = frame.intrinsics;
  const int image = nextImage_;
  const std::string name = imageName(image);
  const std::string key = std::to_string(image);

  auto depth = depthOf(frame);
  if (!depth) return std::unexpected(depth.error());
  if (auto s = writeDepthPng(scene_ / "depth" / (name + ".png"), *depth); !s) return s;
  if (!frame.gray.empty())
    if (auto s = writePng(scene_ / "gray" / (name + ".png"), frame.gray); !s) return s;
  if (!frame.cloud.empty())
    if (auto s = writePcd(scene_ / "cloud" / (name + ".pcd"), frame.cloud); !s) return s;

  const Pose cameraFromWorld = frame.worldFromCamera.inverse();
  camera_[key] = OJson{{"cam_K", {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0}},
                       {"depth_scale", kDepthScaleMm},
                       {"cam_R_w2c", rotationJson(cameraFromWorld.linear())},
                       {"cam_t_w2c", millimetresJson(cameraFromWorld.translation())}};

  const Image& mask = gt.instanceMask;
  const bool haveMask = !mask.empty() && mask.format == PixelFormat::Gray16;
  if (!mask.empty() && !haveMask)
    return fail(ErrorCode::InvalidInput, "the frame's instance mask must be Gray16");
  OJson gtList = OJson::array(), infoList = OJson::array();
  for (std::size_t i = 0; i < gt.objects.size(); ++i) {
    const auto& object = gt.objects[i];
    const Pose cameraFromModel = cameraFromWorld * object.pose;
    gtList.push_back(OJson{{"cam_R_m2c", rotationJson(cameraFromModel.linear())},
                           {"cam_t_m2c", millimetresJson(cameraFromModel.translation())},
                           {"obj_id", objId}});

    Image visible = Image::zeros(k.width, k.height, PixelFormat::Gray8);
    Box box;
    long visiblePixels = 0, validPixels = 0;
    if (haveMask) {
      const auto label = static_cast<std::uint16_t>(object.id + 1);
      const std::size_t w = std::min(mask.width, k.width), h = std::min(mask.height, k.height);
      for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) {
          if (mask.at<std::uint16_t>(x, y) != label) continue;
          visible.set<std::uint8_t>(x, y, 255);
          box.add(static_cast<long>(x), static_cast<long>(y));
          ++visiblePixels;
          if (x < depth->width && y < depth->height && depth->at<float>(x, y) > 0) ++validPixels;
        }
    }
    char maskName[48];
    std::snprintf(maskName, sizeof(maskName), "%s_%06zu.png", name.c_str(), i);
    if (auto s = writePng(scene_ / "mask_visib" / maskName, visible); !s) return s;

    // BOP's px_count_all counts the unoccluded silhouette; the capture reports the visible
    // fraction (visible / unoccluded pixels), so the silhouette follows from it.
    double fraction = object.visibleFraction;
    long allPixels = visiblePixels;
    if (fraction > 0)
      allPixels = std::lround(visiblePixels / fraction);
    else if (fraction < 0)
      fraction = visiblePixels > 0 ? 1.0 : 0.0;
    const Box objBox = model_ ? projectedBox(*model_, cameraFromModel, k) : box;
    infoList.push_back(OJson{{"bbox_obj", objBox.json()},
                             {"bbox_visib", box.json()},
                             {"px_count_all", allPixels},
                             {"px_count_valid", validPixels},
                             {"px_count_visib", visiblePixels},
                             {"visib_fract", fraction}});
  }
  gt_[key] = gtList;
  gtInfo_[key] = infoList;

  if (image == 0) {
    OJson camera{{"cx", k.cx},      {"cy", k.cy}, {"depth_scale", kDepthScaleMm},
                 {"fx", k.fx},      {"fy", k.fy}, {"height", k.height},
                 {"width", k.width}};
    if (auto s = writeTextAtomic(dir_ / "camera.json", camera.dump(2) + "\n"); !s) return s;
  }
  ++nextImage_;
  return writeSceneJson();
}

Status BopSceneWriter::writeSceneJson() const {
  if (auto s = writeTextAtomic(scene_ / "scene_camera.json", bopJson(camera_)); !s) return s;
  if (auto s = writeTextAtomic(scene_ / "scene_gt.json", bopJson(gt_)); !s) return s;
  return writeTextAtomic(scene_ / "scene_gt_info.json", bopJson(gtInfo_));
}

}  // namespace pdk::io
