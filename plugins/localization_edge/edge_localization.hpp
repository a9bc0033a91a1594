#pragma once
// EdgeMatchingLocalization, the paper's use case 1 for thin plates: Canny edges and contours of
// the grey image give oriented boxes; boxes of the part's footprint are back-projected through
// the organized cloud and fitted with a plane (PCA) for the 6-DOF pose; plates that are easier
// to pull out (fewer points above them) score higher.

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/localization.hpp"
#include "plugins/localization_edge/edge_settings.hpp"
#include "plugins/localization_edge/plate_footprint.hpp"

namespace pdk::plugins::localization_edge {

/// The Localization service.
class EdgeMatchingLocalization : public Localization {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override;

 private:
  EdgeSettings settings_;
  cell::Bin bin_;
  PlateFootprint footprint_;
  bool configured_ = false;
};

}  // namespace pdk::plugins::localization_edge
