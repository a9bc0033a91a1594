#pragma once
// Physical plausibility of a pose hypothesis: a part lies inside its bin, so a pose whose surface
// reaches through the bin's floor or walls cannot be right, however well it matches the scene.

#include "engine/cell/cell.hpp"
#include "engine/core/pose.hpp"
#include "plugins/localization_common/model_cloud.hpp"

namespace pdk::plugins::localization_common {

/// How deep (m) the model's points at `worldFromModel` reach out of the bin's inner volume
/// through the floor or a wall (0 when every point is inside; the rim is open, so nothing is
/// measured above it).
double binPenetration(const ModelCloud& model, const Pose& worldFromModel, const cell::Bin& bin);

}  // namespace pdk::plugins::localization_common
