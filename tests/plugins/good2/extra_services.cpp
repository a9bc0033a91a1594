// The "test_services_extra" plugin: a second library with its own names, to prove that several
// plugin libraries coexist. tests also compile this file into a test with PDK_STATIC_PLUGIN.

#include <cmath>
#include <limits>

#include "engine/core/json_io.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/plugin_api.hpp"
#include "engine/services/capture.hpp"
#include "engine/services/localization.hpp"

namespace {

using namespace pdk;

/// The valid point nearest to the camera (smallest depth), as one part.
class ExtraNearestPoint : public Localization {
 public:
  static params::Schema schema() {
    return {params::real("max_depth")
                .withUnit("m")
                .range(0.01, 20)
                .defaults(5.0)
                .withDoc("Points deeper than this are ignored.")};
  }

  Status configure(const nlohmann::json& params, const ServiceContext&) override {
    json_io::Reader in(params, "ExtraNearestPoint");
    maxDepth_ = in.optional("max_depth").positive(5.0);
    if (auto status = in.status(); !status)
      return fail(ErrorCode::InvalidParameter, status.error().message);
    return {};
  }

  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "ExtraNearestPoint: cancelled");
    if (frame.cloud.empty())
      return fail(ErrorCode::InvalidInput, "ExtraNearestPoint: the frame's cloud is empty");
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d nearest = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
      const auto& p = frame.cloud.points[i];
      if (!frame.cloud.isValid(i) || p.z() <= 0 || p.z() > maxDepth_ || p.z() >= best) continue;
      best = p.z();
      nearest = p.cast<double>();
    }
    if (!std::isfinite(best)) return std::vector<ObjectPose>{};
    ObjectPose found;
    found.id = 0;
    found.score = 1.0;
    found.pose = Pose::Identity();
    found.pose.translation() = frame.worldFromCamera * nearest;
    return std::vector<ObjectPose>{found};
  }

 private:
  double maxDepth_ = 5.0;
};

/// A 2D camera that returns a horizontal grey ramp of the configured size.
class ExtraRampCamera : public Capture2D {
 public:
  static params::Schema schema() {
    return {params::integer("width").range(1, 4096).defaults(64),
            params::integer("height").range(1, 4096).defaults(48)};
  }

  Status configure(const nlohmann::json& params, const ServiceContext&) override {
    json_io::Reader in(params, "ExtraRampCamera");
    width_ = in.optional("width").integer(64);
    height_ = in.optional("height").integer(48);
    if (auto status = in.status(); !status)
      return fail(ErrorCode::InvalidParameter, status.error().message);
    if (width_ < 1 || height_ < 1)
      return fail(ErrorCode::InvalidParameter, "ExtraRampCamera: width and height must be >= 1");
    return {};
  }

  Result<Frame> capture2D(std::stop_token stop) override {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "ExtraRampCamera: cancelled");
    Frame frame;
    frame.sequence = ++sequence_;
    frame.source = "ExtraRampCamera";
    frame.gray = Image::zeros(static_cast<std::size_t>(width_), static_cast<std::size_t>(height_),
                              PixelFormat::Gray8);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        frame.gray.set<std::uint8_t>(x, y,
                                     static_cast<std::uint8_t>(255 * x / std::max(1, width_ - 1)));
    return frame;
  }

 private:
  int width_ = 64;
  int height_ = 48;
  std::uint64_t sequence_ = 0;
};

}  // namespace

PDK_REGISTER_PLUGIN(test_services_extra, "2.3.4", registrar) {
  registrar.add<pdk::Localization, ExtraNearestPoint>("ExtraNearestPoint",
                                                      "Nearest valid point as one part");
  registrar.add<pdk::Capture2D, ExtraRampCamera>("ExtraRampCamera", "Grey ramp image");
}
