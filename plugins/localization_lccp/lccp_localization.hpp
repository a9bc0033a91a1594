#pragma once
// LCCPLocalization, the paper's use case 2: supervoxels and LCCP segmentation split the bin's
// content into locally convex pieces; the part model is fitted by ICP on each piece, kept when
// the fit is tight and the scene confirms the pose.

#include <functional>
#include <memory>
#include <string>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/localization.hpp"
#include "plugins/localization_lccp/lccp_settings.hpp"

namespace pdk::plugins::localization_lccp {

class ModelFitter;

/// The Localization service.
class LccpLocalization : public Localization {
 public:
  LccpLocalization();
  ~LccpLocalization() override;
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override;

 private:
  LccpSettings settings_;
  cell::Bin bin_;
  bool hasBin_ = false;
  std::unique_ptr<ModelFitter> fitter_;
  std::function<void(LogLevel, const std::string&)> log_;
};

}  // namespace pdk::plugins::localization_lccp
