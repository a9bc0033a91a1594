#include "tests/plugins/good/test_localization.hpp"

#include "engine/core/json_io.hpp"

namespace pdk::test_plugins {

params::Schema TestLocalization::schema() {
  using namespace params;
  return {
      integer("min_points")
          .range(1, 1000000)
          .defaults(3)
          .withDoc("Fewer valid points than this: no part found."),
      real("score").range(0, 1).stepBy(0.01).defaults(1.0).withDoc("Score of the reported pose."),
      choice("orientation", {"camera", "world"})
          .defaults("camera")
          .withDoc("Which frame's axes the reported pose takes."),
  };
}

Status TestLocalization::configure(const nlohmann::json& params, const ServiceContext&) {
  json_io::Reader in(params, "TestLocalization");
  minPoints_ = in.optional("min_points").integer(3);
  score_ = in.optional("score").number(1.0);
  const std::string orientation = in.optional("orientation").string("camera");
  if (auto status = in.status(); !status)
    return fail(ErrorCode::InvalidParameter, status.error().message);
  if (minPoints_ < 1)
    return fail(ErrorCode::InvalidParameter, "TestLocalization.min_points: must be at least 1");
  if (orientation != "camera" && orientation != "world")
    return fail(ErrorCode::InvalidParameter,
                "TestLocalization.orientation: '" + orientation + "' is not one of: camera, world");
  cameraOrientation_ = orientation == "camera";
  return {};
}

Result<std::vector<ObjectPose>> TestLocalization::localize(const Frame& frame,
                                                           std::stop_token stop) {
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "TestLocalization: cancelled");
  if (frame.cloud.empty())
    return fail(ErrorCode::InvalidInput, "TestLocalization: the frame's cloud is empty");
  if (!frame.cloud.isConsistent())
    return fail(ErrorCode::InvalidInput,
                "TestLocalization: the frame's cloud sizes disagree (width x height != points)");

  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int valid = 0;
  for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
    if (!frame.cloud.isValid(i)) continue;
    sum += frame.cloud.points[i].cast<double>();
    ++valid;
  }
  if (valid < minPoints_) return std::vector<ObjectPose>{};

  ObjectPose found;
  found.id = 0;
  found.score = score_;
  found.pose = Pose::Identity();
  if (cameraOrientation_) found.pose.linear() = frame.worldFromCamera.linear();
  found.pose.translation() = frame.worldFromCamera * (sum / valid);
  return std::vector<ObjectPose>{found};
}

}  // namespace pdk::test_plugins
