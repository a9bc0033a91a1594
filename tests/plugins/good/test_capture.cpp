#include "tests/plugins/good/test_capture.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/core/json_io.hpp"

namespace pdk::test_plugins {

params::Schema TestCapture::schema() {
  using namespace params;
  return {
      boolean("organized").defaults(true).withDoc("Keep the grid layout (width x height)."),
      integer("width").range(1, 2000).defaults(20).withDoc("Points per row."),
      integer("height").range(1, 2000).defaults(10).withDoc("Rows."),
      real("spacing").withUnit("mm").range(0.1, 100).stepBy(0.1).defaults(5.0).withDoc(
          "Distance between neighbouring points."),
      text("label").defaults("test").withDoc("Written into the frame's source."),
      choice("pattern", {"plane", "ramp"})
          .defaults("plane")
          .withDoc("plane: constant depth; ramp: depth grows by one spacing per column."),
      path("calibration_file").withDoc("Optional file that must exist when given."),
      vec3("offset")
          .withUnit("m")
          .range(-5, 5)
          .defaults(Json::array({0.0, 0.0, 0.8}))
          .withDoc("Centre of the grid in the camera frame."),
      pose("camera_pose")
          .withDoc("World pose of the camera.")
          .defaults({{"position", {0.0, 0.0, 0.0}}, {"rpy", {0.0, 0.0, 0.0}}}),
      list("holes", integer("index").atLeast(0))
          .items(0, 1000)
          .withDoc("Point indices reported as missing (NaN)."),
      group("timing", {real("acquisition_time").withUnit("s").range(0, 10).defaults(0.01)})
          .isAdvanced(),
  };
}

Status TestCapture::configure(const nlohmann::json& params, const ServiceContext& context) {
  json_io::Reader in(params, "TestCapture");
  organized_ = in.optional("organized").boolean(true);
  width_ = in.optional("width").integer(20);
  height_ = in.optional("height").integer(10);
  spacing_ = in.optional("spacing").positive(5.0) * 1e-3;
  label_ = in.optional("label").string("test");
  const std::string pattern = in.optional("pattern").string("plane");
  const std::string calibration = in.optional("calibration_file").string("");
  offset_ = in.optional("offset").vec3(Eigen::Vector3d(0, 0, 0.8));
  worldFromCamera_ = in.optional("camera_pose").pose();
  holes_.clear();
  for (auto& hole : in.optional("holes").elements()) holes_.push_back(hole.integer());
  acquisitionSeconds_ = in.optional("timing").optional("acquisition_time").number(0.01);
  if (auto status = in.status(); !status)
    return fail(ErrorCode::InvalidParameter, status.error().message);

  if (width_ < 1 || height_ < 1)
    return fail(ErrorCode::InvalidParameter, "TestCapture: width and height must be at least 1");
  if (pattern != "plane" && pattern != "ramp")
    return fail(ErrorCode::InvalidParameter,
                "TestCapture.pattern: '" + pattern + "' is not one of: plane, ramp");
  ramp_ = pattern == "ramp";
  const auto count = static_cast<std::int64_t>(width_) * height_;
  for (const auto hole : holes_)
    if (hole < 0 || hole >= count)
      return fail(ErrorCode::InvalidParameter, "TestCapture.holes: index " + std::to_string(hole) +
                                                   " is outside the " + std::to_string(count) +
                                                   " points of the grid");
  if (!calibration.empty() && !std::filesystem::exists(context.resolve(calibration)))
    return fail(ErrorCode::NotFound, "TestCapture.calibration_file: '" +
                                         context.resolve(calibration).string() +
                                         "' does not exist; fix the path or leave it empty");
  configured_ = true;
  return {};
}

Status TestCapture::connect(std::stop_token stop) {
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "TestCapture: connect cancelled");
  if (!configured_)
    return fail(ErrorCode::NotConnected, "TestCapture: configure() must come before connect()");
  connected_ = true;
  return {};
}

Result<Frame> TestCapture::capture3D(std::stop_token stop) {
  if (!connected_)
    return fail(ErrorCode::NotConnected, "TestCapture: capture3D() before connect()");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "TestCapture: capture cancelled");

  Frame frame;
  frame.sequence = ++sequence_;
  clock_ += acquisitionSeconds_;
  frame.timestamp = clock_;
  frame.acquisitionSeconds = acquisitionSeconds_;
  frame.worldFromCamera = worldFromCamera_;
  frame.source = "TestCapture:" + label_;

  auto& cloud = frame.cloud;
  const auto count = static_cast<std::size_t>(width_) * height_;
  cloud.points.reserve(count);
  const double halfW = 0.5 * (width_ - 1);
  const double halfH = 0.5 * (height_ - 1);
  for (int row = 0; row < height_; ++row) {
    for (int col = 0; col < width_; ++col) {
      const double x = offset_.x() + (col - halfW) * spacing_;
      const double y = offset_.y() + (row - halfH) * spacing_;
      const double z = offset_.z() + (ramp_ ? (col - halfW) * spacing_ : 0.0);
      cloud.points.emplace_back(static_cast<float>(x), static_cast<float>(y),
                                static_cast<float>(z));
    }
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const auto hole : holes_) cloud.points[static_cast<std::size_t>(hole)].setConstant(nan);
  cloud.width = organized_ ? static_cast<std::size_t>(width_) : count;
  cloud.height = organized_ ? static_cast<std::size_t>(height_) : 1;

  if (organized_ && offset_.z() > 0) {
    // A pinhole whose pixels land on the grid at the plane's depth.
    frame.intrinsics.width = cloud.width;
    frame.intrinsics.height = cloud.height;
    frame.intrinsics.fx = frame.intrinsics.fy = offset_.z() / spacing_;
    frame.intrinsics.cx = halfW - offset_.x() / spacing_;
    frame.intrinsics.cy = halfH - offset_.y() / spacing_;
  }
  return frame;
}

}  // namespace pdk::test_plugins
