#include "plugins/localization_ppf/ppf_localization.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/cell/cell.hpp"
#include "engine/core/guarded.hpp"
#include "engine/perception/floor_estimate.hpp"
#include "engine/services/explanation.hpp"
#include "plugins/localization_common/icp.hpp"
#include "plugins/localization_common/point_grid.hpp"
#include "plugins/localization_common/scene_cloud.hpp"
#include "plugins/localization_common/verification.hpp"
#include "plugins/localization_ppf/ppf_explanation.hpp"
#include "plugins/localization_ppf/ppf_refinement.hpp"
#include "plugins/localization_ppf/ppf_voting.hpp"

namespace pdk::plugins::localization_ppf {

namespace lc = localization_common;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::size_t kMaxModelPoints = 5000;
// Screened hypotheses this close (fraction of the diameter, and angle) are one.
constexpr double kRepeatDistance = 0.05;
constexpr double kRepeatAngle = 10 * kDeg;
// A screened hypothesis this close to an accepted pose is not refined (it would refine onto it).
constexpr double kSkipDistance = 0.2;
constexpr double kSkipAngle = 30 * kDeg;
// Poses with less support than this get their upside-down twin tried; it replaces them when its
// support is higher by the margin.
constexpr double kTwinBelowSupport = 0.6;
constexpr double kTwinMargin = 0.05;

/// Indices of the `items` (Screened or Refined) that `keep` accepts, best support first, without
/// those `same` as a better one: greedy non-maximum suppression over poses.
template <class Item, class Keep, class Same>
std::vector<std::size_t> bestDistinct(const std::vector<Item>& items, Keep keep, Same same) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (keep(i)) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return items[a].check.support() > items[b].check.support();
  });
  std::vector<std::size_t> kept;
  for (const auto i : order)
    if (std::none_of(kept.begin(), kept.end(),
                     [&](std::size_t k) { return same(items[k].pose, items[i].pose); }))
      kept.push_back(i);
  return kept;
}
}  // namespace

