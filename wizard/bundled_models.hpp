#pragma once
// Models shipped with PickingDK (resources/): robots, tools and parts the wizard offers.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pdk::wizard {

/// Folders holding bundled models (robot/, tool/, part/ inside): $PDK_MODELS_DIR, the installed
/// share/pickingdk/models next to the executable's prefix, then the source tree's demo models.
std::vector<std::filesystem::path> bundledModelDirs();

/// Bundled files of one kind ("robot" gives URDFs, "tool" and "part" CAD files), sorted by name.
std::vector<std::filesystem::path> bundledModels(const std::string& kind);

/// A bundled end-effector: its cell.json "tool" section and the mesh file on disk.
struct BundledTool {
  std::string id;              ///< file stem of its descriptor, e.g. "magnet_gripper"
  nlohmann::json tool;         ///< the "tool" section; "mesh" is the file name as written
  std::filesystem::path mesh;  ///< the mesh found on disk (absolute)
};

/// Folders holding bundled tool descriptors (<id>.json with the mesh beside it): $PDK_TOOLS_DIR,
/// share/pickingdk/tools next to the executable's prefix, then the source tree's resources/tools.
std::vector<std::filesystem::path> bundledToolDirs();

/// The bundled tools, sorted by id, from the first folder that has any. A descriptor's mesh is
/// looked up beside it, then in the bundled models' tool/ folders (the demo cell's vacuum rod);
/// descriptors that do not parse or whose mesh is missing are left out.
std::vector<BundledTool> bundledTools();

}  // namespace pdk::wizard
