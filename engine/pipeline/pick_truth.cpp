#include "engine/pipeline/pick_truth.hpp"

#include <limits>

#include "engine/core/text.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/geometry/part_geometry.hpp"
#include "engine/geometry/pose_error.hpp"

namespace pdk::pipeline {

namespace {
/// MSSD is a maximum over vertices: a few hundred spread ones give it to well under a millimetre.
constexpr std::size_t kMaxVertices = 400;
}  // namespace

Result<PickTruth> PickTruth::fromCell(const cell::Cell& cell, const std::filesystem::path& dataDir,
                                      double factor) {
  if (cell.part.mesh.empty())
    return fail(ErrorCode::NotFound, "the cell has no part mesh (part.mesh) to judge picks with");
  auto mesh = geometry::loadTriangleMesh(dataDir / cell.part.mesh, cell.part.meshScale, "cell.part.mesh");
  if (!mesh) return std::unexpected(mesh.error());
  PickTruth truth;
  const std::size_t stride = mesh->vertices.size() / kMaxVertices + 1;
  for (std::size_t i = 0; i < mesh->vertices.size(); i += stride) truth.vertices_.push_back(mesh->vertices[i]);
  // 1-degree steps for a body of revolution, as BOP discretises continuous symmetries.
  truth.symmetries_ = geometry::symmetryTransforms(cell.part.symmetry, 360);
  truth.diameter_ = geometry::diameter(truth.vertices_);
  truth.threshold_ = factor * truth.diameter_;
  return truth;
}

std::optional<PickTruth::Verdict> PickTruth::judge(const Frame& frame, const Pose& localized,
                                                   std::optional<std::int64_t> gripped) const {
  if (!frame.groundTruth) return std::nullopt;
  Verdict v;
  v.error = std::numeric_limits<double>::infinity();
  for (const auto& part : frame.groundTruth->objects) {
    if (gripped && part.id != *gripped) continue;
    const double e = geometry::mssd(localized, part.pose, vertices_, symmetries_);
    if (e < v.error) {
      v.error = e;
      v.truePart = part.id;
    }
  }
  const double mm = v.error * 1e3, limitMm = threshold_ * 1e3;
  if (gripped && v.truePart < 0) {
    v.wrong = true;
    v.truePart = *gripped;
    v.why = formatText("the tool holds part %lld, which the frame did not show in the bin",
                       static_cast<long long>(*gripped));
  } else if (gripped) {
    v.wrong = v.error > threshold_;
    v.why = formatText("gripped part %lld, %.1f mm (MSSD) from the localized pose (limit %.1f mm)",
                       static_cast<long long>(v.truePart), mm, limitMm);
  } else {
    v.wrong = !(v.error <= threshold_);
    v.why = v.truePart < 0
                ? std::string("the frame shows no part in the bin")
                : formatText("the nearest part, %lld, is %.1f mm (MSSD) from the localized pose "
                             "(limit %.1f mm)",
                             static_cast<long long>(v.truePart), mm, limitMm);
    if (v.wrong) v.why = "a grip on no part: " + v.why;
  }
  return v;
}

}  // namespace pdk::pipeline
