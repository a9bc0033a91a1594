#pragma once
// TestLocalization: reports the centroid of a frame's cloud as the one part it finds.

#include <string>

#include "engine/params/schema.hpp"
#include "engine/services/localization.hpp"

namespace pdk::test_plugins {

/// One ObjectPose at the world-frame centroid of the cloud's valid points. Its orientation is
/// the camera's ("camera") or the world's ("world"); fewer than `min_points` valid points means
/// no part was found.
class TestLocalization : public Localization {
 public:
  static params::Schema schema();

  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override;

 private:
  int minPoints_ = 3;
  double score_ = 1.0;
  bool cameraOrientation_ = true;
};

}  // namespace pdk::test_plugins
