#include "engine/services/service.hpp"

#include <array>

#include "engine/services/services.hpp"

namespace pdk {

// Out-of-line destructors anchor each interface's vtable and type information in the engine
// library, so dynamic_cast works the same in every plugin.
Service::~Service() = default;
Capture2D::~Capture2D() = default;
Capture3D::~Capture3D() = default;
Localization::~Localization() = default;
Grasping::~Grasping() = default;
PathPlanning::~PathPlanning() = default;
RobotControl::~RobotControl() = default;
GripperControl::~GripperControl() = default;

Status RobotControl::setOutput(const std::string& name, bool) {
  return fail(ErrorCode::Unsupported,
              "this robot controller has no digital outputs, so output '" + name +
                  "' cannot be switched; wire the device to a controller that has them or remove "
                  "it from the pipeline");
}
const std::array<ServiceType, 7>& allServiceTypes() {
  static const std::array<ServiceType, 7> all{
      ServiceType::Capture2D,    ServiceType::Capture3D,    ServiceType::Localization,
      ServiceType::Grasping,     ServiceType::PathPlanning, ServiceType::RobotControl,
      ServiceType::GripperControl};
  return all;
}

std::string_view toKey(ServiceType type) {
  switch (type) {
    case ServiceType::Capture2D: return "capture2d";
    case ServiceType::Capture3D: return "capture3d";
    case ServiceType::Localization: return "localization";
    case ServiceType::Grasping: return "grasping";
    case ServiceType::PathPlanning: return "path_planning";
    case ServiceType::RobotControl: return "robot_control";
    case ServiceType::GripperControl: return "gripper_control";
  }
  return "capture3d";
}

Result<ServiceType> serviceTypeFromKey(std::string_view key) {
  for (const auto type : allServiceTypes())
    if (toKey(type) == key) return type;
  return fail(ErrorCode::NotFound,
              "unknown service type '" + std::string(key) +
                  "'; expected capture2d, capture3d, localization, grasping, path_planning, "
                  "robot_control or gripper_control");
}

}  // namespace pdk
