#include "plugins/localization_common/scene_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

#include <Eigen/Eigenvalues>

#include "plugins/localization_common/point_grid.hpp"

namespace pdk::plugins::localization_common {

namespace {

std::uint64_t voxelKey(const Eigen::Vector3f& p, float inv) {
  const Eigen::Vector3i c = (p * inv).array().floor().cast<int>();
  return (static_cast<std::uint64_t>(c.x() + (1 << 20)) << 42) |
         (static_cast<std::uint64_t>(c.y() + (1 << 20)) << 21) |
         static_cast<std::uint64_t>(c.z() + (1 << 20));
}

/// Unit normal or NaN: stored lengths are never trusted.
Eigen::Vector3f unitOrNan(const Eigen::Vector3f& n) {
  const float len = n.norm();
  if (!std::isfinite(len) || len < 1e-6f) return Eigen::Vector3f::Constant(NAN);
  return n / len;
}

/// Sorts (key, index) pairs by key, stable: an LSD radix sort over the bits the keys use, several
/// times faster than std::sort for the half a million points of a frame. Each pass counts and
/// scatters contiguous chunks on `threads` threads; chunk order keeps it stable and the result
/// independent of the thread count.
void sortByKey(std::vector<std::pair<std::uint64_t, std::uint32_t>>& keyed, int threads) {
  if (keyed.size() < 2) return;
  std::uint64_t used = 0;
  for (const auto& k : keyed) used |= k.first ^ keyed.front().first;
  constexpr int kDigit = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigit;
  const int chunks = std::max(1, std::min(threads, static_cast<int>(keyed.size() / 65536) + 1));
  std::vector<std::pair<std::uint64_t, std::uint32_t>> buffer(keyed.size());
  std::vector<std::vector<std::size_t>> count(chunks, std::vector<std::size_t>(kBuckets));
  const auto chunkBegin = [&](int c) { return keyed.size() * c / chunks; };
  for (int shift = 0; shift < 64 && (used >> shift) != 0; shift += kDigit) {
#pragma omp parallel for num_threads(chunks) schedule(static, 1)
    for (int c = 0; c < chunks; ++c) {
      auto& mine = count[c];
      std::fill(mine.begin(), mine.end(), 0);
      for (std::size_t i = chunkBegin(c); i < chunkBegin(c + 1); ++i)
        ++mine[(keyed[i].first >> shift) & (kBuckets - 1)];
    }
    std::size_t total = 0;  // bucket-major, chunk-minor offsets
    for (std::size_t b = 0; b < kBuckets; ++b)
      for (int c = 0; c < chunks; ++c) total += std::exchange(count[c][b], total);
#pragma omp parallel for num_threads(chunks) schedule(static, 1)
    for (int c = 0; c < chunks; ++c) {
      auto& mine = count[c];
      for (std::size_t i = chunkBegin(c); i < chunkBegin(c + 1); ++i)
        buffer[mine[(keyed[i].first >> shift) & (kBuckets - 1)]++] = keyed[i];
    }
    keyed.swap(buffer);
  }
}

/// Voxel keys of `points`: cell coordinates from the lowest cell, packed densely, so the radix
/// sort needs few passes (the packing keeps the lexicographic x, y, z order).
std::vector<std::pair<std::uint64_t, std::uint32_t>> voxelKeys(
    const std::vector<Eigen::Vector3f>& points, float inv, int threads) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
  if (points.empty()) return keyed;
  auto cellOf = [inv](const Eigen::Vector3f& p) -> Eigen::Vector3i {
    return (p * inv).array().floor().cast<int>();
  };
  Eigen::Vector3f lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3i first = cellOf(lo), span = cellOf(hi) - first;
  auto bits = [](int range) {
    int b = 0;
    while (b < 31 && (1 << b) <= range) ++b;
    return b;
  };
  const int by = bits(span.y()), bz = bits(span.z());
  if (bits(span.x()) + by + bz > 63) {  // beyond any camera's range: the sparse key still works
    for (std::uint32_t i = 0; i < points.size(); ++i) keyed[i] = {voxelKey(points[i], inv), i};
    return keyed;
  }
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(static)
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3i c = cellOf(points[i]) - first;
    keyed[i] = {(static_cast<std::uint64_t>(c.x()) << (by + bz)) |
                    (static_cast<std::uint64_t>(c.y()) << bz) | static_cast<std::uint64_t>(c.z()),
                static_cast<std::uint32_t>(i)};
  }
  return keyed;
}

}  // namespace

