#pragma once
// Evaluation of a localizer on a BOP-layout dataset, as the paper's Table 3: per frame the
// detectable parts, true and false positives, false negatives, precision, recall and time.
//
// A detection is correct when its MSSD (maximum symmetry-aware surface distance, BOP 2019) to an
// unmatched ground-truth pose is below `mssdFactor` x the model diameter. Detections are matched
// greedily in score order, each to the ground truth with the smallest error. A part is
// detectable when its visible fraction is at least `minVisibleFraction`; a correct detection of a
// part that is not detectable is neither a TP nor an FP (it is counted as "ignored").
//
//   auto dataset = io::openBopDataset(dir);   // engine/io/bop_reader.hpp
//   auto report = evaluation::evaluate(*localizer, *dataset, {}, stop);
//   std::cout << evaluation::reportTable(*report);

#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/object_pose.hpp"
#include "engine/io/bop_reader.hpp"
#include "engine/services/localization.hpp"

namespace pdk::studies::evaluation {

using io::BopDataset;
using io::BopModel;

/// Criteria of an evaluation.
struct EvalOptions {
  double mssdFactor = 0.2;          ///< correct when MSSD < mssdFactor x diameter
  double minVisibleFraction = 0.5;  ///< detectable when visib_fract >= this
  std::size_t maxFrames = 0;        ///< 0: every image
  /// Called after each frame with (frames done, frames in all).
  std::function<void(std::size_t, std::size_t)> progress;
};

/// One reported pose and what it matched.
struct DetectionResult {
  ObjectPose pose;       ///< as the localizer reported it (world frame)
  int groundTruth = -1;  ///< index of the matched ground-truth object, -1 for none
  double mssd = -1;      ///< m, to the matched (or nearest) ground truth; -1 without any
  enum class Kind { TruePositive, FalsePositive, Ignored } kind = Kind::FalsePositive;
};

/// The score of one frame.
struct FrameResult {
  std::string scene;
  int imageId = 0;
  int parts = 0;       ///< ground-truth objects in the frame
  int detectable = 0;  ///< visible enough
  int tp = 0, fp = 0, fn = 0, ignored = 0;
  double seconds = 0;  ///< wall time of localize()
  std::vector<DetectionResult> detections;
  double precision() const { return tp + fp > 0 ? double(tp) / (tp + fp) : 1.0; }
  double recall() const { return detectable > 0 ? double(tp) / detectable : 1.0; }
};

/// A whole evaluation.
struct EvalReport {
  std::string localizer;     ///< plugin name
  EvalOptions options;
  double diameter = 0;       ///< m
  std::string symmetry;      ///< "none", "discrete (n)", "continuous"
  std::vector<FrameResult> frames;
  int detectable() const;
  int tp() const;
  int fp() const;
  int fn() const;
  int ignored() const;
  double precision() const;
  double recall() const;
  double medianSeconds() const;
  double meanSeconds() const;
};

/// MSSD between an estimated and a ground-truth model-to-frame pose (m).
double mssd(const Pose& estimate, const Pose& truth, const BopModel& model);

/// Scores one frame's detections against its ground truth (pure: no localizer involved).
FrameResult scoreFrame(const std::vector<ObjectPose>& detections,
                       const std::vector<ObjectPose>& groundTruth, const BopModel& model,
                       const EvalOptions& options);

/// Runs `localizer` on every image (up to options.maxFrames) and scores it. A localizer error
/// ends the evaluation with that error, naming the image.
Result<EvalReport> evaluate(Localization& localizer, const BopDataset& dataset,
                            const EvalOptions& options, std::stop_token stop,
                            const std::string& localizerName = "");

/// The report as a fixed-width table (frames, then totals), as CSV (one row per frame and a
/// "total" row) and as JSON (options, per frame, totals).
std::string reportTable(const EvalReport& report);
std::string reportCsv(const EvalReport& report);
nlohmann::ordered_json reportJson(const EvalReport& report);

}  // namespace pdk::studies::evaluation
