#include "plugins/localization_lccp/lccp_localization.hpp"

#include <algorithm>
#include <exception>
#include <optional>

#include "engine/core/text.hpp"

#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/point_grid.hpp"
#include "plugins/localization_common/roi.hpp"
#include "plugins/localization_common/scene_cloud.hpp"
#include "plugins/localization_common/verification.hpp"
#include "plugins/localization_lccp/lccp_segmenter.hpp"
#include "plugins/localization_lccp/model_fitter.hpp"

namespace pdk::plugins::localization_lccp {

namespace lc = localization_common;

namespace {
/// At most about this many scene points near a fitted part refine its pose.
constexpr std::size_t kWidePoints = 3000;
}  // namespace

LccpLocalization::LccpLocalization() = default;
LccpLocalization::~LccpLocalization() = default;

params::Schema LccpLocalization::schema() { return lccpSchema(); }

Status LccpLocalization::configure(const nlohmann::json& params, const ServiceContext& context) {
  try {
    settings_ = lccpSettingsFrom(params);
    if (settings_.seedResolution < 2 * settings_.voxelResolution)
      return fail(ErrorCode::InvalidParameter,
                  "localization.seed_resolution must be at least twice voxel_resolution (a "
                  "supervoxel needs several voxels); raise seed_resolution or lower "
                  "voxel_resolution");
    if (!context.cell || context.cell->part.mesh.empty())
      return fail(ErrorCode::InvalidInput,
                  "LCCPLocalization needs a cell with a part model (cell.part.mesh) to fit");
    const cell::Cell& cell = *context.cell;
    bin_ = cell.bin;
    log_ = context.log;
    hasBin_ = cell.bin.innerSize.minCoeff() > 0;
    auto surface = lc::loadModelSurface(context.resolve(cell.part.mesh), cell.part.meshScale);
    if (!surface) return std::unexpected(surface.error());
    auto model = lc::sampleModel(*surface, settings_.sampling, cell.part.symmetry, context.seed);
    if (!model) return std::unexpected(model.error());
    fitter_ = std::make_unique<ModelFitter>(std::move(*model));
    return {};
  } catch (const std::exception& e) {
    return fail(ErrorCode::Internal, std::string("LCCPLocalization.configure: ") + e.what());
  }
}

Result<std::vector<ObjectPose>> LccpLocalization::localize(const Frame& frame,
                                                           std::stop_token stop) {
  if (!fitter_)
    return fail(ErrorCode::NotConnected, "LCCPLocalization.localize before configure()");
  try {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
    const LccpSettings& s = settings_;
    const auto debug = [this](const std::string& line) {
      if (log_) log_(LogLevel::Debug, "LCCPLocalization: " + line);
    };
    lc::SceneOptions options;
    options.fineSpacing = s.sampling;
    options.coarseSpacing = 4 * s.sampling;
    options.normalRadius = 2.5 * s.sampling;
    if (hasBin_)
      options.roi = lc::binRoi(bin_, frame.worldFromCamera, s.roiMargin, s.roiMargin, 0.2);
    auto prepared = lc::prepareScene(frame, options, stop);
    if (!prepared) return std::unexpected(prepared.error());
    const lc::OrientedPoints& scene = prepared->fine;  // camera frame
    std::vector<ObjectPose> poses;
    if (scene.size() < std::size_t(s.minSegmentPoints)) return poses;

    const auto segments = segmentScene(scene, s);
    debug(formatText("%zu scene points in the bin, %zu segments", scene.size(), segments.size()));
    const lc::ModelCloud& model = fitter_->model();
    const double inlier = 2 * s.fitnessThreshold;
    const auto view = lc::DepthView::fromFrame(frame);
    const lc::PointGrid grid(scene.points, static_cast<float>(4 * s.sampling));
    lc::ClaimMask claims = view ? lc::ClaimMask(frame.intrinsics) : lc::ClaimMask();
    lc::VerifyOptions verify;
    verify.inlierDistance = s.verifyTolerance;
    verify.freeSpaceDistance = 2 * s.verifyTolerance;

    std::vector<char> claimed(scene.size(), 0);
    std::vector<Pose> found;  // camera from model
    std::vector<std::uint32_t> nearIndices;
    std::vector<Eigen::Vector3f> near, nearNormals;
    for (const auto& segment : segments) {
      if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
      if (segment.size() < std::size_t(s.minSegmentPoints)) break;  // largest first
      // Segments mostly explained by an accepted pose are not fitted again.
      std::size_t taken = 0;
      for (auto i : segment) taken += claimed[i];
      if (taken > segment.size() / 2) continue;
      std::vector<Eigen::Vector3f> pts, nrm;
      for (auto i : segment) {
        pts.push_back(scene.points[i]);
        nrm.push_back(scene.normals[i]);
      }
      // Every candidate fit is refined and checked against the scene; the best verified wins.
      std::optional<Fit> best;
      double bestScore = -1;
      for (Fit fit : fitter_->fitSegment(pts, nrm, s.icpIterations, inlier)) {
        debug(formatText("segment of %zu points: fit RMS %.2f mm, inliers %.0f %%", pts.size(),
                         fit.rms * 1e3, fit.inlierFraction * 100));
        if (fit.rms > s.fitnessThreshold || fit.inlierFraction < s.minInlierFraction) continue;
        // Refined on every scene point near the fitted model (the part's other segments too),
        // kept when the segment itself still fits.
        const Eigen::Vector3f centre = (fit.worldFromModel * fitter_->centroid()).cast<float>();
        grid.radius(centre, static_cast<float>(0.6 * model.diameter), nearIndices);
        std::sort(nearIndices.begin(), nearIndices.end());  // scene order: a repeatable sum
        // An even subset is enough to pull the pose onto the part's other faces: ICP's cost
        // grows with the points, its accuracy hardly beyond a few thousand.
        const std::size_t stride = (nearIndices.size() + kWidePoints - 1) / kWidePoints;
        near.clear();
        nearNormals.clear();
        for (std::size_t k = 0; k < nearIndices.size(); k += std::max<std::size_t>(1, stride)) {
          near.push_back(scene.points[nearIndices[k]]);
          nearNormals.push_back(scene.normals[nearIndices[k]]);
        }
        const Fit wide = fitter_->refine(near, nearNormals, fit.worldFromModel, s.icpIterations,
                                         inlier, inlier);
        const Fit check = fitter_->score(pts, wide.worldFromModel, inlier);
        if (check.rms <= s.fitnessThreshold && check.inlierFraction >= s.minInlierFraction)
          fit = Fit{wide.worldFromModel, check.rms, check.inlierFraction};
        // A part found before (another of its segments) is not reported twice.
        bool duplicate = false;
        for (const auto& other : found)
          duplicate = duplicate || (other.translation() - fit.worldFromModel.translation()).norm() <
                                       0.25 * model.diameter;
        if (duplicate) continue;
        const lc::Verification v =
            lc::verifyPose(model, fit.worldFromModel, view, scene, grid, verify, &claims, false);
        debug(formatText("  refined RMS %.2f mm: support %.0f %%, free-space violations %.0f %%",
                         fit.rms * 1e3, v.support() * 100, v.violation() * 100));
        if (v.support() < s.minSupport || (view && v.violation() > s.maxViolation)) continue;
        const double score = v.support() * (1 - (view ? v.violation() : 0.0)) *
                             (1.0 - fit.rms / (2 * s.fitnessThreshold));
        if (score > bestScore) best = fit, bestScore = score;
      }
      if (!best) continue;
      const Pose cameraFromModel = best->worldFromModel;
      lc::verifyPose(model, cameraFromModel, view, scene, grid, verify, &claims, true);
      const auto on = fitter_->inlierMask(scene.points, cameraFromModel, inlier);
      for (std::size_t i = 0; i < on.size(); ++i) claimed[i] |= on[i];

      found.push_back(cameraFromModel);
      ObjectPose pose;
      pose.pose = frame.worldFromCamera * cameraFromModel;
      pose.score = std::clamp(bestScore, 0.0, 1.0);
      poses.push_back(pose);
    }
    std::sort(poses.begin(), poses.end(),
              [](const ObjectPose& a, const ObjectPose& b) { return a.score > b.score; });
    if (poses.size() > std::size_t(s.maxPoses)) poses.resize(std::size_t(s.maxPoses));
    for (std::size_t i = 0; i < poses.size(); ++i) poses[i].id = static_cast<std::int64_t>(i);
    return poses;
  } catch (const std::exception& e) {
    return fail(ErrorCode::Internal, std::string("LCCPLocalization.localize: ") + e.what());
  }
}

}  // namespace pdk::plugins::localization_lccp
