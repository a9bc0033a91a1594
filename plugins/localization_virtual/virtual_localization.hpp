#pragma once
// VirtualLocalization: reports the ground-truth poses that a simulated capture carries, as a
// localizer would: only parts visible enough, with pose noise, missed parts and false poses.

#include <random>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/localization.hpp"

namespace pdk::plugins {

class VirtualLocalization : public Localization {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override;

 private:
  ObjectPose falseDetection(std::mt19937_64& rng, std::int64_t id) const;

  double minVisible_ = 0.5;
  double positionNoise_ = 0;  // m, standard deviation per axis
  double rotationNoise_ = 0;  // rad, standard deviation of the rotation angle
  double missRate_ = 0;
  double falseRate_ = 0;      // expected false detections per frame
  std::uint64_t seed_ = 1;
  cell::Bin bin_;
};

}  // namespace pdk::plugins
