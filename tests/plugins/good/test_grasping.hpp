#pragma once
// TestGrasping: a top-down grasp above every localized part.

#include "engine/params/schema.hpp"
#include "engine/services/grasping.hpp"

namespace pdk::test_plugins {

/// For each part not in the avoid list, a grasp `standoff` above its origin (world +Z) with the
/// TCP's +Z pointing down, best-scored parts first, at most `max_grasps`.
class TestGrasping : public Grasping {
 public:
  static params::Schema schema();

  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<std::vector<Grasp>> computeGrasps(const GraspRequest& request,
                                           std::stop_token stop) override;

 private:
  double standoff_ = 0;
  double approach_ = 0.1;
  int maxGrasps_ = 10;
};

}  // namespace pdk::test_plugins
