#include "plugins/localization_edge/edge_localization.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "engine/core/text.hpp"
#include "plugins/localization_edge/edge_candidates.hpp"
#include "plugins/localization_edge/plate_fit.hpp"
#include "plugins/localization_edge/pull_difficulty.hpp"

namespace pdk::plugins::localization_edge {

namespace {

/// InvalidInput unless the frame has a grey image and an organized cloud of the camera's size.
Status checkFrame(const Frame& frame) {
  const auto& k = frame.intrinsics;
  if (frame.cloud.empty() || !frame.cloud.isConsistent())
    return fail(ErrorCode::InvalidInput,
                "the frame's point cloud is empty or inconsistent; check the capture service");
  if (!frame.cloud.isOrganized())
    return fail(ErrorCode::InvalidInput,
                "EdgeMatchingLocalization needs an organized point cloud (one point per pixel) "
                "to back-project image boxes; use a 2.5D camera or another localizer");
  if (frame.gray.empty() || frame.gray.format != PixelFormat::Gray8)
    return fail(ErrorCode::InvalidInput,
                "EdgeMatchingLocalization needs the frame's 8-bit grey image (Frame.gray); enable "
                "the grey image in the capture service");
  if (!k.isValid() || frame.gray.width != k.width || frame.gray.height != k.height ||
      frame.cloud.width != k.width || frame.cloud.height != k.height)
    return fail(ErrorCode::InvalidInput,
                formatText("grey image %zux%zu, cloud %zux%zu and intrinsics %zux%zu must agree",
                           frame.gray.width, frame.gray.height, frame.cloud.width,
                           frame.cloud.height, k.width, k.height));
  return {};
}

bool insideBin(const cell::Bin& bin, const Eigen::Vector3d& world, double margin) {
  const Eigen::Vector3d b = bin.pose.inverse() * world;
  return std::abs(b.x()) <= bin.innerSize.x() / 2 - margin &&
         std::abs(b.y()) <= bin.innerSize.y() / 2 - margin && b.z() >= -0.005 &&
         b.z() <= bin.innerSize.z() + 0.1;
}

}  // namespace

params::Schema EdgeMatchingLocalization::schema() { return edgeSchema(); }

Status EdgeMatchingLocalization::configure(const nlohmann::json& params,
                                           const ServiceContext& context) {
  try {
    settings_ = edgeSettingsFrom(params);
    if (settings_.cannyHigh <= settings_.cannyLow)
      return fail(ErrorCode::InvalidParameter,
                  "localization.canny_high must be above canny_low (hysteresis thresholds)");
    if (!context.cell || context.cell->part.mesh.empty())
      return fail(ErrorCode::InvalidInput,
                  "EdgeMatchingLocalization needs a cell with a part mesh (cell.part.mesh)");
    bin_ = context.cell->bin;
    auto footprint =
        plateFootprint(context.resolve(context.cell->part.mesh), context.cell->part.meshScale);
    if (!footprint) return std::unexpected(footprint.error());
    footprint_ = *footprint;
    configured_ = true;
    return {};
  } catch (const std::exception& e) {
    return fail(ErrorCode::Internal, std::string("EdgeMatchingLocalization.configure: ") + e.what());
  }
}

Result<std::vector<ObjectPose>> EdgeMatchingLocalization::localize(const Frame& frame,
                                                                   std::stop_token stop) {
  if (!configured_)
    return fail(ErrorCode::NotConnected, "EdgeMatchingLocalization.localize before configure()");
  if (auto ok = checkFrame(frame); !ok) return std::unexpected(ok.error());
  try {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
    const EdgeSettings& s = settings_;
    // The smallest the plate's width can appear: at the farthest measured depth.
    float farthest = 0;
    for (const auto& p : frame.cloud.points)
      if (p.allFinite()) farthest = std::max(farthest, p.z());
    if (farthest <= 0) return std::vector<ObjectPose>{};
    const float minSide =
        float(0.5 * frame.intrinsics.fx * (footprint_.width - s.sizeTolerance) / farthest);

    struct Found {
      PlateFit fit;
      double quality, score;
    };
    std::vector<Found> found;
    for (const auto& candidate : edgeCandidates(frame.gray, s, std::max(3.0f, minSide))) {
      if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
      const auto fit = fitPlate(candidate, frame, footprint_, s.planeTolerance);
      if (!fit) continue;
      const double dl = std::abs(fit->length - footprint_.length);
      const double dw = std::abs(fit->width - footprint_.width);
      if (dl > s.sizeTolerance || dw > s.sizeTolerance) continue;
      if (fit->planeFraction < s.minPlaneFraction || fit->planeRms > s.planeTolerance) continue;
      bool inRoi = insideBin(bin_, fit->topCentre, s.roiMargin);
      const Eigen::Vector3d w = fit->normal.cross(fit->lengthAxis);
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          inRoi = inRoi && insideBin(bin_,
                                     fit->topCentre + sx * fit->lengthAxis * (fit->length / 2) +
                                         sy * w * (fit->width / 2),
                                     s.roiMargin);
      if (!inRoi) continue;
      const double quality =
          fit->planeFraction * std::max(0.0, 1.0 - (dl + dw) / (2 * s.sizeTolerance));
      // The same outline is found twice (both sides of the edge band): keep the better one.
      bool duplicate = false;
      for (auto& other : found)
        if ((other.fit.topCentre - fit->topCentre).norm() < footprint_.width / 2) {
          duplicate = true;
          if (quality > other.quality) other.fit = *fit, other.quality = quality;
        }
      if (!duplicate) found.push_back({*fit, quality, 0});
    }
    for (auto& f : found) {
      if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
      const double clearance = std::max(3 * s.planeTolerance, 0.003);
      const double difficulty = pullDifficulty(f.fit, frame, s.pullMargin, clearance, s.pullHeight);
      f.score = f.quality / (1 + s.difficultyWeight * difficulty);
    }
    std::sort(found.begin(), found.end(),
              [](const Found& a, const Found& b) { return a.score > b.score; });
    std::vector<ObjectPose> poses;
    for (const auto& f : found) {
      if (poses.size() >= std::size_t(s.maxPoses)) break;
      ObjectPose o;
      o.id = static_cast<std::int64_t>(poses.size());
      o.pose = f.fit.worldFromModel;
      o.score = std::clamp(f.score, 0.0, 1.0);
      poses.push_back(o);
    }
    return poses;
  } catch (const std::exception& e) {
    return fail(ErrorCode::Internal, std::string("EdgeMatchingLocalization.localize: ") + e.what());
  }
}

}  // namespace pdk::plugins::localization_edge
