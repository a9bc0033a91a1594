#include "plugins/localization_common/icp.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace pdk::plugins::localization_common {


IcpResult refineIcp(const ModelCloud& model, const Pose& cameraFromModel,
                    const OrientedPoints& scene, const PointGrid& grid,
                    const IcpOptions& options) {
  IcpResult result;
  result.pose = cameraFromModel;
  if (scene.empty() || model.points.empty()) return result;
  const int iterations = std::max(1, options.iterations);
  std::vector<Eigen::Vector3f> facingPoints, facingNormals;  // this iteration's, camera frame
  facingPoints.reserve(model.points.size());
  facingNormals.reserve(model.points.size());
  auto skew = [](const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
  };
  for (int it = 0; it < iterations; ++it) {
    // Correspondence distance shrinks geometrically over the first two thirds of the run.
    const double t = std::min(1.0, it / std::max(1.0, iterations * 2.0 / 3.0));
    const double maxDist =
        options.maxDistance * std::pow(options.minDistance / options.maxDistance, t);
    const Eigen::Matrix3f r = result.pose.linear().cast<float>();
    const Eigen::Vector3f tr = result.pose.translation().cast<float>();
    // The camera-facing model points, their centroid and spread.
    facingPoints.clear();
    facingNormals.clear();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double sumSquares = 0;
    for (std::size_t i = 0; i < model.points.size(); ++i) {
      const Eigen::Vector3f p = r * model.points[i] + tr;
      const Eigen::Vector3f n = r * model.normals[i];
      if (n.dot(p) >= 0) continue;  // faces away from the camera
      facingPoints.push_back(p);
      facingNormals.push_back(n);
      sum += p.cast<double>();
      sumSquares += p.cast<double>().squaredNorm();
    }
    const auto facing = static_cast<int>(facingPoints.size());
    if (facing == 0) break;
    // Linearise about the centroid of the camera-facing points, not the camera origin: rotation
    // and translation stay decoupled and the small-angle step stays accurate.
    const Eigen::Vector3d centre = sum / facing;
    // Rotation is solved for w * radius, so that all six unknowns are in metres and compare.
    const double radius =
        std::max(1e-6, std::sqrt(std::max(0.0, sumSquares / facing - centre.squaredNorm())));
    Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
    // Point-to-point rows enter through their moments: sums of offsets from the centre, of their
    // outer products, of the errors and of offset x error.
    Eigen::Vector3d offsets = Eigen::Vector3d::Zero(), errors = Eigen::Vector3d::Zero();
    Eigen::Vector3d moments = Eigen::Vector3d::Zero();
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
    int count = 0;
    double sq = 0;
    for (int i = 0; i < facing; ++i) {
      const Eigen::Vector3f& p = facingPoints[static_cast<std::size_t>(i)];
      const auto j = grid.nearest(p, static_cast<float>(maxDist));
      if (j < 0) continue;
      const Eigen::Vector3f& q = scene.points[static_cast<std::size_t>(j)];
      const Eigen::Vector3f& nq = scene.normals[static_cast<std::size_t>(j)];
      if (nq.dot(facingNormals[static_cast<std::size_t>(i)]) < options.normalCos) continue;
      // Point-to-plane residual, linearised in a small rotation w and translation v.
      const Eigen::Vector3d pd = p.cast<double>() - centre, nd = nq.cast<double>();
      const Eigen::Vector3d e = (p - q).cast<double>();
      const double res = e.dot(nd);
      Eigen::Matrix<double, 6, 1> a;
      a.head<3>() = pd.cross(nd) / radius;
      a.tail<3>() = nd;
      ata.selfadjointView<Eigen::Upper>().rankUpdate(a);
      atb -= a * res;
      offsets += pd;
      spread += pd * pd.transpose();
      errors += e;
      moments += pd.cross(e);
      sq += res * res;
      ++count;
    }
    ata.triangularView<Eigen::StrictlyLower>() = ata.transpose();
    const Eigen::Matrix3d plane = ata.bottomRightCorner<3, 3>();  // the planes' translation rows
    {
      // The point rows' Jacobian is [skew(pd)^T / radius | I] for the error p - q.
      const double w = options.pointWeight;
      ata.topLeftCorner<3, 3>() +=
          w * (spread.trace() * Eigen::Matrix3d::Identity() - spread) / (radius * radius);
      ata.topRightCorner<3, 3>() += w * skew(offsets) / radius;
      ata.bottomLeftCorner<3, 3>() += w * skew(offsets).transpose() / radius;
      ata.bottomRightCorner<3, 3>() += w * count * Eigen::Matrix3d::Identity();
      atb.head<3>() -= w * moments / radius;
      atb.tail<3>() -= w * errors;
    }
    result.correspondences = count;
    result.fitness = facing > 0 ? double(count) / facing : 0.0;
    result.rms = count > 0 ? std::sqrt(sq / count) : 0.0;
    if (count < 6) break;
    {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(plane);
      const Eigen::Vector3d values = eig.eigenvalues();
      result.weakAxis = eig.eigenvectors().col(0);
      result.weakRatio = values(2) > 0 ? std::max(0.0, values(0)) / values(2) : 0.0;
    }
    // Directions the correspondences barely constrain (a plane's sliding, a profile's extrusion)
    // are not moved at all: solving them would amplify noise into a jump off the part.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> solver(ata);
    const auto& values = solver.eigenvalues();
    Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
    const Eigen::Matrix<double, 6, 1> projected = solver.eigenvectors().transpose() * atb;
    for (int k = 0; k < 6; ++k)
      if (values(k) > 1e-2 * values(5)) x += solver.eigenvectors().col(k) * projected(k) / values(k);
    if (!x.allFinite()) break;
    // One step moves no point farther than the correspondence distance.
    const double stepLength = std::max(x.head<3>().norm(), x.tail<3>().norm());
    if (stepLength > maxDist) x *= maxDist / stepLength;
    x.head<3>() /= radius;
    Pose delta = Pose::Identity();
    const Eigen::Vector3d w = x.head<3>();
    if (w.norm() > 1e-12)
      delta.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    delta.translation() = centre + x.tail<3>() - delta.linear() * centre;
    result.pose = delta * result.pose;
    if (x.head<3>().norm() < 1e-5 && x.tail<3>().norm() < 1e-6 && t >= 1.0) break;
  }
  return result;
}

}  // namespace pdk::plugins::localization_common
