#pragma once
// Copying model files (CAD meshes, URDF with its meshes) from disk into the staging folder.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/error.hpp"

namespace pdk::wizard {

/// Copies `source` into `dataDir`/`folder`/ and returns its path relative to dataDir. A file of
/// the same name and other content gets a numbered name; the same content is reused.
Result<std::string> importMeshFile(const std::filesystem::path& source,
                                   const std::filesystem::path& dataDir, const std::string& folder);

/// Copies a URDF into `dataDir`/`folder`/<urdf name>/ with every mesh its links name (the
/// <mesh> of each <visual> and <collision>, as the URDF spec has it; <gazebo> and other extension
/// blocks are left as they are). Relative mesh names keep their layout, package://NAME/rest goes
/// to meshes/NAME/rest, file:// and absolute names to meshes/ (numbered when names clash), and
/// the URDF is rewritten to those names. NotFound names a mesh that cannot be found.
Result<std::string> importUrdfFile(const std::filesystem::path& source,
                                   const std::filesystem::path& dataDir, const std::string& folder);

/// Mesh files the links of a URDF in the staging folder name, relative to dataDir (files that exist only).
std::vector<std::string> urdfMeshFiles(const std::filesystem::path& dataDir,
                                       const std::string& urdf);

/// Extensions of CAD files the wizard offers (assimp reads many more).
inline constexpr const char* kCadFilter = "CAD (*.stl *.STL *.obj *.OBJ *.dae *.DAE *.ply *.PLY)";

}  // namespace pdk::wizard
