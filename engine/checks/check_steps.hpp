#pragma once
// The groups of checkCell (cell_check.hpp), one file each; internal to engine/checks.

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/checks/cell_check.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/params/schema.hpp"

namespace pdk::checks {

/// Every file the cell names is inside `dataDir` and readable, the robot's URDF meshes
/// resolved the way a run resolves them but from the archive alone. Returns the part's mesh
/// (metres, part frame) when it could be read, for the checks that follow.
std::optional<geometry::TriangleSoup> checkFiles(const cell::Cell& cell,
                                                 const std::filesystem::path& dataDir,
                                                 std::vector<params::Issue>& out);

/// The part's size against its unit, the bin and the camera; grasp points on its surface,
/// pointing into it, and a vacuum cup that seals there. `partMesh` in metres, part frame.
void checkPart(const cell::Cell& cell, const geometry::TriangleSoup& partMesh,
               const CellCheckOptions& options, std::vector<params::Issue>& out);

/// Home and drop within the joint limits and free of collisions, and the bin's floor reachable
/// with the tool pointing down.
void checkReach(const cell::Cell& cell, const std::filesystem::path& dataDir,
                const geometry::TriangleSoup& partMesh, const CellCheckOptions& options,
                std::vector<params::Issue>& out);

}  // namespace pdk::checks
