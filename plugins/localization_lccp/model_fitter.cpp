#include "plugins/localization_lccp/model_fitter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>

namespace pdk::plugins::localization_lccp {

namespace {

/// The k nearest points within a radius, nearest first: the search prunes every branch beyond
/// the radius from the start (a query far from the model ends at once).
class NearestWithin : public flann::ResultSet<float> {
 public:
  NearestWithin(int capacity, float radius, int* indices, float* squaredDistances)
      : capacity_(capacity), worst_(radius * radius), indices_(indices), d2_(squaredDistances) {}
  bool full() const override { return count_ == capacity_; }
  float worstDist() const override { return worst_; }
  void addPoint(float dist, std::size_t index) override {
    if (dist >= worst_) return;
    if (count_ < capacity_) ++count_;
    int i = count_ - 1;
    for (; i > 0 && d2_[i - 1] > dist; --i) {
      d2_[i] = d2_[i - 1];
      indices_[i] = indices_[i - 1];
    }
    d2_[i] = dist;
    indices_[i] = static_cast<int>(index);
    if (count_ == capacity_) worst_ = d2_[capacity_ - 1];
  }
  int count() const { return count_; }

 private:
  int capacity_, count_ = 0;
  float worst_;
  int* indices_;
  float* d2_;
};

}  // namespace

/// A kd-tree over the model points, queried one point at a time without the per-call overhead
/// of PCL's wrapper (which opens an OpenMP region and copies vectors on every query).
struct ModelFitter::Index {
  std::vector<float> coordinates;  // x y z per point: the tree's dataset
  std::unique_ptr<flann::KDTreeSingleIndex<flann::L2_Simple<float>>> tree;

