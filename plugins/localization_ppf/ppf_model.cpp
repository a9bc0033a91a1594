#include "plugins/localization_ppf/ppf_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace pdk::plugins::localization_ppf {

PairFrame PairFrame::of(const Eigen::Vector3f& point, const Eigen::Vector3f& normal) {
  PairFrame f;
  const Eigen::Vector3f x = Eigen::Vector3f::UnitX();
  const float c = std::clamp(normal.dot(x), -1.0f, 1.0f);
  Eigen::Vector3f axis = normal.cross(x);
  const float s = axis.norm();
  if (s < 1e-6f) {
    f.rotation = c > 0 ? Eigen::Matrix3f::Identity()
                       : Eigen::AngleAxisf(std::numbers::pi_v<float>, Eigen::Vector3f::UnitY())
                             .toRotationMatrix();
  } else {
    f.rotation = Eigen::AngleAxisf(std::atan2(s, c), axis / s).toRotationMatrix();
  }
  f.translation = -(f.rotation * point);
  return f;
}

float PairFrame::alpha(const Eigen::Vector3f& other) const {
  const Eigen::Vector3f q = rotation * other + translation;
  return std::atan2(-q.z(), q.y());
}

int PpfModel::angleBin(float cosine) const {
  const float c = std::clamp(cosine, -1.0f, 1.0f);
  const auto cell = static_cast<std::size_t>((c + 1.0f) * 0.5f * (kCosineCells - 1) + 0.5f);
  return angleBinOfCosine_[cell];
}

std::int64_t PpfModel::key(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1,
                           const Eigen::Vector3f& p2, const Eigen::Vector3f& n2) const {
  const Eigen::Vector3f d = p2 - p1;
  const float len = d.norm();
  if (len <= 0 || len >= q_.maxDistance) return -1;
  const int fd = static_cast<int>(len / q_.distanceStep);
  if (fd >= distanceBins_) return -1;
  const float inv = 1.0f / len;
  const int a1 = angleBin(n1.dot(d) * inv);
  const int a2 = angleBin(n2.dot(d) * inv);
  const int a3 = angleBin(n1.dot(n2));
  return ((static_cast<std::int64_t>(fd) * angleBins_ + a1) * angleBins_ + a2) * angleBins_ + a3;
}

PpfModel PpfModel::train(const localization_common::ModelCloud& model, const PpfQuantisation& q) {
  PpfModel m;
  m.q_ = q;
  m.distanceBins_ = static_cast<int>(std::ceil(q.maxDistance / q.distanceStep)) + 1;
  m.angleBins_ = static_cast<int>(std::ceil(std::numbers::pi_v<float> / q.angleStep));
  // Angle bins looked up by cosine: a cell spans at most 0.2 degrees where it meets a bin edge
  // away from 0 and 180 degrees, far below the bin width.
  m.angleBinOfCosine_.resize(kCosineCells);
  for (std::size_t i = 0; i < kCosineCells; ++i) {
    const double c = -1.0 + 2.0 * static_cast<double>(i) / (kCosineCells - 1);
    m.angleBinOfCosine_[i] = static_cast<std::uint8_t>(
        std::min(m.angleBins_ - 1, static_cast<int>(std::acos(c) / q.angleStep)));
  }
  const std::size_t bins = static_cast<std::size_t>(m.distanceBins_) * m.angleBins_ *
                           m.angleBins_ * m.angleBins_;
  const std::size_t n = model.points.size();
  m.frames_.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    m.frames_.push_back(PairFrame::of(model.points[i], model.normals[i]));
  // Two passes: count per key, then fill (CSR).
  std::vector<std::uint32_t> counts(bins + 1, 0);
  std::vector<std::int32_t> keys(n * n, -1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const auto k = m.key(model.points[i], model.normals[i], model.points[j], model.normals[j]);
      keys[i * n + j] = static_cast<std::int32_t>(k);
      if (k >= 0) ++counts[static_cast<std::size_t>(k)];
    }
  // Features of flat regions (coplanar pairs) fill a few bins with most of the pairs and carry
  // little information: those bins keep an even subset, which bounds the voting cost.
  const std::uint32_t cap = static_cast<std::uint32_t>(std::max<std::size_t>(64, 8 * n / 100));
  std::vector<std::uint32_t> seen(bins, 0);
  m.offsets_.assign(bins + 1, 0);
  for (std::size_t b = 0; b < bins; ++b)
    m.offsets_[b + 1] = m.offsets_[b] + std::min(counts[b], cap);
  m.entries_.resize(m.offsets_[bins]);
  std::vector<std::uint32_t> fill(m.offsets_.begin(), m.offsets_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const auto k = keys[i * n + j];
      if (k < 0) continue;
      const auto kb = static_cast<std::size_t>(k);
      // Keep every (count / cap)-th pair of an overfull bin.
      const std::uint32_t index = seen[kb]++;
      if (counts[kb] > cap &&
          (static_cast<std::uint64_t>(index) * cap) / counts[kb] ==
              (static_cast<std::uint64_t>(index + 1) * cap) / counts[kb])
        continue;
      if (fill[kb] >= m.offsets_[kb + 1]) continue;
      m.entries_[fill[kb]++] = {
          static_cast<std::uint32_t>(i), m.frames_[i].alpha(model.points[j])};
    }
  return m;
}

}  // namespace pdk::plugins::localization_ppf