params::Schema PpfLocalization::schema() {
  using namespace params;
  return {
      real("sampling_distance").withLabel("Sampling distance").withUnit("% of diameter")
          .range(1, 20).defaults(5.0).inGroup("Sampling")
          .withDoc("Model and scene are subsampled on a voxel grid of this edge (Drost's tau_d); "
                   "it is also the distance step of the feature hash table."),
      real("sampling_factor").withLabel("Scene sampling factor").withUnit("%").range(1, 100)
          .defaults(20.0).inGroup("Sampling")
          .withDoc("Share of the subsampled scene points used as reference points for voting: "
                   "more finds more occluded parts and costs proportionally more time."),
      real("angle_step").withLabel("Feature angle step").withUnit("deg").range(3, 30)
          .defaults(12.0).inGroup("Voting")
          .withDoc("Quantisation of the three feature angles and of the rotation about the "
                   "reference normal."),
      integer("peaks_per_reference").withLabel("Peaks per reference").range(1, 5).defaults(2)
          .inGroup("Voting").isAdvanced()
          .withDoc("Best accumulator cells turned into pose candidates for each reference point."),
      integer("max_hypotheses").withLabel("Hypotheses refined").range(1, 2000).defaults(200)
          .inGroup("Voting")
          .withDoc("Strongest pose clusters that are refined by ICP and verified."),
      real("cluster_distance").withLabel("Cluster distance").withUnit("% of diameter")
          .range(1, 50).defaults(10.0).inGroup("Voting").isAdvanced()
          .withDoc("Pose candidates closer than this (and cluster_angle) vote together."),
      real("cluster_angle").withLabel("Cluster angle").withUnit("deg").range(1, 90)
          .defaults(30.0).inGroup("Voting").isAdvanced()
          .withDoc("Rotation difference (over the part's symmetries) within one cluster."),
      integer("passes").withLabel("Voting passes").range(1, 4).defaults(2).inGroup("Voting")
          .withDoc("Passes of voting, refinement and verification; each pass after the first "
                   "votes only on the scene points that the poses accepted so far do not explain, "
                   "so parts outvoted in a full pile get their turn."),
      real("later_pass_support").withLabel("Minimum support after the first pass").range(0.01, 1)
          .defaults(0.5).inGroup("Verification").isAdvanced()
          .withDoc("min_support for poses found by the passes after the first (the larger of "
                   "the two applies): they are voted from what is left of the scene."),
      integer("icp_iterations").withLabel("ICP iterations").range(0, 100).defaults(15)
          .inGroup("Refinement")
          .withDoc("Point-to-plane ICP iterations per hypothesis: two thirds on the coarse cloud "
                   "for every hypothesis, the rest on the fine cloud for those that pass the "
                   "screen."),
      real("fine_spacing").withLabel("Fine scene spacing").withUnit("mm").range(0.5, 10)
          .defaults(2.0).inGroup("Refinement")
          .withDoc("Voxel edge of the scene cloud that ICP fits to."),
      real("inlier_distance").withLabel("Inlier distance").withUnit("mm").range(0.1, 20)
          .defaults(2.0).inGroup("Verification")
          .withDoc("A measurement this close to a model point (along the view ray) supports it."),
      real("free_space_distance").withLabel("Free-space distance").withUnit("mm")
          .range(0.5, 50).defaults(5.0).inGroup("Verification")
          .withDoc("A measurement this far behind a model point means the sensor saw through "
                   "the hypothesised part: a free-space violation."),
      real("min_support").withLabel("Minimum support").range(0.01, 1).defaults(0.35)
          .inGroup("Verification")
          .withDoc("Share of the camera-facing model surface the scene must confirm; the pose's "
                   "score."),
      real("max_violation").withLabel("Maximum free-space violation").range(0, 1)
          .defaults(0.03).inGroup("Verification")
          .withDoc("Largest share of violating points among supported and violating ones."),
      real("max_bin_penetration").withLabel("Maximum bin penetration").withUnit("mm")
          .range(0, 50).defaults(3.0).inGroup("Verification")
          .withDoc("A pose whose model surface reaches farther than this through the bin's floor "
                   "or walls cannot be physical and is rejected (cells without a bin: no check)."),
      real("instance_ratio").withLabel("Instance bar").range(0, 1).defaults(0.8)
          .inGroup("Verification")
          .withDoc("A pose is reported only when its visible support (of its camera-facing "
                   "surface that nothing covers and the sensor measured, the share the scene "
                   "confirms) is at least this times the best pose's: poses whose surface lies "
                   "off the measured one are dropped, the partly covered parts of a pile keep "
                   "theirs. 0: no bar."),
      integer("max_results").withLabel("Maximum poses").range(1, 1000).defaults(100)
          .inGroup("Output").withDoc("Most poses returned, best first."),
      boolean("use_bin_roi").withLabel("Crop to the bin").defaults(true).inGroup("Region")
          .withDoc("Keep only points inside the bin's inner volume (cells without a bin: all)."),
      real("roi_margin").withLabel("Wall margin").withUnit("mm").range(0, 100).defaults(5.0)
          .inGroup("Region")
          .withDoc("Points this close to the bin's walls are cut. The floor has its own cut "
                   "(floor_cut); before it, this margin applied to the floor too."),
      choice("floor_cut", {"measured", "fixed"}).withLabel("Floor cut").defaults("measured")
          .inGroup("Region")
          .withDoc("measured: every frame measures the floor in a thin band around the bin's "
                   "nominal floor (median height, MAD-based noise sigma) and cuts only points "
                   "within floor_sigmas sigmas (at least min_floor_margin) of it, so a part "
                   "lying flat keeps its lowest faces; where too little floor is visible (a full "
                   "bin) floor_margin applies. fixed: points within floor_margin of the nominal "
                   "floor are cut."),
      real("floor_margin").withLabel("Floor margin").withUnit("mm").range(0, 100).defaults(5.0)
          .inGroup("Region")
          .withDoc("Cut above the nominal floor: always with floor_cut fixed, with measured "
                   "only when the floor could not be measured."),
      real("floor_sigmas").withLabel("Floor noise factor").range(1, 20).defaults(4.0)
          .inGroup("Region").isAdvanced()
          .withDoc("floor_cut measured: points up to this many noise sigmas above the measured "
                   "floor are floor."),
      real("min_floor_margin").withLabel("Minimum floor margin").withUnit("mm").range(0, 20)
          .defaults(1.0).inGroup("Region").isAdvanced()
          .withDoc("floor_cut measured: the cut is never closer to the measured floor than this."),
      choice("viewpoint", {"sensor", "none"}).withLabel("Viewpoint").defaults("sensor")
          .inGroup("Verification")
          .withDoc("sensor: the cloud was measured by one sensor at the camera frame's origin "
                   "looking along +z (every capture; `pdk localize` re-expresses a file's cloud in "
                   "its sensor's frame first): normals face it, verification counts the surface "
                   "facing it and tests free space. none: a cloud merged from several views: "
                   "stored normals are kept, every model point counts, no free-space test."),
      integer("threads").withLabel("Threads").range(1, 64).defaults(2).isAdvanced()
          .withDoc("Threads for voting and refinement."),
  };
}