  /// Up to `k` model points within `radius` of `q`, nearest first; returns how many.
  int nearest(const Eigen::Vector3f& q, int k, float radius, int* indices, float* d2) const {
    NearestWithin result(k, radius, indices, d2);
    tree->findNeighbors(result, q.data(), flann::SearchParams(-1, 0.0f, true));
    return result.count();
  }
};

namespace {

/// Principal axes (columns, largest first, right-handed) and centroid of points.
std::pair<Eigen::Matrix3d, Eigen::Vector3d> principalFrame(const std::vector<Eigen::Vector3f>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p.cast<double>();
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Matrix3d axes;
  axes.col(0) = eig.eigenvectors().col(2);
  axes.col(1) = eig.eigenvectors().col(1);
  axes.col(2) = axes.col(0).cross(axes.col(1));
  return {axes, mean};
}

/// Evenly spread indices of at most about `limit` of `n` points, for the coarse fits.
std::vector<std::size_t> subsample(std::size_t n, std::size_t limit) {
  std::vector<std::size_t> out;
  const std::size_t step = std::max<std::size_t>(1, n / limit);
  for (std::size_t i = 0; i < n; i += step) out.push_back(i);
  return out;
}

}  // namespace

ModelFitter::ModelFitter(localization_common::ModelCloud model)
    : model_(std::move(model)), index_(new Index) {
  std::tie(axes_, centroid_) = principalFrame(model_.points);
  for (const auto& p : model_.points)
    index_->coordinates.insert(index_->coordinates.end(), {p.x(), p.y(), p.z()});
  const flann::Matrix<float> data(index_->coordinates.data(), model_.points.size(), 3);
  index_->tree = std::make_unique<flann::KDTreeSingleIndex<flann::L2_Simple<float>>>(
      data, flann::KDTreeSingleIndexParams(15));
  index_->tree->buildIndex();
}

ModelFitter::~ModelFitter() = default;

Fit ModelFitter::score(const std::vector<Eigen::Vector3f>& points, const Pose& worldFromModel,
                       double inlierDistance) const {
  const Eigen::Isometry3f modelFromWorld = worldFromModel.inverse().cast<float>();
  const float radius = std::nextafter(static_cast<float>(inlierDistance), 1.0f);
  int k = 0;
  float d2 = 0;
  double sum = 0;
  std::size_t inliers = 0;
  for (const auto& p : points) {
    if (index_->nearest(modelFromWorld * p, 1, radius, &k, &d2) < 1) continue;
    if (d2 > inlierDistance * inlierDistance) continue;
    ++inliers;
    sum += d2;
  }
  Fit fit;
  fit.worldFromModel = worldFromModel;
  fit.inlierFraction = points.empty() ? 0 : double(inliers) / double(points.size());
  fit.rms = inliers ? std::sqrt(sum / double(inliers)) : 1e9;
  return fit;
}

std::vector<char> ModelFitter::inlierMask(const std::vector<Eigen::Vector3f>& points,
                                          const Pose& worldFromModel,
                                          double inlierDistance) const {
  const Eigen::Isometry3f modelFromWorld = worldFromModel.inverse().cast<float>();
  const float reach = static_cast<float>(model_.diameter);
  const Eigen::Vector3f centre = centroid_.cast<float>();
  const float radius = std::nextafter(static_cast<float>(inlierDistance), 1.0f);
  int k = 0;
  float d2 = 0;
  std::vector<char> mask(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f q = modelFromWorld * points[i];
    if ((q - centre).norm() > reach) continue;
    mask[i] = index_->nearest(q, 1, radius, &k, &d2) > 0 && d2 <= inlierDistance * inlierDistance;
  }
  return mask;
}

Fit ModelFitter::refine(const std::vector<Eigen::Vector3f>& points,
                        const std::vector<Eigen::Vector3f>& normals, const Pose& start,
                        int iterations, double startDistance, double inlierDistance) const {
  // Estimates modelFromWorld: scene points (all on the part's surface if the segment is right)
  // move onto the model, point-to-plane with a weak point-to-point term and damping, so a
  // direction the segment does not constrain (along a channel) does not drift.
  Pose modelFromWorld = start.inverse();
  constexpr int kNeighbours = 8;
  int k[kNeighbours];
  float d2[kNeighbours];
  const double shrink =
      iterations > 1 ? std::pow(inlierDistance / startDistance, 1.0 / (iterations - 1)) : 1.0;
  double maxDistance = startDistance;
  constexpr double kPointWeight = 0.1;
  for (int it = 0; it < iterations; ++it, maxDistance = std::max(inlierDistance, maxDistance * shrink)) {
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    std::size_t used = 0;
    const Eigen::Matrix3d R = modelFromWorld.linear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d p = modelFromWorld * points[i].cast<double>();
      // The nearest model point whose normal agrees: a thin sheet's other face is close too.
      const int found =
          index_->nearest(p.cast<float>(), kNeighbours,
                          std::nextafter(static_cast<float>(maxDistance), 1.0f), k, d2);
      int match = -1;
      const Eigen::Vector3d sceneNormal =
          normals.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(R * normals[i].cast<double>());
      for (int j = 0; j < found && match < 0; ++j) {
        if (d2[j] > maxDistance * maxDistance) break;
        if (normals.empty() || sceneNormal.dot(model_.normals[k[j]].cast<double>()) >= 0.3)
          match = j;
      }
      if (match < 0) continue;
      const Eigen::Vector3d q = model_.points[k[match]].cast<double>();
      const Eigen::Vector3d n = model_.normals[k[match]].cast<double>();
      ++used;
      // Plane row: n . (p + w x p + t - q).
      Eigen::Matrix<double, 6, 1> j;
      j << p.cross(n), n;
      const double r = n.dot(p - q);
      A += j * j.transpose();
      b -= j * r;
      // Point rows: (p + w x p + t - q) on each axis, weighted.
      for (int a = 0; a < 3; ++a) {
        Eigen::Matrix<double, 6, 1> jp;
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
        jp << p.cross(e), e;
        A += kPointWeight * jp * jp.transpose();
        b -= kPointWeight * jp * (p - q)(a);
      }
    }
    if (used < 6) break;
    A.diagonal().array() += 1e-6 * double(used);
    const Eigen::Matrix<double, 6, 1> x = A.ldlt().solve(b);
    if (!x.allFinite()) break;
    Pose step = Pose::Identity();
    const double angle = x.head<3>().norm();
    if (angle > 1e-12) step.linear() = Eigen::AngleAxisd(angle, x.head<3>() / angle).toRotationMatrix();
    step.translation() = x.tail<3>();
    modelFromWorld = step * modelFromWorld;
    if (angle < 1e-6 && x.tail<3>().norm() < 1e-7 && maxDistance <= inlierDistance) break;
  }
  return score(points, modelFromWorld.inverse(), inlierDistance);
}

