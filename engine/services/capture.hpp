#pragma once
// Perception services: 2D and 3D cameras.

#include "engine/core/frame.hpp"
#include "engine/services/service.hpp"

namespace pdk {

/// A 2D camera: returns a frame with `gray` filled (cloud empty).
class Capture2D : public virtual Service {
 public:
  static constexpr ServiceType kType = ServiceType::Capture2D;
  ~Capture2D() override;  // defined in the engine, so its type information is too
  /// Triggers and returns one image; Timeout when the camera does not deliver in time.
  virtual Result<Frame> capture2D(std::stop_token stop) = 0;
};

/// A 3D sensor: returns a frame with the cloud (camera frame) and, if it has them, images.
class Capture3D : public virtual Service {
 public:
  static constexpr ServiceType kType = ServiceType::Capture3D;
  ~Capture3D() override;  // defined in the engine, so its type information is too
  /// Triggers and returns one frame; Timeout when the sensor does not deliver in time.
  virtual Result<Frame> capture3D(std::stop_token stop) = 0;
};

}  // namespace pdk
