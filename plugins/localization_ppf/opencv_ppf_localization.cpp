#include "plugins/localization_ppf/opencv_ppf_localization.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/surface_matching.hpp>
#include <opencv2/surface_matching/ppf_helpers.hpp>

#include "engine/core/guarded.hpp"
#include "plugins/localization_common/roi.hpp"
#include "plugins/localization_common/scene_cloud.hpp"

namespace pdk::plugins::localization_ppf {

namespace lc = localization_common;

struct OpenCvPpfLocalization::State {
  double samplingStep = 0.05;
  double sceneSampleStep = 0.2;
  double sceneDistance = 0.05;
  double sceneSpacing = 0.005;
  double minVoteShare = 0.3;
  int maxResults = 30;
  int icpIterations = 20;
  bool useBinRoi = true;
  double roiMargin = 0.005;
  double diameter = 0;
  cell::Bin bin;
  bool hasBin = false;
  std::size_t icpRejected = 0;  // ICP results thrown away (diagnostics)
  cv::Mat model;                // N x 6, CV_32F
  std::unique_ptr<cv::ppf_match_3d::PPF3DDetector> detector;
};

OpenCvPpfLocalization::OpenCvPpfLocalization() : state_(std::make_unique<State>()) {}
OpenCvPpfLocalization::~OpenCvPpfLocalization() = default;

params::Schema OpenCvPpfLocalization::schema() {
  using namespace params;
  return {
      real("sampling_distance")
          .withLabel("Model sampling distance")
          .withUnit("% of diameter")
          .range(1, 20)
          .defaults(5.0)
          .withDoc("PPF3DDetector's relativeSamplingStep and relativeDistanceStep."),
      real("sampling_factor")
          .withLabel("Scene sampling factor")
          .withUnit("%")
          .range(1, 100)
          .defaults(20.0)
          .withDoc("relativeSceneSampleStep: share of scene points used."),
      real("scene_distance")
          .withLabel("Scene sampling distance")
          .withUnit("% of diameter")
          .range(1, 20)
          .defaults(5.0)
          .withDoc("relativeSceneDistance."),
      real("scene_spacing")
          .withLabel("Scene cloud spacing")
          .withUnit("mm")
          .range(1, 20)
          .defaults(5.0)
          .withDoc("Voxel edge of the scene cloud handed to match() and ICP. The detector's own "
                   "subsampling (scene_distance) still decides the voting points, but its cost "
                   "also grows with the cloud it is given: 2 mm (about 66 000 points on a full "
                   "bin) takes minutes per frame."),
      real("min_vote_share")
          .withLabel("Minimum vote share")
          .range(0, 1)
          .defaults(0.3)
          .withDoc("Poses with fewer votes than this share of the best pose's are dropped."),
      integer("max_results")
          .withLabel("Maximum poses")
          .range(1, 1000)
          .defaults(30)
          .withDoc("Strongest pose clusters reported."),
      integer("icp_iterations")
          .withLabel("ICP iterations")
          .range(0, 100)
          .defaults(20)
          .withDoc("cv::ppf_match_3d::ICP iterations (0: no refinement)."),
      boolean("use_bin_roi").withLabel("Crop to the bin").defaults(true),
      real("roi_margin").withLabel("ROI margin").withUnit("mm").range(0, 100).defaults(5.0),
  };
}

Status OpenCvPpfLocalization::configure(const nlohmann::json& p, const ServiceContext& context) {
  auto r = guarded<bool>("OpenCVPPF3DDetector", "configure", [&]() -> Result<bool> {
    auto& s = *state_;
    s.samplingStep = p.at("sampling_distance").get<double>() / 100.0;
    s.sceneSampleStep = p.at("sampling_factor").get<double>() / 100.0;
    s.sceneDistance = p.at("scene_distance").get<double>() / 100.0;
    s.sceneSpacing = p.at("scene_spacing").get<double>() * 1e-3;
    s.minVoteShare = p.at("min_vote_share").get<double>();
    s.maxResults = p.at("max_results").get<int>();
    s.icpIterations = p.at("icp_iterations").get<int>();
    s.useBinRoi = p.at("use_bin_roi").get<bool>();
    s.roiMargin = p.at("roi_margin").get<double>() * 1e-3;
    if (!context.cell || context.cell->part.mesh.empty())
      return fail(ErrorCode::InvalidInput,
                  "OpenCVPPF3DDetector needs the cell's part model (part.mesh)");
    const auto& part = context.cell->part;
    auto surface = lc::loadModelSurface(context.resolve(part.mesh), part.meshScale);
    if (!surface) return std::unexpected(surface.error());
    s.diameter = lc::cloudDiameter(surface->vertices);
    // Samples at half the detector's own step: trainModel pairs every point it keeps after its
    // quantised subsampling, and a dense model (1 % of the diameter) kept it training for more
    // than 10 minutes.
    auto model = lc::sampleModel(*surface, 0.5 * s.samplingStep * s.diameter, part.symmetry);
    if (!model) return std::unexpected(model.error());
    s.model = cv::Mat(static_cast<int>(model->points.size()), 6, CV_32F);
    for (int i = 0; i < s.model.rows; ++i) {
      const auto& q = model->points[static_cast<std::size_t>(i)];
      const auto& n = model->normals[static_cast<std::size_t>(i)];
      float* row = s.model.ptr<float>(i);
      row[0] = q.x(), row[1] = q.y(), row[2] = q.z(), row[3] = n.x(), row[4] = n.y(),
      row[5] = n.z();
    }
    s.detector = std::make_unique<cv::ppf_match_3d::PPF3DDetector>(s.samplingStep, s.samplingStep);
    s.detector->trainModel(s.model);
    s.bin = context.cell->bin;
    s.hasBin = s.bin.innerSize.minCoeff() > 0;
    return true;
  });
  if (!r) return std::unexpected(r.error());
  return {};
}

Result<std::vector<ObjectPose>> OpenCvPpfLocalization::localize(const Frame& frame,
                                                                std::stop_token stop) {
  return guarded<std::vector<ObjectPose>>(
      "OpenCVPPF3DDetector", "localize", [&]() -> Result<std::vector<ObjectPose>> {
        auto& s = *state_;
        if (!s.detector)
          return fail(ErrorCode::InvalidInput, "OpenCVPPF3DDetector is not configured");
        lc::SceneOptions so;
        so.fineSpacing = s.sceneSpacing;
        so.coarseSpacing = std::max(s.sceneSpacing, 0.01 * s.diameter);
        so.normalRadius = 2.5 * s.sceneSpacing;
        if (s.useBinRoi && s.hasBin)
          so.roi = lc::binRoi(s.bin, frame.worldFromCamera, s.roiMargin, s.roiMargin, s.diameter);
        auto scene = lc::prepareScene(frame, so, stop);
        if (!scene) return std::unexpected(scene.error());
        std::vector<ObjectPose> out;
        if (scene->fine.size() < 10) return out;
        const auto& pts = scene->fine;
        cv::Mat cloud(static_cast<int>(pts.size()), 6, CV_32F);
        for (int i = 0; i < cloud.rows; ++i) {
          const auto& q = pts.points[static_cast<std::size_t>(i)];
          const auto& n = pts.normals[static_cast<std::size_t>(i)];
          float* row = cloud.ptr<float>(i);
          row[0] = q.x(), row[1] = q.y(), row[2] = q.z(), row[3] = n.x(), row[4] = n.y(),
          row[5] = n.z();
        }
        if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
        std::vector<cv::ppf_match_3d::Pose3DPtr> results;
        s.detector->match(cloud, results, s.sceneSampleStep, s.sceneDistance);
        if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
        if (results.empty()) return out;
        const double best = static_cast<double>(results.front()->numVotes);
        std::vector<cv::ppf_match_3d::Pose3DPtr> kept;
        for (const auto& r : results) {
          if (static_cast<int>(kept.size()) >= s.maxResults) break;
          if (static_cast<double>(r->numVotes) >= s.minVoteShare * best) kept.push_back(r);
        }
        // PPF3DDetector's clusterPoses averages the quaternions of a cluster without
        // renormalising (nor aligning their signs), and rebuilds the pose from that average: the
        // rotation block it returns is a scaled, non-orthonormal matrix (rows of norm 0.4 on the
        // demo part): no rigid pose. Rebuild every pose from its unit quaternion.
        for (auto& r : kept) {
          const double norm = cv::norm(r->q);
          if (!(norm > 1e-9)) continue;
          cv::Vec4d q = r->q * (1.0 / norm);
          cv::Vec3d t(r->pose(0, 3), r->pose(1, 3), r->pose(2, 3));
          r->updatePoseQuat(q, t);
        }
        std::erase_if(kept, [](const auto& r) { return !(cv::norm(r->q) > 1e-9); });
        if (s.icpIterations > 0) {
          // cv::ppf_match_3d::ICP subsamples model AND scene by the same step 2^level on its
          // pyramid: with 8 levels a 280-point scene kept 2 to 8 points on the coarse levels,
          // whose 6-point solves flung the pose 1e11 m away. Keep >= 100 points on every level.
          const int smaller = std::min(s.model.rows, cloud.rows);
          int levels = 1;
          while (levels < 4 && (smaller >> levels) >= 100) ++levels;
          cv::ppf_match_3d::ICP icp(s.icpIterations, 0.005f, 2.5f, levels);
          std::vector<cv::Matx44d> before;
          for (const auto& r : kept) before.push_back(r->pose);
          icp.registerModelToScene(s.model, cloud, kept);
          // On these scenes the ICP of OpenCV 4.6 still returns translations of 1e10 m and more
          // (residual left at its 1e10 start: no level converged). A refinement that leaves the
          // part's own size is no refinement: keep the detector's pose then.
          for (std::size_t i = 0; i < kept.size(); ++i) {
            const cv::Matx44d& p = kept[i]->pose;
            const double moved = std::hypot(p(0, 3) - before[i](0, 3), p(1, 3) - before[i](1, 3),
                                            p(2, 3) - before[i](2, 3));
            if (!(moved < 0.5 * s.diameter)) {
              kept[i]->updatePose(before[i]);
              ++s.icpRejected;
            }
          }
        }
        for (std::size_t i = 0; i < kept.size(); ++i) {
          Pose cameraFromModel = Pose::Identity();
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) cameraFromModel.matrix()(r, c) = kept[i]->pose(r, c);
          ObjectPose o;
          o.id = static_cast<std::int64_t>(i);
          o.pose = frame.worldFromCamera * cameraFromModel;
          o.score = static_cast<double>(kept[i]->numVotes) / best;
          out.push_back(o);
        }
        std::stable_sort(out.begin(), out.end(), [](const ObjectPose& a, const ObjectPose& b) {
          return a.score > b.score;
        });
        return out;
      });
}

}  // namespace pdk::plugins::localization_ppf
