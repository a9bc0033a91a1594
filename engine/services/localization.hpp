#pragma once
// Cognition, part one: find 6-DOF poses of parts in a frame.

#include <vector>

#include "engine/core/frame.hpp"
#include "engine/core/object_pose.hpp"
#include "engine/services/service.hpp"

namespace pdk {

/// Finds the cell's part in a frame. The part model comes from the cell at configure().
class Localization : public virtual Service {
 public:
  static constexpr ServiceType kType = ServiceType::Localization;
  ~Localization() override;  // defined in the engine, so its type information is too
  /// Poses in the world frame, best first; an empty list means no part was found.
  /// InvalidInput for an empty or inconsistent cloud; Aborted when `stop` is requested.
  virtual Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) = 0;
};

}  // namespace pdk