OrientedPoints voxelDownsample(const std::vector<Eigen::Vector3f>& points,
                               const std::vector<Eigen::Vector3f>& normals, double spacing,
                               int threads) {
  const bool withNormals = normals.size() == points.size();
  const float inv = static_cast<float>(1.0 / spacing);
  auto keyed = voxelKeys(points, inv, threads);
  sortByKey(keyed, threads);
  OrientedPoints out;
  for (std::size_t i = 0; i < keyed.size();) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero(), nsum = Eigen::Vector3f::Zero();
    std::size_t j = i;
    for (; j < keyed.size() && keyed[j].first == keyed[i].first; ++j) {
      sum += points[keyed[j].second];
      if (withNormals) {
        const Eigen::Vector3f& n = normals[keyed[j].second];
        if (n.allFinite()) nsum += n;
      }
    }
    out.points.push_back(sum / static_cast<float>(j - i));
    if (withNormals) out.normals.push_back(unitOrNan(nsum));
    i = j;
  }
  return out;
}

std::vector<Eigen::Vector3f> estimateNormals(const std::vector<Eigen::Vector3f>& points,
                                             double radius, const Eigen::Vector3f& viewpoint,
                                             int threads) {
  PointGrid grid(points, static_cast<float>(radius));
  std::vector<Eigen::Vector3f> normals(points.size(), Eigen::Vector3f::Constant(NAN));
#pragma omp parallel num_threads(std::max(1, threads))
  {
    std::vector<std::uint32_t> near;
#pragma omp for schedule(static, 512)
    for (std::size_t i = 0; i < points.size(); ++i) {
      grid.radius(points[i], static_cast<float>(radius), near);
      if (near.size() < 3) continue;
      // Moments about the query point (small offsets keep the sums exact enough in double).
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
      for (auto k : near) {
        const Eigen::Vector3d d = (points[k] - points[i]).cast<double>();
        sum += d;
        outer += d * d.transpose();
      }
      const double count = static_cast<double>(near.size());
      const Eigen::Matrix3d cov = outer - sum * sum.transpose() / count;
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(cov);
      Eigen::Vector3f n = eig.eigenvectors().col(0).cast<float>();
      if (n.dot(viewpoint - points[i]) < 0) n = -n;
      normals[i] = n.normalized();
    }
  }
  return normals;
}

