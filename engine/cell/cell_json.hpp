#pragma once
// Reading and writing cell.json.

#include <nlohmann/json.hpp>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"

namespace pdk::cell {

/// Parses cell.json; the error names the dotted path of the first bad field.
Result<Cell> cellFromJson(const nlohmann::json& json);
/// The cell as cell.json content.
nlohmann::json toJson(const Cell& cell);
/// Every data file the cell refers to (meshes, URDF), relative to the data folder.
std::vector<std::string> referencedFiles(const Cell& cell);

}  // namespace pdk::cell
