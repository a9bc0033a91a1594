#pragma once
// All seven service interfaces.

#include "engine/services/capture.hpp"
#include "engine/services/grasping.hpp"
#include "engine/services/gripper_control.hpp"
#include "engine/services/localization.hpp"
#include "engine/services/path_planning.hpp"
#include "engine/services/robot_control.hpp"