std::vector<Fit> ModelFitter::fitSegment(const std::vector<Eigen::Vector3f>& points,
                                         const std::vector<Eigen::Vector3f>& normals,
                                         int iterations, double inlierDistance,
                                         std::size_t maxFits) const {
  std::vector<Fit> fits;
  if (points.size() < 10) return fits;
  const auto [axes, centroid] = principalFrame(points);

  // Coarse fits on a subsample from every guess, then the best distinct ones refined on all.
  std::vector<Eigen::Vector3f> fewPoints, fewNormals;
  for (std::size_t i : subsample(points.size(), 300)) {
    fewPoints.push_back(points[i]);
    if (!normals.empty()) fewNormals.push_back(normals[i]);
  }
  const double startDistance = std::max(0.25 * model_.diameter, 5 * inlierDistance);
  // Points are in the camera frame (+z away from the camera): the segment's front is a low
  // percentile of its depths.
  std::vector<float> depths;
  for (const auto& p : fewPoints) depths.push_back(p.z());
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 50, depths.end());
  const float segmentFront = depths[depths.size() / 50];
  const auto quality = [](const Fit& f) { return f.inlierFraction - 50 * f.rms; };
  // The twelve guesses are independent: each fills its own slot, on as many threads as there
  // are, with the same result on any number of them.
  std::vector<Fit> coarse(12);
#pragma omp parallel for schedule(dynamic)
  for (int guessIndex = 0; guessIndex < 12; ++guessIndex) {
    const int permutation = guessIndex / 4, flip = guessIndex % 4;
    Eigen::Matrix3d permuted;
    for (int c = 0; c < 3; ++c) permuted.col(c) = axes_.col((c + permutation) % 3);
    const Eigen::Vector3d signs((flip & 1) ? -1 : 1, (flip & 2) ? -1 : 1,
                                ((flip & 1) ? -1 : 1) * ((flip & 2) ? -1 : 1));
    // Maps the model's (permuted) principal axes onto the segment's.
    const Eigen::Matrix3d R = axes * signs.asDiagonal() * permuted.transpose();
    Pose guess = Pose::Identity();
    guess.linear() = R;
    guess.translation() = centroid - R * centroid_;
    // The camera sees the part's front: its nearest model point goes to the segment's front.
    float modelFront = std::numeric_limits<float>::infinity();
    const Eigen::Matrix3f Rf = R.cast<float>();
    const Eigen::Vector3f tf = guess.translation().cast<float>();
    for (const auto& m : model_.points) modelFront = std::min(modelFront, (Rf * m + tf).z());
    guess.translation().z() += segmentFront - modelFront;
    coarse[static_cast<std::size_t>(guessIndex)] = refine(
        fewPoints, fewNormals, guess, std::max(5, iterations / 2), startDistance, inlierDistance);
  }
  std::stable_sort(coarse.begin(), coarse.end(),
                   [&](const Fit& a, const Fit& b) { return quality(a) > quality(b); });
  for (const Fit& c : coarse) {
    if (fits.size() >= maxFits) break;
    const Fit fit = refine(points, normals, c.worldFromModel, iterations, 3 * inlierDistance,
                           inlierDistance);
    bool seen = false;
    for (const Fit& f : fits) {
      const Eigen::Matrix3d d = f.worldFromModel.linear().transpose() * fit.worldFromModel.linear();
      seen = seen || ((f.worldFromModel.translation() - fit.worldFromModel.translation()).norm() <
                          2 * inlierDistance &&
                      Eigen::AngleAxisd(d).angle() < 0.1);
    }
    if (!seen) fits.push_back(fit);
  }
  std::sort(fits.begin(), fits.end(),
            [&](const Fit& a, const Fit& b) { return quality(a) > quality(b); });
  return fits;
}

}  // namespace pdk::plugins::localization_lccp