PpfSettings ppfSettingsFromJson(const nlohmann::json& p) {
  PpfSettings s;
  s.samplingDistance = p.at("sampling_distance").get<double>() / 100.0;
  s.referenceFraction = p.at("sampling_factor").get<double>() / 100.0;
  s.angleStep = p.at("angle_step").get<double>();
  s.peaksPerReference = p.at("peaks_per_reference").get<int>();
  s.maxHypotheses = p.at("max_hypotheses").get<int>();
  s.clusterDistance = p.at("cluster_distance").get<double>() / 100.0;
  s.clusterAngle = p.at("cluster_angle").get<double>();
  s.icpIterations = p.at("icp_iterations").get<int>();
  s.fineSpacing = p.at("fine_spacing").get<double>() * 1e-3;
  s.inlierDistance = p.at("inlier_distance").get<double>() * 1e-3;
  s.freeSpaceDistance = p.at("free_space_distance").get<double>() * 1e-3;
  s.minSupport = p.at("min_support").get<double>();
  s.maxViolation = p.at("max_violation").get<double>();
  s.maxBinPenetration = p.at("max_bin_penetration").get<double>() * 1e-3;
  s.maxResults = p.at("max_results").get<int>();
  s.passes = p.at("passes").get<int>();
  s.laterPassSupport = p.at("later_pass_support").get<double>();
  s.useBinRoi = p.at("use_bin_roi").get<bool>();
  s.roiMargin = p.at("roi_margin").get<double>() * 1e-3;
  s.measureFloor = p.at("floor_cut").get<std::string>() == "measured";
  s.floorMargin = p.at("floor_margin").get<double>() * 1e-3;
  s.floorSigmas = p.at("floor_sigmas").get<double>();
  s.minFloorMargin = p.at("min_floor_margin").get<double>() * 1e-3;
  s.sensorAtOrigin = p.at("viewpoint").get<std::string>() == "sensor";
  s.instanceRatio = p.at("instance_ratio").get<double>();
  s.threads = p.at("threads").get<int>();
  return s;
}

