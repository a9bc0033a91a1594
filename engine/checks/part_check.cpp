// The part: a size that fits its unit, the bin and the camera, and grasp points a tool can use.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/checks/check_steps.hpp"
#include "engine/core/text.hpp"
#include "engine/geometry/part_geometry.hpp"
#include "engine/geometry/part_surface.hpp"
#include "engine/grasping/contact_geometry.hpp"

namespace pdk::checks {
namespace {

constexpr double kSmallestPart = 0.003;  ///< m: below this a mesh unit is almost surely wrong
constexpr double kFewestPixels = 10;     ///< a part narrower in the image cannot be localized

/// Edge lengths of the part's axis-aligned box (part frame), largest first.
Eigen::Vector3d sortedExtents(const geometry::TriangleSoup& mesh) {
  Eigen::Vector3d e = geometry::boundingBox(mesh.vertices).sizes();
  std::sort(e.data(), e.data() + 3, std::greater<>());
  return e;
}

/// Whether a part of these extents (largest first) lies flat inside the bin.
bool fitsBin(const Eigen::Vector3d& e, const cell::Bin& bin) {
  const double length = std::max(bin.innerSize.x(), bin.innerSize.y());
  const double width = std::min(bin.innerSize.x(), bin.innerSize.y());
  return e[0] <= length && e[1] <= width && e[2] <= bin.innerSize.z();
}

std::string mm(const Eigen::Vector3d& e) {
  return formatText("%.0f x %.0f x %.0f mm", e[0] * 1e3, e[1] * 1e3, e[2] * 1e3);
}

/// False when the size is wrong enough that the grasp checks would only repeat it.
bool checkSize(const cell::Cell& cell, const geometry::TriangleSoup& mesh,
               std::vector<params::Issue>& out) {
  const double scale = cell.part.meshScale;
  const double diameter = geometry::diameter(mesh.vertices);
  const Eigen::Vector3d extents = sortedExtents(mesh);
  const auto& bin = cell.bin;
  if (diameter < kSmallestPart) {
    const bool metres = fitsBin(extents * 1000, bin) && diameter * 1000 >= kSmallestPart;
    out.push_back({"cell.part.mesh_scale",
                   formatText("the part is %.2f mm across with mesh_scale %g (mesh units to "
                              "metres), too small to pick",
                              diameter * 1e3, scale) +
                       (metres ? formatText(": the mesh is probably in metres; set mesh_scale to "
                                            "%g (a %.0f mm part)",
                                            scale * 1000, diameter * 1e6)
                               : std::string("; check the mesh's unit"))});
    return false;
  }
  if (!fitsBin(extents, bin)) {
    const bool millimetres =
        fitsBin(extents / 1000, bin) && diameter / 1000 >= kSmallestPart;
    if (millimetres)
      out.push_back({"cell.part.mesh_scale",
                     formatText("the part is %.1f m across with mesh_scale %g (mesh units to "
                                "metres): the mesh is probably in millimetres; set mesh_scale to "
                                "%g (a %.0f mm part)",
                                diameter, scale, scale / 1000, diameter)});
    else
      out.push_back({"cell.part.mesh", "the part (" + mm(extents) +
                                           ") does not fit lying flat in the bin (" +
                                           mm(bin.innerSize) +
                                           " inside): choose a larger bin (cell.bin.inner_size) "
                                           "or check the part's mesh and mesh_scale"});
    return false;
  }
  // In the image: the part must cover enough pixels at the bin floor to be found.
  const Pose cameraFromWorld = cell.camera.worldFromCamera.inverse();
  const Eigen::Vector3d floor = cameraFromWorld * bin.pose.translation();
  const auto& k = cell.camera.intrinsics;
  if (floor.z() <= 0) {
    out.push_back({"cell.camera.pose", "the bin is behind the camera (its +Z looks away from "
                                       "the bin): turn the camera towards the bin"});
    return true;
  }
  const Eigen::Vector2d pixel = k.project(floor);
  if (pixel.x() < 0 || pixel.y() < 0 || pixel.x() > k.width || pixel.y() > k.height)
    out.push_back({"cell.camera.pose",
                   formatText("the bin's centre is outside the camera image (pixel %.0f, %.0f "
                              "of %d x %d): aim the camera at the bin",
                              pixel.x(), pixel.y(), static_cast<int>(k.width), static_cast<int>(k.height))});
  const double pixels = diameter * k.fx / floor.z();
  if (pixels < kFewestPixels)
    out.push_back({"cell.camera.intrinsics",
                   formatText("the part spans only %.1f pixels of the image at the bin "
                              "(%.2f m from the camera, fx %.0f): the localizer needs at least "
                              "%.0f; bring the camera closer or use a longer lens",
                              pixels, floor.z(), k.fx, kFewestPixels)});
  return true;
}

void checkGraspPoints(const cell::Cell& cell, const geometry::TriangleSoup& mesh,
                      const CellCheckOptions& options, std::vector<params::Issue>& out) {
  const auto surface = geometry::PartSurface::fromTriangles(mesh.vertices, mesh.triangles);
  const double diameter = geometry::diameter(mesh.vertices);
  const double tolerance = std::max(options.graspSurfaceTolerance, 0.01 * diameter);
  const auto& tool = cell.tool;
  for (std::size_t i = 0; i < cell.part.graspPoints.size(); ++i) {
    const auto& point = cell.part.graspPoints[i];
    const std::string path = "cell.part.grasp_points[" + std::to_string(i) + "]";
    const auto hit = surface.closest(point.position());
    if (hit.distance > tolerance) {
      out.push_back({path + ".pose",
                     formatText("is %.1f mm from the part's surface (nearest surface point "
                                "%.1f, %.1f, %.1f mm, part frame; %.1f mm allowed): move it onto "
                                "the surface (the wizard's grasp page places points where you "
                                "click the part)",
                                hit.distance * 1e3, hit.point.x() * 1e3, hit.point.y() * 1e3,
                                hit.point.z() * 1e3, tolerance * 1e3)});
      continue;
    }
    // The approach (TCP +Z) goes into the part: against the surface's outward normal.
    const double outward = point.approach().dot(hit.normal);
    if (outward > 0.1) {
      out.push_back({path + ".pose",
                     formatText("its approach (+Z) points out of the part, %.0f deg from the "
                                "surface's inward normal: the tool would come from inside the "
                                "part; turn the point around (add 180 deg to its rx)",
                                std::acos(std::clamp(-outward, -1.0, 1.0)) * 180 / std::numbers::pi)});
      continue;
    }
    if (tool.kind == cell::ToolKind::ParallelJaw || tool.contactRadius <= 0) continue;
    const auto support = grasping::contactSupport(mesh, point.pose.inverse(), tool.contactRadius,
                                                  options.sealTolerance);
    const bool vacuum = tool.kind == cell::ToolKind::Vacuum;
    if (vacuum && !support.rimClosed)
      out.push_back({path, formatText("a vacuum cup %.0f mm across (cell.tool.contact_radius "
                                      "%.0f mm) does not seal here: %.0f%% of its face rests on "
                                      "the surface and its rim is open; move the point onto a "
                                      "flat area at least %.0f mm across or use a smaller cup",
                                      2e3 * tool.contactRadius, 1e3 * tool.contactRadius,
                                      support.fraction * 100,
                                      2e3 * tool.contactRadius)});
    else if (!vacuum && support.fraction < 0.9)
      out.push_back({path, formatText("only %.0f%% of the %.0f mm magnet face rests on the "
                                      "surface here (90%% needed): move the point onto a flat "
                                      "area or use a smaller magnet",
                                      support.fraction * 100, 2e3 * tool.contactRadius)});
  }
}

}  // namespace

void checkPart(const cell::Cell& cell, const geometry::TriangleSoup& partMesh,
               const CellCheckOptions& options, std::vector<params::Issue>& out) {
  if (!checkSize(cell, partMesh, out)) return;
  checkGraspPoints(cell, partMesh, options, out);
}

}  // namespace pdk::checks
