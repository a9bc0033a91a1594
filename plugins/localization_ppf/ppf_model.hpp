#pragma once
// The trained point-pair-feature model of Drost et al. (2010): every pair of oriented model
// points, keyed by its quantised feature F = (|d|, angle(n1, d), angle(n2, d), angle(n1, n2)),
// with the reference point and the rotation angle alpha about the reference normal.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "plugins/localization_common/model_cloud.hpp"

namespace pdk::plugins::localization_ppf {

/// Quantisation of features and rotation angles.
struct PpfQuantisation {
  float distanceStep = 0.007f;  ///< m
  float angleStep = 0.2094f;    ///< rad (12 degrees) for the three feature angles
  int alphaBins = 30;           ///< bins of the rotation about the reference normal
  float maxDistance = 0.15f;    ///< m: pairs farther apart than this (the diameter) never occur
};

/// Rigid transform taking a point to the origin and its normal onto +x (the reference frame of a
/// pair), and the angle alpha of a second point about +x in that frame.
struct PairFrame {
  Eigen::Matrix3f rotation;
  Eigen::Vector3f translation;
  /// Builds the frame of (point, unit normal).
  static PairFrame of(const Eigen::Vector3f& point, const Eigen::Vector3f& normal);
  /// alpha of `other` in this frame, radians in (-pi, pi].
  float alpha(const Eigen::Vector3f& other) const;
};

/// A model pair in the hash table.
struct PpfEntry {
  std::uint32_t reference;  ///< model point index
  float alpha;              ///< rad
};

/// The hash table over every model point pair (dense over the quantised feature space).
class PpfModel {
 public:
  /// Trains on `model` (every ordered pair of distinct points).
  static PpfModel train(const localization_common::ModelCloud& model, const PpfQuantisation& q);

  /// Feature key of a pair, or -1 when it falls outside the table (too far apart).
  std::int64_t key(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1, const Eigen::Vector3f& p2,
                   const Eigen::Vector3f& n2) const;
  /// The model pairs with a given key.
  std::pair<const PpfEntry*, const PpfEntry*> entries(std::int64_t key) const {
    return {entries_.data() + offsets_[static_cast<std::size_t>(key)],
            entries_.data() + offsets_[static_cast<std::size_t>(key) + 1]};
  }
  const PpfQuantisation& quantisation() const { return q_; }
  std::size_t pairCount() const { return entries_.size(); }
  const std::vector<PairFrame>& frames() const { return frames_; }
  std::size_t pointCount() const { return frames_.size(); }

 private:
  static constexpr std::size_t kCosineCells = 8192;
  int angleBin(float cosine) const;

  PpfQuantisation q_;
  int distanceBins_ = 0, angleBins_ = 0;
  std::vector<std::uint8_t> angleBinOfCosine_;
  std::vector<std::uint32_t> offsets_;  // CSR: key -> [offsets_[key], offsets_[key + 1])
  std::vector<PpfEntry> entries_;
  std::vector<PairFrame> frames_;       // per model point
};

}  // namespace pdk::plugins::localization_ppf