Status PpfLocalization::configure(const nlohmann::json& params, const ServiceContext& context) {
  auto r = guarded<bool>("PPFLocalization", "configure", [&]() -> Result<bool> {
    s_ = ppfSettingsFromJson(params);
    if (!context.cell || context.cell->part.mesh.empty())
      return fail(ErrorCode::InvalidInput,
                  "PPFLocalization needs the cell's part model (part.mesh): set it in the cell");
    const auto& part = context.cell->part;
    auto surface = lc::loadModelSurface(context.resolve(part.mesh), part.meshScale);
    if (!surface) return std::unexpected(surface.error());
    const double diameter = lc::cloudDiameter(surface->vertices);
    if (!(diameter > 0))
      return fail(ErrorCode::InvalidInput, "the part model '" + part.mesh + "' has no extent");
    auto coarse = lc::sampleModel(*surface, s_.samplingDistance * diameter, part.symmetry);
    if (!coarse) return std::unexpected(coarse.error());
    if (coarse->points.size() > kMaxModelPoints)
      return fail(ErrorCode::LimitExceeded,
                  "the part model samples to " + std::to_string(coarse->points.size()) +
                      " points at sampling_distance " + std::to_string(s_.samplingDistance * 100) +
                      "% (most " + std::to_string(kMaxModelPoints) +
                      "): raise sampling_distance");
    auto fine = lc::sampleModel(*surface, std::max(1.5 * s_.fineSpacing, 0.02 * diameter),
                                part.symmetry);
    if (!fine) return std::unexpected(fine.error());
    coarseModel_ = std::move(*coarse);
    fineModel_ = std::move(*fine);
    PpfQuantisation q;
    q.distanceStep = static_cast<float>(s_.samplingDistance * diameter);
    q.angleStep = static_cast<float>(s_.angleStep * kDeg);
    q.alphaBins = std::max(4, static_cast<int>(std::lround(360.0 / s_.angleStep)));
    q.maxDistance = static_cast<float>(diameter * 1.001);
    ppf_ = std::make_shared<const PpfModel>(PpfModel::train(coarseModel_, q));
    hasBin_ = context.cell->bin.innerSize.minCoeff() > 0;
    bin_ = context.cell->bin;
    log_ = context.log;
    if (context.log)
      context.log(LogLevel::Info,
                  "PPFLocalization: model of " + std::to_string(coarseModel_.points.size()) +
                      " points (" + std::to_string(ppf_->pairCount()) + " pairs), diameter " +
                      std::to_string(diameter * 1000) + " mm");
    return true;
  });
  if (!r) return std::unexpected(r.error());
  return {};
}

double PpfLocalization::floorCut(const Frame& frame, Stats& st) const {
  if (!s_.measureFloor) return st.floorCut = s_.floorMargin;
  const auto floor = perception::estimateFloor(frame.cloud, bin_, frame.worldFromCamera);
  st.floorMeasured = floor.measured;
  st.floorOffset = floor.offset;
  st.floorSigma = floor.sigma;
  st.floorCut = perception::floorCutHeight(floor, {s_.floorSigmas, s_.minFloorMargin, s_.floorMargin});
  if (!floor.measured && log_)
    log_(LogLevel::Info, "PPFLocalization: too little of the bin floor visible to measure it; "
                         "floor_margin " + std::to_string(s_.floorMargin * 1000) + " mm applies");
  return st.floorCut;
}

