#pragma once
// Models shipped with PickingDK (resources/): robots, tools and parts the wizard offers.

#include <filesystem>
#include <vector>

namespace pdk::wizard {

/// Folders holding bundled models (robot/, tool/, part/ inside): $PDK_MODELS_DIR, the installed
/// share/pickingdk/models next to the executable's prefix, then the source tree's demo models.
std::vector<std::filesystem::path> bundledModelDirs();

/// Bundled files of one kind ("robot" gives URDFs, "tool" and "part" CAD files), sorted by name.
std::vector<std::filesystem::path> bundledModels(const std::string& kind);

}  // namespace pdk::wizard