Result<Scene> prepareScene(const Frame& frame, const SceneOptions& options, std::stop_token stop) {
  const PointCloud& cloud = frame.cloud;
  if (cloud.empty())
    return fail(ErrorCode::InvalidInput, "the frame's point cloud is empty: check the capture");
  if (!cloud.isConsistent())
    return fail(ErrorCode::InvalidInput,
                "the frame's point cloud is inconsistent (width x height, normals or intensity "
                "do not match the point count)");
  if (!(options.fineSpacing > 0) || !(options.coarseSpacing > 0))
    return fail(ErrorCode::InvalidParameter, "scene sampling distances must be positive");
  const bool withNormals = cloud.hasNormals();
  std::vector<Eigen::Vector3f> pts, nrm;
  pts.reserve(cloud.size());
  if (withNormals) nrm.reserve(cloud.size());
  std::size_t valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite()) continue;
    ++valid;
    if (options.roi && !options.roi->contains(p)) continue;
    pts.push_back(p);
    if (withNormals) nrm.push_back(unitOrNan(cloud.normals[i]));
  }
  if (valid == 0)
    return fail(ErrorCode::InvalidInput,
                "the frame's point cloud has no valid point (all NaN): check the sensor exposure");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
  Scene scene;
  scene.pointsInRoi = pts.size();
  if (pts.empty()) return scene;

  scene.fine = voxelDownsample(pts, nrm, options.fineSpacing, options.threads);
  pts.clear();
  pts.shrink_to_fit();
  // Estimate normals where none were stored (or a stored one was unusable).
  const bool anyMissing =
      scene.fine.normals.size() != scene.fine.points.size() ||
      std::any_of(scene.fine.normals.begin(), scene.fine.normals.end(),
                  [](const Eigen::Vector3f& n) { return !n.allFinite(); });
  // Which normals were stored (and usable): without a single sensor they keep their side.
  std::vector<bool> stored(scene.fine.size(), scene.fine.normals.size() == scene.fine.size());
  if (anyMissing) {
    const auto estimated =
        estimateNormals(scene.fine.points, options.normalRadius, Eigen::Vector3f::Zero(),
                        options.threads);
    if (scene.fine.normals.size() != scene.fine.points.size()) {
      scene.fine.normals = estimated;
    } else {
      for (std::size_t i = 0; i < estimated.size(); ++i)
        if (!scene.fine.normals[i].allFinite()) {
          scene.fine.normals[i] = estimated[i];
          stored[i] = false;
        }
    }
  }
  // Face the camera (views merged: only the estimated normals); drop points whose normal could
  // not be found.
  std::size_t w = 0;
  for (std::size_t i = 0; i < scene.fine.size(); ++i) {
    Eigen::Vector3f n = scene.fine.normals[i];
    if (!n.allFinite()) continue;
    if ((options.sensorAtOrigin || !stored[i]) && n.dot(scene.fine.points[i]) > 0) n = -n;
    scene.fine.points[w] = scene.fine.points[i];
    scene.fine.normals[w] = n;
    ++w;
  }
  scene.fine.points.resize(w);
  scene.fine.normals.resize(w);
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "localization stopped");
  scene.coarse =
      voxelDownsample(scene.fine.points, scene.fine.normals, options.coarseSpacing, options.threads);
  std::size_t c = 0;
  for (std::size_t i = 0; i < scene.coarse.size(); ++i) {
    if (!scene.coarse.normals[i].allFinite()) continue;
    scene.coarse.points[c] = scene.coarse.points[i];
    scene.coarse.normals[c] = scene.coarse.normals[i];
    ++c;
  }
  scene.coarse.points.resize(c);
  scene.coarse.normals.resize(c);
  return scene;
}

std::optional<DepthView> DepthView::fromFrame(const Frame& frame) {
  const auto& k = frame.intrinsics;
  if (!k.isValid()) return std::nullopt;
  DepthView view;
  view.k_ = k;
  const auto& cloud = frame.cloud;
  if (cloud.isOrganized() && cloud.width == k.width && cloud.height == k.height &&
      cloud.isConsistent()) {
    view.z_.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
      view.z_[i] = cloud.points[i].allFinite() ? cloud.points[i].z() : 0.0f;
    return view;
  }
  if (frame.depth.format == PixelFormat::Depth32F && frame.depth.width == k.width &&
      frame.depth.height == k.height && !frame.depth.empty()) {
    view.pointSupport_ = !cloud.isOrganized();
    view.z_.resize(k.width * k.height);
    for (std::size_t y = 0; y < k.height; ++y)
      for (std::size_t x = 0; x < k.width; ++x) {
        const float d = frame.depth.at<float>(x, y);
        view.z_[y * k.width + x] = std::isfinite(d) && d > 0 ? d : 0.0f;
      }
    return view;
  }
  return std::nullopt;
}

}  // namespace pdk::plugins::localization_common
