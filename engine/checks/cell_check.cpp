#include "engine/checks/cell_check.hpp"

#include <algorithm>

#include "engine/checks/check_steps.hpp"

namespace pdk::checks {

std::vector<params::Issue> checkCell(const cell::Cell& cell, const std::filesystem::path& dataDir,
                                     const CellCheckOptions& options) {
  std::vector<params::Issue> issues;
  const auto partMesh = checkFiles(cell, dataDir, issues);
  if (!partMesh) return issues;  // checkFiles named why
  checkPart(cell, *partMesh, options, issues);
  // A robot whose files are missing was named above; its reach cannot be checked.
  const bool robotFilesOk = std::none_of(issues.begin(), issues.end(), [](const params::Issue& i) {
    return i.path.starts_with("cell.robot");
  });
  if (options.checkReach && !cell.robot.urdf.empty() && robotFilesOk)
    checkReach(cell, dataDir, *partMesh, options, issues);
  return issues;
}

}  // namespace pdk::checks
