#pragma once
// In a simulated cell the frame carries the parts' true poses: each pick is judged against them,
// so a run cannot count a grip on the wrong part (or on nothing) as a success.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/core/frame.hpp"

namespace pdk::pipeline {

/// Judges picks by MSSD (engine/geometry/pose_error.hpp) between the localized pose and the true
/// one, with the threshold of `pdk eval`: `factor` x the part's diameter.
class PickTruth {
 public:
  /// Loads the cell's part mesh from `dataDir`; the error names the file when it cannot.
  static Result<PickTruth> fromCell(const cell::Cell& cell, const std::filesystem::path& dataDir,
                                    double factor = 0.2);

  struct Verdict {
    bool wrong = false;          ///< gripped a part far from the localized pose, or no part
    std::int64_t truePart = -1;  ///< the gripped part, or the nearest true part
    double error = 0;            ///< m: MSSD between the localized pose and that part
    std::string why;             ///< one sentence for the log and the report
  };
  /// nullopt when the frame has no ground truth (a real camera). `gripped`: the part the tool
  /// holds after the grip, nullopt when it got none.
  std::optional<Verdict> judge(const Frame& frame, const Pose& localized,
                               std::optional<std::int64_t> gripped) const;
  double threshold() const { return threshold_; }
  double partDiameter() const { return diameter_; }

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Pose> symmetries_;
  double threshold_ = 0;
  double diameter_ = 0;
};

}  // namespace pdk::pipeline