Result<std::vector<PpfLocalization::Detection>> PpfLocalization::detect(
    const Frame& frame, std::stop_token stop, Stats* stats) const {
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  auto lap = [&t0]() {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - t0).count();
    t0 = now;
    return s;
  };
  Stats local;
  Stats& st = stats ? *stats : local;
  if (!ppf_)
    return fail(ErrorCode::InvalidInput, "PPFLocalization is not configured: call configure()");
  const double diameter = coarseModel_.diameter;
  lc::SceneOptions so;
  so.fineSpacing = s_.fineSpacing;
  so.coarseSpacing = s_.samplingDistance * diameter;
  so.normalRadius = 2.5 * s_.fineSpacing;
  so.threads = s_.threads;
  so.sensorAtOrigin = s_.sensorAtOrigin;
  st.sensorAtOrigin = s_.sensorAtOrigin;
  if (s_.useBinRoi && hasBin_)
    so.roi = lc::binRoi(bin_, frame.worldFromCamera, s_.roiMargin, floorCut(frame, st), diameter);
  auto scene = lc::prepareScene(frame, so, stop);
  if (!scene) return std::unexpected(scene.error());
  std::vector<Detection> out;
  st.roiPoints = scene->pointsInRoi;
  st.finePoints = scene->fine.size();
  st.coarsePoints = scene->coarse.size();
  st.prepareSeconds = lap();
  if (scene->coarse.size() < 8) return out;

  // Voting and clustering give pose hypotheses in the camera frame.
  VotingOptions vo;
  vo.referenceFraction = s_.referenceFraction;
  vo.peaksPerReference = s_.peaksPerReference;
  vo.clusterDistance = s_.clusterDistance * diameter;
  vo.clusterAngle = s_.clusterAngle * kDeg;
  vo.maxClusters = s_.maxHypotheses;
  vo.threads = s_.threads;

  // Refinement and verification of the hypotheses.
  const lc::PointGrid fineGrid(scene->fine.points, static_cast<float>(4 * s_.fineSpacing));
  const lc::PointGrid coarseGrid(scene->coarse.points, static_cast<float>(2 * so.coarseSpacing));
  const auto view =
      s_.sensorAtOrigin ? lc::DepthView::fromFrame(frame) : std::optional<lc::DepthView>{};
  st.depthView = view.has_value();
  RefinementInputs in;
  in.coarseModel = &coarseModel_;
  in.fineModel = &fineModel_;
  in.scene = &*scene;
  in.coarseGrid = &coarseGrid;
  in.fineGrid = &fineGrid;
  in.view = &view;
  in.verify.inlierDistance = s_.inlierDistance;
  in.verify.freeSpaceDistance = s_.freeSpaceDistance;
  in.verify.sensorAtOrigin = s_.sensorAtOrigin;
  in.icp = s_.icpIterations > 0;
  in.coarseIcp.iterations =
      std::max(1, static_cast<int>(std::lround(s_.icpIterations * 2.0 / 3)));
  in.coarseIcp.maxDistance = so.coarseSpacing;
  in.coarseIcp.minDistance = 0.5 * so.coarseSpacing;
  in.fineIcp.iterations = std::max(1, s_.icpIterations - in.coarseIcp.iterations);
  in.fineIcp.maxDistance = 2 * s_.fineSpacing;
  in.fineIcp.minDistance = std::max(s_.inlierDistance, 0.75 * s_.fineSpacing);
  in.fineSpacing = s_.fineSpacing;
  in.minSupport = s_.minSupport;
  in.maxViolation = s_.maxViolation;
  in.maxBinPenetration = s_.maxBinPenetration;
  in.bin = hasBin_ ? &bin_ : nullptr;
  in.worldFromCamera = frame.worldFromCamera;
  const auto& vopt = in.verify;
  lc::ClaimMask claims = view ? lc::ClaimMask(view->intrinsics()) : lc::ClaimMask();
  // Runs `work(i)` for i in [0, n) on the configured threads; false when stopped.
  auto parallelFor = [&](std::size_t n, auto&& work, int chunk = 4) {
    std::atomic<bool> aborted{false};
#pragma omp parallel for num_threads(s_.threads) schedule(dynamic, chunk)
    for (std::size_t i = 0; i < n; ++i) {
      if (aborted.load(std::memory_order_relaxed)) continue;
      if (stop.stop_requested()) {
        aborted = true;
        continue;
      }
      work(i);
    }
    return !aborted && !stop.stop_requested();
  };
  // Records a rejected hypothesis; the best-supported one (the screen's only when nothing got
  // further) is the one the explanation names.
  auto reject = [&st](const std::string& reason, const lc::Verification& v, const Pose& pose,
                      const std::string& why) {
    ++st.rejections[reason];
    auto& b = st.bestRejected;
    const bool screen = reason == "screen";
    const bool better = !b.any || (b.reason == "screen" && !screen) ||
                        ((b.reason == "screen") == screen && v.support() > b.support);
    if (!better) return;
    b = {true, reason, why, v.support(), v.visibleSupport(), v.violation(), pose};
  };
  auto num = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", x);
    return std::string(text);
  };
  // One pass: vote on `voteCloud`, screen every hypothesis, fully refine the distinct survivors,
  // then accept greedily (best support first) into `out`; a scene patch confirms one part only.
  std::vector<lc::Verification> acceptChecks;  // out[i]'s check at acceptance
  auto runPass = [&](const lc::OrientedPoints& voteCloud, double minSupport) -> Status {
    auto hypotheses = voteAndCluster(*ppf_, coarseModel_, voteCloud, vo, stop);
    if (!hypotheses) return std::unexpected(hypotheses.error());
    st.hypotheses += hypotheses->size();
    st.votingSeconds += lap();
    const auto& hyps = *hypotheses;
    std::vector<Screened> screened(hyps.size());
    if (!parallelFor(hyps.size(), [&](std::size_t h) {
          screened[h] = screenHypothesis(in, hyps[h].cameraFromModel);
        }))
      return fail(ErrorCode::Aborted, "localization stopped");
    st.screenSeconds += lap();
    for (std::size_t h = 0; h < hyps.size(); ++h)
      if (!screened[h].passed)
        reject("screen", screened[h].check, screened[h].pose,
               "after the coarse fit its support is " + num(screened[h].check.support()) +
                   " (the screen needs " + num(0.6 * s_.minSupport) +
                   ", 0.6 x min_support) or the sensor saw through " +
                   num(screened[h].check.violation()) + " of it (the screen allows 0.20)");
    // Hypotheses of one part mostly meet after the coarse ICP: the best screened of them is
    // refined, the others would only repeat its work.
    const auto distinct = bestDistinct(
        screened, [&](std::size_t h) { return screened[h].passed; },
        [&](const Pose& a, const Pose& b) {
          const auto [angle, dist] = lc::symmetricPoseDistance(a, b, fineModel_.symmetries);
          return dist < kRepeatDistance * diameter && angle < kRepeatAngle;
        });
    // Refined best screen support first, a few at a time: a hypothesis whose screened pose is
    // already near a pose accepted (in this pass or before) is one more of that part's many
    // hypotheses and is skipped. Where a part shows all its faces (a sparse pile) dozens of its
    // hypotheses pass the screen.
    std::vector<Refined> refined(distinct.size());
    std::vector<bool> skipped(distinct.size(), false);
    std::vector<Pose> acceptedPoses;
    for (const auto& d : out) acceptedPoses.push_back(d.cameraFromModel);
    auto nearAccepted = [&](const Pose& p) {
      return std::any_of(acceptedPoses.begin(), acceptedPoses.end(), [&](const Pose& a) {
        const auto [angle, dist] = lc::symmetricPoseDistance(a, p, fineModel_.symmetries);
        return dist < kSkipDistance * diameter && angle < kSkipAngle;
      });
    };
    const std::size_t batchSize = 4 * static_cast<std::size_t>(std::max(1, s_.threads));
    for (std::size_t next = 0; next < distinct.size();) {
      std::vector<std::size_t> batch;
      for (; next < distinct.size() && batch.size() < batchSize; ++next) {
        if (nearAccepted(screened[distinct[next]].pose))
          skipped[next] = true;
        else
          batch.push_back(next);
      }
      if (!parallelFor(
              batch.size(),
              [&](std::size_t k) {
                refined[batch[k]] = refineHypothesis(in, screened[distinct[batch[k]]].pose);
              },
              1))
        return fail(ErrorCode::Aborted, "localization stopped");
      for (const auto i : batch) {
        const auto& r = refined[i];
        ++st.refined;
        if (r.accepted) {
          acceptedPoses.push_back(r.pose);
        } else if (r.rejection == Rejection::Violation) {
          reject("violation", r.check, r.pose,
                 "the sensor saw through it: free-space violation " + num(r.check.violation()) +
                     " is above max_violation " + num(s_.maxViolation));
        } else if (r.rejection == Rejection::BinPenetration) {
          reject("bin", r.check, r.pose,
                 "it reaches through the bin's floor or walls by more than max_bin_penetration " +
                     num(s_.maxBinPenetration * 1000) + " mm");
        } else {
          reject("support", r.check, r.pose,
                 "its support " + num(r.check.support()) + " is below min_support " +
                     num(s_.minSupport));
        }
      }
    }
    st.refineSeconds += lap();
    // Poses of one part (0.2 diameter and 30 degrees apart at most) leave the best one; only it
    // is polished and offered for acceptance.
    auto sameAs = [&](const Pose& a, const Pose& b) {
      const auto [angle, dist] = lc::symmetricPoseDistance(a, b, fineModel_.symmetries);
      return dist < 0.2 * diameter && angle < 30 * kDeg;
    };
    const auto unique = bestDistinct(
        refined,
        [&](std::size_t i) {
          return refined[i].accepted && std::none_of(out.begin(), out.end(), [&](const Detection& d) {
                   return sameAs(d.cameraFromModel, refined[i].pose);
                 });
        },
        sameAs);
    if (!parallelFor(unique.size(), [&](std::size_t k) {
          refined[unique[k]] = polishHypothesis(in, refined[unique[k]]);
        }))
      return fail(ErrorCode::Aborted, "localization stopped");
    // Poorly supported poses may be a part seen upside down (or upright): their twin is tried
    // and replaces them when the scene supports it clearly better.
    std::vector<std::size_t> doubtful;
    for (const auto i : unique)
      if (refined[i].check.support() < kTwinBelowSupport) doubtful.push_back(i);
    if (!parallelFor(
            doubtful.size(),
            [&](std::size_t k) {
              auto& r = refined[doubtful[k]];
              const auto twin = flippedTwin(in, r);
              if (twin && twin->check.support() > r.check.support() + kTwinMargin) r = *twin;
            },
            1))
      return fail(ErrorCode::Aborted, "localization stopped");
    st.twinsTried += doubtful.size();
    st.polishSeconds += lap();
    std::vector<Detection> candidates;
    for (const auto i : unique) {
      const auto& r = refined[i];
      const double facing = std::max(1, r.check.facing);
      candidates.push_back({r.pose, r.check.support(), r.check.violation(), hyps[distinct[i]].votes,
                            r.check.occluded / facing, r.check.unknown / facing});
    }
    st.passedQuick += static_cast<std::size_t>(
        std::count_if(screened.begin(), screened.end(), [](const Screened& x) { return x.passed; }));
    st.passedDistinct += distinct.size();
    st.skipped += static_cast<std::size_t>(std::count(skipped.begin(), skipped.end(), true));
    if (stats && stats->collectTraces) {
      std::vector<int> refinedIndex(hyps.size(), -1);
      for (std::size_t i = 0; i < distinct.size(); ++i)
        if (!skipped[i]) refinedIndex[distinct[i]] = static_cast<int>(i);
      for (std::size_t h = 0; h < hyps.size(); ++h) {
        Stats::Trace t;
        t.voted = hyps[h].cameraFromModel;
        t.coarseFit = t.fineFit = t.cameraFromModel = screened[h].pose;
        t.support = t.screenSupport = screened[h].check.support();
        t.violation = screened[h].check.violation();
        t.votes = hyps[h].votes;
        if (const int i = refinedIndex[h]; i >= 0) {
          const auto& r = refined[static_cast<std::size_t>(i)];
          t.fineFit = r.fineFit;
          t.cameraFromModel = r.pose;
          t.support = r.check.support();
          t.violation = r.check.violation();
          t.stage = r.accepted ? 2 : 1;
        }
        st.traces.push_back(t);
      }
    }
    st.passedFull += candidates.size();
    std::sort(candidates.begin(), candidates.end(),
              [](const Detection& a, const Detection& b) { return a.score > b.score; });
    for (const auto& c : candidates) {
      // The polish may have moved a pose onto one accepted before it.
      if (std::any_of(out.begin(), out.end(),
                      [&](const Detection& d) { return sameAs(d.cameraFromModel, c.cameraFromModel); }))
        continue;
      const auto v =
          lc::verifyPose(fineModel_, c.cameraFromModel, view, scene->fine, fineGrid, vopt,
                         view ? &claims : nullptr, false);
      if (v.support() < minSupport || v.violation() > s_.maxViolation) {
        reject("claimed", v, c.cameraFromModel,
               "once the better poses' scene points are taken, its support is " +
                   num(v.support()) + " (needs " + num(minSupport) + ") and its violation " +
                   num(v.violation()) + " (at most " + num(s_.maxViolation) + ")");
        continue;
      }
      if (view)
        lc::verifyPose(fineModel_, c.cameraFromModel, view, scene->fine, fineGrid, vopt, &claims,
                       true);
      Detection d = c;
      d.score = v.support();
      d.visible = v.visibleSupport();
      acceptChecks.push_back(v);
      out.push_back(d);
      if (static_cast<int>(out.size()) >= s_.maxResults) break;
    }
    st.acceptSeconds += lap();
    return {};
  };

  if (auto r = runPass(scene->coarse, s_.minSupport); !r) return std::unexpected(r.error());
  // Further passes vote again on what the accepted poses do not explain: the parts left get the
  // votes (and the hypothesis slots) that the found ones took. Their poses rest on leftovers
  // (edges of found parts among them), so they must show more of themselves to count.
  for (int pass = 1; pass < s_.passes && view && !out.empty() &&
                     static_cast<int>(out.size()) < s_.maxResults;
       ++pass) {
    lc::OrientedPoints rest;
    const auto& k = view->intrinsics();
    for (std::size_t i = 0; i < scene->coarse.size(); ++i) {
      const Eigen::Vector3f& p = scene->coarse.points[i];
      const int u = static_cast<int>(std::lround(k.fx * p.x() / p.z() + k.cx));
      const int w = static_cast<int>(std::lround(k.fy * p.y() / p.z() + k.cy));
      if (claims.claimed(u, w)) continue;
      rest.points.push_back(p);
      rest.normals.push_back(scene->coarse.normals[i]);
    }
    if (rest.size() < 8 || rest.size() > scene->coarse.size() * 9 / 10) break;
    const std::size_t before = out.size();
    if (auto r = runPass(rest, std::max(s_.minSupport, s_.laterPassSupport)); !r)
      return std::unexpected(r.error());
    if (out.size() == before) break;
  }
  // The instance bar: a pose counts as a part only when the scene confirms as much of what the
  // sensor could see of it as the bar, relative to the best pose, asks.
  double bestVisible = 0;
  for (const auto& d : out) bestVisible = std::max(bestVisible, d.visible);
  st.instanceBar = s_.instanceRatio * bestVisible;
  std::vector<Detection> reported;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].visible >= st.instanceBar) {
      reported.push_back(out[i]);
      continue;
    }
    ++st.belowInstanceBar;
    reject("instance", acceptChecks[i], out[i].cameraFromModel,
           "below the instance bar: the scene confirms " + num(out[i].visible) +
               " of what the sensor could see of it, under instance_ratio " +
               num(s_.instanceRatio) + " x the best pose's " + num(bestVisible));
  }
  std::sort(reported.begin(), reported.end(),
            [](const Detection& a, const Detection& b) { return a.score > b.score; });
  st.accepted = reported.size();
  return reported;
}

Result<std::vector<ObjectPose>> PpfLocalization::localize(const Frame& frame,
                                                          std::stop_token stop) {
  return guarded<std::vector<ObjectPose>>(
      "PPFLocalization", "localize", [&]() -> Result<std::vector<ObjectPose>> {
        Stats stats;
        stats.collectTraces = false;
        auto detections = detect(frame, stop, &stats);
        if (!detections) return std::unexpected(detections.error());
        if (log_) {
          const auto explanation = explainDetection(stats, s_, *detections);
          log_(LogLevel::Info, "PPFLocalization: " + explanation.at("summary").get<std::string>());
          log_(LogLevel::Debug, explanationLine("PPFLocalization", explanation));
        }
        std::vector<ObjectPose> poses;
        for (std::size_t i = 0; i < detections->size(); ++i) {
          ObjectPose o;
          o.id = static_cast<std::int64_t>(i);
          o.pose = frame.worldFromCamera * (*detections)[i].cameraFromModel;
          o.score = (*detections)[i].score;
          poses.push_back(o);
        }
        return poses;
      });
}

}  // namespace pdk::plugins::localization_ppf
