#include "engine/io/frame_json.hpp"

namespace pdk::io {

namespace {

/// An integer read without a detour through double (ids and sequence numbers).
template <class T>
T integerAt(json_io::Reader reader, T fallback) {
  if (reader.isNull()) return fallback;
  if (!reader.json().is_number_integer()) {
    reader.error("must be an integer");
    return fallback;
  }
  return reader.json().get<T>();
}

Json fileOrNull(const std::string& name) { return name.empty() ? Json() : Json(name); }

}  // namespace

Pose poseFromMatrixJson(json_io::Reader reader) {
  Pose pose = Pose::Identity();
  if (reader.isNull()) return pose;
  auto rows = reader.elements();
  if (rows.size() != 4) {
    reader.error("must be a 4x4 matrix (4 rows of 4 numbers)");
    return pose;
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    auto values = rows[static_cast<std::size_t>(r)].numbers();
    if (values.size() != 4) {
      rows[static_cast<std::size_t>(r)].error("must be a row of 4 numbers");
      return pose;
    }
    for (int c = 0; c < 4; ++c) m(r, c) = values[static_cast<std::size_t>(c)];
  }
  if (m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1) {
    reader.error("the last row of a pose matrix must be [0, 0, 0, 1]");
    return pose;
  }
  pose.matrix() = m;
  return pose;
}

Json intrinsicsJson(const CameraIntrinsics& k) {
  return Json{{"width", k.width}, {"height", k.height}, {"fx", k.fx},
              {"fy", k.fy},       {"cx", k.cx},         {"cy", k.cy}};
}

CameraIntrinsics intrinsicsFromJson(json_io::Reader reader) {
  CameraIntrinsics k;
  if (reader.isNull()) return k;
  k.width = static_cast<std::size_t>(std::max(0, reader.at("width").integer()));
  k.height = static_cast<std::size_t>(std::max(0, reader.at("height").integer()));
  k.fx = reader.at("fx").number();
  k.fy = reader.at("fy").number();
  k.cx = reader.at("cx").number();
  k.cy = reader.at("cy").number();
  return k;
}

Json objectPoseJson(const ObjectPose& pose) {
  return Json{{"id", pose.id},
              {"pose", json_io::matrixJson(pose.pose)},
              {"score", pose.score},
              {"visible_fraction", pose.visibleFraction}};
}

ObjectPose objectPoseFromJson(json_io::Reader reader) {
  ObjectPose pose;
  pose.id = integerAt<std::int64_t>(reader.at("id"), -1);
  pose.pose = poseFromMatrixJson(reader.at("pose"));
  pose.score = reader.optional("score").number(0);
  pose.visibleFraction = reader.optional("visible_fraction").number(-1);
  return pose;
}

Json frameMetaJson(const Frame& frame, const FrameFiles& files) {
  Json j{{"format", kFrameFormat},
         {"sequence", frame.sequence},
         {"timestamp", frame.timestamp},
         {"acquisition_seconds", frame.acquisitionSeconds},
         {"source", frame.source},
         {"intrinsics", intrinsicsJson(frame.intrinsics)},
         {"world_from_camera", json_io::matrixJson(frame.worldFromCamera)},
         {"files",
          {{"cloud", fileOrNull(files.cloud)},
           {"gray", fileOrNull(files.gray)},
           {"depth_png", fileOrNull(files.depthPng)},
           {"depth", fileOrNull(files.depthExact)},
           {"mask", fileOrNull(files.mask)}}},
         {"depth_scale", 0.1}};
  j["cloud"] = Json{{"width", frame.cloud.width},
                    {"height", frame.cloud.height},
                    {"points", frame.cloud.size()},
                    {"valid_points", frame.cloud.empty() ? 0 : frame.cloud.validCount()},
                    {"normals", frame.cloud.hasNormals()},
                    {"intensity", frame.cloud.hasIntensity()}};
  if (frame.groundTruth) {
    Json objects = Json::array();
    for (const auto& o : frame.groundTruth->objects) objects.push_back(objectPoseJson(o));
    j["ground_truth"] = Json{{"objects", objects}};
  }
  return j;
}

Status frameMetaFromJson(const Json& json, Frame& frame, FrameFiles& files) {
  json_io::Reader r(json, "meta");
  const int format = r.at("format").integer();
  if (r.status() && format > kFrameFormat)
    return fail(ErrorCode::FormatError, "meta.json has format " + std::to_string(format) +
                                            "; this engine reads up to " +
                                            std::to_string(kFrameFormat) + ": update PickingDK");
  frame.sequence = integerAt<std::uint64_t>(r.at("sequence"), 0);
  frame.timestamp = r.optional("timestamp").number();
  frame.acquisitionSeconds = r.optional("acquisition_seconds").number();
  frame.source = r.optional("source").string();
  frame.intrinsics = intrinsicsFromJson(r.optional("intrinsics"));
  frame.worldFromCamera = poseFromMatrixJson(r.optional("world_from_camera"));
  auto f = r.optional("files");
  files.cloud = f.optional("cloud").string();
  files.gray = f.optional("gray").string();
  files.depthPng = f.optional("depth_png").string();
  files.depthExact = f.optional("depth").string();
  files.mask = f.optional("mask").string();
  for (const auto* name :
       {&files.cloud, &files.gray, &files.depthPng, &files.depthExact, &files.mask})
    if (name->find('/') != std::string::npos || name->find('\\') != std::string::npos ||
        *name == "..")
      f.error("file names must lie in the frame folder, not '" + *name + "'");
  if (r.has("ground_truth")) {
    GroundTruth gt;
    for (auto o : r.at("ground_truth").at("objects").elements())
      gt.objects.push_back(objectPoseFromJson(o));
    frame.groundTruth = std::move(gt);
  }
  return r.status();
}

}  // namespace pdk::io
