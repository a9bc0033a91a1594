#pragma once
// PPFLocalization: point pair features (Drost et al. 2010) with pose clustering, point-to-plane
// ICP and a verification that rejects poses the scene does not support or that the sensor saw
// through. The part model is trained from the cell's CAD mesh (or a cloud of the part).

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "engine/params/schema.hpp"
#include "engine/services/localization.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/roi.hpp"
#include "plugins/localization_ppf/ppf_model.hpp"

namespace pdk::plugins::localization_ppf {

/// Validated, converted parameters (SI units).
struct PpfSettings {
  double samplingDistance = 0.05;   ///< fraction of the diameter (model and coarse scene)
  double referenceFraction = 0.2;   ///< share of coarse scene points used as references
  double angleStep = 12;            ///< deg
  int peaksPerReference = 2;
  int maxHypotheses = 200;
  double clusterDistance = 0.1;     ///< fraction of the diameter
  double clusterAngle = 30;         ///< deg
  int icpIterations = 15;
  double fineSpacing = 0.002;       ///< m
  double inlierDistance = 0.002;    ///< m
  double freeSpaceDistance = 0.005; ///< m
  double minSupport = 0.35;
  double maxViolation = 0.03;
  double maxBinPenetration = 0.003; ///< m
  int maxResults = 100;
  int passes = 2;
  double laterPassSupport = 0.5;
  bool useBinRoi = true;
  double roiMargin = 0.005;         ///< m: from the walls
  bool measureFloor = true;         ///< floor cut from the measured floor (else floorMargin)
  double floorMargin = 0.005;       ///< m above the nominal floor: fixed cut, or the fallback
  double floorSigmas = 4;           ///< measured cut: noise sigmas above the measured floor
  double minFloorMargin = 0.001;    ///< m: measured cut at least this above the measured floor
  bool sensorAtOrigin = true;       ///< viewpoint "sensor"; false: "none" (views merged)
  double instanceRatio = 0.8;       ///< reported: visible support at least this x the best's
  int threads = 2;
};

class PpfLocalization : public Localization {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token stop) override;

  /// Poses in the camera frame with their verification, for tools that want the details.
  struct Detection {
    Pose cameraFromModel = Pose::Identity();
    double score = 0;       ///< verified support: share of the camera-facing model surface seen
    double violation = 0;   ///< share of the supported+violating points the sensor saw through
    int votes = 0;          ///< votes of the pose cluster
    double occluded = 0;    ///< share of the camera-facing model surface something covers
    double unknown = 0;     ///< share with no measurement or one between the tolerances
    double visible = 0;     ///< supported share of the facing surface nothing covers
  };
  /// What each stage of detect() kept, for tuning and diagnostics.
  struct Stats {
    std::size_t roiPoints = 0, finePoints = 0, coarsePoints = 0;
    /// The floor cut (m above the nominal floor) and, with floor_cut measured, the floor.
    double floorCut = 0, floorOffset = 0, floorSigma = 0;
    bool floorMeasured = false;
    /// Hypotheses voted, passing the screen, distinct among those, passing the full refinement,
    /// and accepted.
    std::size_t hypotheses = 0, passedQuick = 0, passedDistinct = 0, passedFull = 0, accepted = 0;
    /// Distinct screened hypotheses not refined: near a pose accepted before them.
    std::size_t skipped = 0;
    /// Poorly supported poses whose upside-down twin was tried.
    std::size_t twinsTried = 0;
    /// Hypotheses fully refined (distinct, not skipped), and accepted poses dropped below the
    /// instance bar (instance_ratio x the best visible support, `instanceBar`).
    std::size_t refined = 0, belowInstanceBar = 0;
    double instanceBar = 0;
    /// Whether verification had a depth view (free-space test) and a sensor at the origin.
    bool depthView = false, sensorAtOrigin = true;
    /// Rejected hypotheses by reason: "screen", "support", "violation", "bin", "claimed",
    /// "instance".
    std::map<std::string, std::size_t> rejections;
    /// The best-supported hypothesis that was not reported, and why.
    struct Rejected {
      bool any = false;
      std::string reason;  ///< a key of `rejections`
      std::string why;     ///< in words, with the numbers
      double support = 0, visibleSupport = 0, violation = 0;
      Pose cameraFromModel = Pose::Identity();
    } bestRejected;
    double prepareSeconds = 0, votingSeconds = 0, screenSeconds = 0, refineSeconds = 0,
           polishSeconds = 0, acceptSeconds = 0;
    /// Every hypothesis after refinement: pose, support, violation, and the stage it reached
    /// (0 dropped by the screen or a repeat of a better one, 1 dropped by the full refinement,
    /// 2 passed both).
    struct Trace {
      Pose cameraFromModel;
      double support = 0, violation = 0;
      int votes = 0, stage = 0;
      Pose voted = Pose::Identity();      ///< the hypothesis as voting gave it
      Pose coarseFit = Pose::Identity();  ///< after ICP on the coarse cloud
      Pose fineFit = Pose::Identity();    ///< after ICP (and sliding) on the fine cloud
      double screenSupport = 0;           ///< support after the coarse ICP
    };
    std::vector<Trace> traces;
    bool collectTraces = true;  ///< false: `traces` stays empty
  };
  /// The detections behind localize(), best first; `stats` (optional) receives the stages.
  Result<std::vector<Detection>> detect(const Frame& frame, std::stop_token stop,
                                        Stats* stats = nullptr) const;
  const localization_common::ModelCloud& model() const { return coarseModel_; }

 private:
  PpfSettings s_;
  localization_common::ModelCloud coarseModel_;  // voting and ICP
  localization_common::ModelCloud fineModel_;    // fine ICP and verification
  /// Height above the nominal floor below which this frame's points are cut; fills `st`.
  double floorCut(const Frame& frame, Stats& st) const;

  std::shared_ptr<const PpfModel> ppf_;
  cell::Bin bin_;
  bool hasBin_ = false;
  std::function<void(LogLevel, const std::string&)> log_;
};

/// Converts validated parameters (defaults filled in) to settings.
PpfSettings ppfSettingsFromJson(const nlohmann::json& params);

}  // namespace pdk::plugins::localization_ppf
