// Files: what the cell names must be inside the archive, readable, and for the URDF, every mesh
// it names must resolve inside the archive too (a run on another machine has nothing else).

#include <string>

#include "engine/checks/check_steps.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace pdk::checks {
namespace fs = std::filesystem;
namespace {

bool isInside(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const fs::path f = fs::weakly_canonical(file, ec), d = fs::weakly_canonical(dir, ec);
  auto [end, _] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
  return end == d.end();
}

/// The mesh `file` of role `field`, loaded; named in `out` when it is missing or unreadable.
std::optional<geometry::TriangleSoup> checkMesh(const fs::path& dataDir, const std::string& file,
                                                double scale, const std::string& field,
                                                std::vector<params::Issue>& out) {
  if (file.empty()) return std::nullopt;
  const fs::path path = dataDir / file;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    out.push_back({field, "'" + file + "' is not in the archive; add the file (the wizard copies "
                          "it when you choose it) or correct the path"});
    return std::nullopt;
  }
  auto mesh = geometry::loadTriangleMesh(path, scale, field);
  if (!mesh) {
    out.push_back({field, mesh.error().message + "; export the model again as STL, OBJ, PLY or DAE"});
    return std::nullopt;
  }
  return std::move(*mesh);
}

void checkUrdfMeshes(const cell::Cell& cell, const fs::path& dataDir,
                     std::vector<params::Issue>& out) {
  const fs::path urdf = dataDir / cell.robot.urdf;
  robot::UrdfOptions options;
  for (const auto& dir : cell.robot.packagePaths) {
    const fs::path path(dir);
    options.packages.searchDirs.push_back(path.is_absolute() ? path : dataDir / path);
  }
  options.packages.searchDirs.push_back(dataDir);
  options.packages.searchDirs.push_back(dataDir / "models");
  options.requireMeshes = false;  // every missing mesh reported below, not only the first
  auto description = robot::readUrdf(urdf, options);
  if (!description) {
    out.push_back({"cell.robot.urdf", description.error().message});
    return;
  }
  int missing = 0, outside = 0, unreadable = 0;
  std::string firstMissing, firstOutside, firstUnreadable;
  for (const auto& link : description->links)
    for (const auto* list : {&link.visuals, &link.collisions})
      for (const auto& g : *list) {
        if (g.type != robot::GeometryType::Mesh) continue;
        const std::string what =
            "'" + g.meshUri + "' (link " + link.name +
            (list == &link.visuals ? ", visual" : ", collision") + ")";
        if (g.meshFile.empty()) {
          if (missing++ == 0) firstMissing = what;
        } else if (!isInside(g.meshFile, dataDir)) {
          if (outside++ == 0) firstOutside = what + " found at " + g.meshFile.string();
        } else if (!g.mesh) {
          if (unreadable++ == 0) firstUnreadable = what;
        }
      }
  auto count = [](int n) { return std::to_string(n) + (n == 1 ? " mesh" : " meshes"); };
  const std::string packed =
      "put the robot's package folders inside the archive (models/<package>/...) or import the "
      "URDF with the wizard, which copies every mesh it names";
  if (missing > 0)
    out.push_back({"cell.robot.urdf", count(missing) + " of the URDF cannot be found in the "
                                      "archive, first " + firstMissing + "; " + packed});
  if (outside > 0)
    out.push_back({"cell.robot.urdf", count(outside) + " of the URDF resolve outside the archive, "
                                      "first " + firstOutside + ", which another machine does "
                                      "not have; " + packed});
  if (unreadable > 0)
    out.push_back({"cell.robot.urdf", count(unreadable) + " of the URDF cannot be read, first " +
                                      firstUnreadable + "; export it again as STL or DAE"});
}

}  // namespace

std::optional<geometry::TriangleSoup> checkFiles(const cell::Cell& cell, const fs::path& dataDir,
                                                 std::vector<params::Issue>& out) {
  for (std::size_t i = 0; i < cell.environment.size(); ++i)
    checkMesh(dataDir, cell.environment[i].mesh, cell.environment[i].scale,
              "cell.environment[" + std::to_string(i) + "].mesh", out);
  if (cell.part.mesh.empty())
    out.push_back({"cell.part.mesh", "the cell has no part model; choose the part's CAD file"});
  auto partMesh = checkMesh(dataDir, cell.part.mesh, cell.part.meshScale, "cell.part.mesh", out);
  checkMesh(dataDir, cell.tool.mesh, cell.tool.meshScale, "cell.tool.mesh", out);
  if (cell.robot.urdf.empty()) return partMesh;
  std::error_code ec;
  if (!fs::is_regular_file(dataDir / cell.robot.urdf, ec)) {
    out.push_back({"cell.robot.urdf", "'" + cell.robot.urdf + "' is not in the archive; add the "
                                      "robot's URDF with its meshes (the wizard's robot page "
                                      "imports both)"});
    return partMesh;
  }
  checkUrdfMeshes(cell, dataDir, out);
  return partMesh;
}

}  // namespace pdk::checks
