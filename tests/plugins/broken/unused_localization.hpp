#pragma once
// A Localization that the broken plugins register; the engine must never get to create it.

#include "engine/params/schema.hpp"
#include "engine/services/localization.hpp"

namespace pdk::test_plugins {

/// Finds nothing; exists only so broken plugins have something to register.
class UnusedLocalization : public Localization {
 public:
  static params::Schema schema() { return {params::real("threshold").defaults(0.5)}; }
  Status configure(const nlohmann::json&, const ServiceContext&) override { return {}; }
  Result<std::vector<ObjectPose>> localize(const Frame&, std::stop_token) override {
    return std::vector<ObjectPose>{};
  }
};

}  // namespace pdk::test_plugins
