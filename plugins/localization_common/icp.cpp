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
  for (int it = 0; it < iterations; ++it) {
    // Correspondence distance shrinks geometrically over the first two thirds of the run.
    const double t = std::min(1.0, it / std::max(1.0, iterations * 2.0 / 3.0));
    const double maxDist =
        options.maxDistance * std::pow(options.minDistance / options.maxDistance, t);
    const Eigen::Matrix3f r = result.pose.linear().cast<float>();
    const Eigen::Vector3f tr = result.pose.translation().cast<float>();
    // Linearise about the centroid of the camera-facing points, not the camera origin: rotation
    // and translation stay decoupled and the small-angle step stays accurate.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int centreCount = 0;
    for (std::size_t i = 0; i < model.points.size(); ++i) {
      const Eigen::Vector3f p = r * model.points[i] + tr;
      if ((r * model.normals[i]).dot(p) < 0) {
        centre += p.cast<double>();
        ++centreCount;
      }
    }
    if (centreCount == 0) break;
    centre /= centreCount;
    // Rotation is solved for w * radius, so that all six unknowns are in metres and compare.
    double radius2 = 0;
    for (std::size_t i = 0; i < model.points.size(); ++i)
      radius2 += (r * model.points[i] + tr - centre.cast<float>()).squaredNorm();
    const double radius = std::max(1e-6, std::sqrt(radius2 / model.points.size()));
    Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix3d plane = Eigen::Matrix3d::Zero();  // translation constraints of the planes
    int count = 0, facing = 0;
    double sq = 0;
    for (std::size_t i = 0; i < model.points.size(); ++i) {
      const Eigen::Vector3f p = r * model.points[i] + tr;
      const Eigen::Vector3f n = r * model.normals[i];
      if (n.dot(p) >= 0) continue;  // faces away from the camera
      ++facing;
      const auto j = grid.nearest(p, static_cast<float>(maxDist));
      if (j < 0) continue;
      const Eigen::Vector3f& q = scene.points[static_cast<std::size_t>(j)];
      const Eigen::Vector3f& nq = scene.normals[static_cast<std::size_t>(j)];
      if (nq.dot(n) < options.normalCos) continue;
      // Point-to-plane residual, linearised in a small rotation w and translation v.
      const Eigen::Vector3d pd = p.cast<double>() - centre, nd = nq.cast<double>();
      const double res = (p.cast<double>() - q.cast<double>()).dot(nd);
      Eigen::Matrix<double, 6, 1> a;
      a.head<3>() = pd.cross(nd) / radius;
      a.tail<3>() = nd;
      ata += a * a.transpose();
      atb -= a * res;
      plane += a.tail<3>() * a.tail<3>().transpose();
      Eigen::Matrix<double, 3, 6> jac;
      jac.leftCols<3>() << 0, pd.z(), -pd.y(), -pd.z(), 0, pd.x(), pd.y(), -pd.x(), 0;
      jac.leftCols<3>() /= radius;
      jac.rightCols<3>().setIdentity();
      const Eigen::Vector3d e = p.cast<double>() - q.cast<double>();
      ata += options.pointWeight * jac.transpose() * jac;
      atb -= options.pointWeight * jac.transpose() * e;
      sq += res * res;
      ++count;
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
